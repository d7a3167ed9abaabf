// Scan frame wire time and arrival period.
#include "core/scip/scan_timing.hpp"

#include "core/scip/reply_encoder.hpp"

namespace pasillo {
namespace core {
namespace scip {

uint32_t wire_time_us(size_t bytes, uint32_t baud) {
  if (baud == 0u) return 0u;
  const uint64_t bits = static_cast<uint64_t>(bytes) * kUartBitsPerByte;
  return static_cast<uint32_t>((bits * 1000000u + baud - 1u) / baud);
}

uint32_t motor_period_us(const AngleModel& model) {
  if (model.scan_rpm == 0u) return 0u;
  return (60000000u + model.scan_rpm - 1u) / model.scan_rpm;
}

Status scan_timing(const Command& ms, size_t readings, uint32_t baud, const AngleModel& model,
                   ScanTiming* out) {
  if (out == nullptr || !is_streaming_command(ms.id) || readings == 0u || baud == 0u ||
      !model.validate().is_ok()) {
    return Status::kInvalidArgument;
  }
  const size_t bytes = scan_reply_size(ms, readings);
  if (bytes == 0u) return Status::kInvalidArgument;
  out->frame_bytes = bytes;
  out->wire_us = wire_time_us(bytes, baud);
  out->motor_us = motor_period_us(model);
  out->line_bound = out->wire_us > out->motor_us;
  out->period_us = out->line_bound ? out->wire_us : out->motor_us;
  return Status::kOk;
}

}  // namespace scip
}  // namespace core
}  // namespace pasillo
