// The thesis's servers (chapter 5), protected shared objects between the
// tasks: State (mode, laser state, pending ground command, output status),
// Data (the received and the filtered scan) and Navigation (the yaw demand
// and the last on-chip navigation summary). Tasks touch them only inside a
// hal::GateLock of the app's gate.
#ifndef PASILLO_FIRMWARE_APP_SERVERS_HPP
#define PASILLO_FIRMWARE_APP_SERVERS_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/link/messages.hpp"
#include "core/nav/navigator.hpp"
#include "core/scip/angle_model.hpp"
#include "firmware/app/failsafe.hpp"

namespace pasillo {
namespace firmware {

/// Largest scan the firmware holds: URG-04LX steps 44..725 [readings].
constexpr size_t kMaxReadings = 682u;

/// Ground laser commands queued for the laser task.
constexpr uint8_t kPendingActions = 4u;

/// State server: what mode and state the firmware is in and what it outputs.
struct StateServer {
  core::link::FirmwareMode mode;
  core::link::LaserStateCode laser_state;            ///< thesis state machine
  core::link::LaserAction pending[kPendingActions];  ///< LaserCommands for the laser task
  uint8_t pending_head;                              ///< oldest entry of pending
  uint8_t pending_count;                             ///< entries waiting
  uint16_t pulse_us;                                 ///< pulse being generated [us]
  uint16_t cmpa;                                     ///< CMPA written last [ticks]
  uint8_t flags;               ///< kTelemetry* bits of the last output decision
  uint16_t setpoint_age_ms;    ///< age of the last valid set-point [ms]
  uint32_t commands_rejected;  ///< laser commands not allowed in the current state
  uint32_t setpoints_ignored;  ///< YawSetpoints received in standalone mode
};

/// Data server: the last received scan (raw) and the last filtered scan. The
/// filtered buffer is lent out (filtered_owner, set under the gate) so that the
/// median filter and ND run outside the gate: critical sections stay short.
struct DataServer {
  enum Owner { kOwnerNone = 0, kOwnerDecode = 1, kOwnerNavigation = 2 };
  uint16_t raw[kMaxReadings];  ///< raw values (< 20 codes, else mm)
  size_t raw_count;            ///< [readings]
  uint32_t raw_seq;            ///< scans received
  uint32_t raw_sensor_ms;      ///< sensor timestamp, 24 bits [ms]
  uint32_t raw_received_ms;    ///< local time of reception [ms]
  core::scip::ScanGeometry geometry;
  float filtered[kMaxReadings];                ///< median-filtered ranges, REP-117 [m]
  uint8_t filtered_owner;                      ///< Owner: who is using `filtered` outside the gate
  core::scip::ScanGeometry filtered_geometry;  ///< geometry of the filtered scan
  size_t filtered_count;                       ///< [readings]
  uint32_t filtered_seq;                       ///< scans filtered (equals raw_seq of its source)
  int64_t filtered_stamp_ms;                   ///< unwrapped sensor timestamp [ms]
  uint32_t filtered_received_ms;               ///< local reception time of its raw scan [ms]
};

/// Navigation server: the yaw demand the output follows, and the summary of the
/// last on-chip navigation (standalone).
struct NavigationServer {
  float yaw_rad;         ///< current set-point [rad]
  uint32_t summary_seq;  ///< navigated scans
  core::link::NavSummary summary;
  core::link::NavObstacles obstacles;  ///< the summary's scan: nearest inside R per sector
};

}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_APP_SERVERS_HPP
