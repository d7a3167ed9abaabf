// The firmware's task set, told truthfully (thesis chapter 5, revisited):
// every task's period T and deadline D derived from the hardware it serves,
// and priorities assigned by one stated rule, deadline-monotonic (a shorter
// deadline runs first; Leung and Whitehead: optimal among fixed priorities
// for D <= T).
//   laser       clock every 10 ms: drains the laser SCI's receive ring into
//               the SCIP session (the ring holds 44 ms at 115200 baud), D = T
//   xbee        clock every 10 ms: link bytes in, set-points, the failsafe
//               check, telemetry out, D = T
//   decode      released by each complete scan frame: at most once per scan
//               period, which the line sets (core/scip/scan_timing: 124.6 ms
//               for 682 readings at 115200 baud, not the sensor's 100 ms)
//   navigation  released by decode: same period, D = T (the set-point is out
//               before the next scan is filtered)
// The failsafe's promise: the pin carries the neutral pulse at most
// failsafe.timeout_ms after the last valid set-point. The check runs in the
// xbee task, so the reaction after the age crosses its threshold is at most
// one xbee period (the check just ran) + the xbee deadline (the next one
// finishes) + one PWM frame (CMPA loads from its shadow at the next period):
// the failsafe trips at timeout_ms minus that reaction.
#ifndef PASILLO_FIRMWARE_APP_TASK_SET_HPP
#define PASILLO_FIRMWARE_APP_TASK_SET_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/status.hpp"
#include "firmware/app/firmware_config.hpp"

namespace pasillo {
namespace firmware {

/// The firmware's tasks, in pipeline order (the tie-break of equal deadlines).
enum TaskId : uint8_t {
  kLaserTask = 0,
  kXbeeTask = 1,
  kDecodeTask = 2,
  kNavigationTask = 3,
  kTaskCount = 4,
};

/// Clock period of the laser task [ms].
constexpr uint32_t kLaserTaskPeriodMs = 10u;
/// Clock period of the xbee task (link, failsafe check, telemetry) [ms].
constexpr uint32_t kXbeeTaskPeriodMs = 10u;

/// Timing of one task.
struct TaskTiming {
  const char* name;      ///< "laser", "xbee", "decode", "navigation"
  uint32_t period_us;    ///< T: clock period or minimum inter-arrival [us]
  uint32_t deadline_us;  ///< D <= T [us]
  uint8_t priority;      ///< SYS/BIOS priority, higher runs first (1..kTaskCount)
};

/// The whole set for `config` (scan period from the laser line's rate and steps).
struct TaskSet {
  TaskTiming task[kTaskCount];    ///< by TaskId
  uint32_t scan_period_us;        ///< scans arrive no faster than this [us]
  uint32_t pwm_frame_us;          ///< one ePWM period of the yaw pulse [us]
  uint32_t failsafe_reaction_us;  ///< xbee period + xbee deadline + one PWM frame [us]
};

/// Derives T and D for every task and assigns deadline-monotonic priorities.
/// kInvalidArgument when the laser steps or rates give no scan timing.
core::Status make_task_set(const FirmwareConfig& config, TaskSet* out);

/// Deadline-monotonic priorities for `count` tasks: the shortest deadline gets `count`,
/// the longest 1; equal deadlines keep their index order (lower index higher).
void assign_deadline_monotonic(TaskTiming* tasks, size_t count);

/// Set-point age at which the failsafe trips so that the neutral pulse is on the pin by
/// failsafe.timeout_ms [ms]; 0 when the timeout does not exceed the reaction.
uint32_t failsafe_trip_age_ms(const FirmwareConfig& config, const TaskSet& tasks);

}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_APP_TASK_SET_HPP
