// Task periods, deadlines, deadline-monotonic priorities and the failsafe's
// trip age.
#include "firmware/app/task_set.hpp"

#include "core/scip/command.hpp"
#include "core/scip/scan_timing.hpp"

namespace pasillo {
namespace firmware {

void assign_deadline_monotonic(TaskTiming* tasks, size_t count) {
  for (size_t i = 0; i < count; ++i) {
    // Rank = tasks that run before i: shorter deadlines, or equal ones listed earlier.
    size_t before = 0u;
    for (size_t j = 0; j < count; ++j) {
      if (j == i) continue;
      const bool shorter = tasks[j].deadline_us < tasks[i].deadline_us;
      const bool tie_first = tasks[j].deadline_us == tasks[i].deadline_us && j < i;
      if (shorter || tie_first) ++before;
    }
    tasks[i].priority = static_cast<uint8_t>(count - before);
  }
}

core::Status make_task_set(const FirmwareConfig& config, TaskSet* out) {
  if (out == nullptr) return core::Status::kInvalidArgument;
  const core::scip::SessionConfig& laser = config.laser;
  const core::scip::Command ms = core::scip::make_scan_command(
      laser.three_char ? core::scip::CommandId::kMd : core::scip::CommandId::kMs, laser.start_step,
      laser.end_step, laser.cluster, 0u, 0u, nullptr);
  core::scip::ScanTiming timing;
  const core::Status s = core::scip::scan_timing(ms, core::scip::expected_readings(ms), laser.baud,
                                                 core::scip::kUrg04lxModel, &timing);
  if (s != core::Status::kOk) return s;
  if (!(config.pwm.frequency_hz > 0.0f)) return core::Status::kInvalidArgument;
  out->scan_period_us = timing.period_us;
  out->pwm_frame_us = static_cast<uint32_t>(1e6f / config.pwm.frequency_hz + 0.999f);
  const uint32_t laser_us = kLaserTaskPeriodMs * 1000u;
  const uint32_t xbee_us = kXbeeTaskPeriodMs * 1000u;
  out->task[kLaserTask] = TaskTiming{"laser", laser_us, laser_us, 0u};
  out->task[kXbeeTask] = TaskTiming{"xbee", xbee_us, xbee_us, 0u};
  out->task[kDecodeTask] = TaskTiming{"decode", timing.period_us, timing.period_us, 0u};
  out->task[kNavigationTask] = TaskTiming{"navigation", timing.period_us, timing.period_us, 0u};
  assign_deadline_monotonic(out->task, kTaskCount);
  out->failsafe_reaction_us = xbee_us + out->task[kXbeeTask].deadline_us + out->pwm_frame_us;
  return core::Status::kOk;
}

uint32_t failsafe_trip_age_ms(const FirmwareConfig& config, const TaskSet& tasks) {
  const uint32_t reaction_ms = (tasks.failsafe_reaction_us + 999u) / 1000u;
  const uint32_t timeout_ms = config.failsafe.timeout_ms;
  return timeout_ms > reaction_ms ? timeout_ms - reaction_ms : 0u;
}

}  // namespace firmware
}  // namespace pasillo
