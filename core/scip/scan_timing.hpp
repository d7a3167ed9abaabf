// How often continuous scans (MS/MD) can arrive over a serial line: the wire
// time of one scan frame at the line's rate against the sensor's own scan
// period (PP SCAN). The URG-04LX scans every 100 ms, but a full MS frame of
// 682 readings (1435 bytes) takes 124.6 ms at 115200 baud, so scans arrive
// back to back every ~125 ms (the thesis saw 126-127 ms): the firmware's task
// set and every scan-period default derive from here.
#ifndef PASILLO_CORE_SCIP_SCAN_TIMING_HPP
#define PASILLO_CORE_SCIP_SCAN_TIMING_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/scip/angle_model.hpp"
#include "core/scip/command.hpp"

namespace pasillo {
namespace core {
namespace scip {

/// Bits per byte on an 8N1 UART (start, 8 data, stop) [bit].
constexpr uint32_t kUartBitsPerByte = 10u;

/// Time `bytes` take on an 8N1 line at `baud` [us], rounded up; 0 when baud is 0.
uint32_t wire_time_us(size_t bytes, uint32_t baud);

/// The sensor's scan period from its motor speed (PP SCAN) [us]; 0 when rpm is 0.
uint32_t motor_period_us(const AngleModel& model);

/// Bytes, wire time and arrival period of the continuous scans of one command.
struct ScanTiming {
  size_t frame_bytes;  ///< one scan frame: echo, status, time stamp, data lines [bytes]
  uint32_t wire_us;    ///< frame_bytes on the line [us]
  uint32_t motor_us;   ///< sensor scan period (PP SCAN) [us]
  uint32_t period_us;  ///< scans arrive no faster than this: max(wire, motor) [us]
  bool line_bound;     ///< the line, not the sensor, sets the period
};

/// Timing of the scans `ms` (MS or MD) returns with `readings` values at `baud`.
/// kInvalidArgument for a non-scan command, no readings, baud 0 or a bad model.
Status scan_timing(const Command& ms, size_t readings, uint32_t baud, const AngleModel& model,
                   ScanTiming* out);

}  // namespace scip
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_SCIP_SCAN_TIMING_HPP
