// Failsafe of the yaw output: the neutral pulse when the newest valid command
// is timeout_ms old or the state forbids driving, with telemetry flags and a
// count of watchdog trips; a valid stream resumes the output. A command's time
// is its set-point's arrival minus the age the set-point carries, so re-sends
// of an old command never keep the output alive.
#ifndef PASILLO_FIRMWARE_APP_FAILSAFE_HPP
#define PASILLO_FIRMWARE_APP_FAILSAFE_HPP

#include <stdint.h>

#include "core/common/params.hpp"
#include "core/common/status.hpp"

namespace pasillo {
namespace firmware {

/// Failsafe parameters. Ranges and docs: kFailsafeParams.
struct FailsafeConfig {
  uint32_t timeout_ms = 300u;  ///< [ms] set-point age that trips the failsafe

  /// Ok, or the offending field and why: kFailsafeParams' check.
  core::ConfigCheck validate() const;
};

/// The description of FailsafeConfig (failsafe.cpp).
extern const core::ParamTable kFailsafeParams;

/// What the output does now.
struct FailsafeDecision {
  bool drive;       ///< true: use the set-point; false: neutral pulse
  uint8_t flags;    ///< core::link::kTelemetryFailsafe / kTelemetryBadState bits
  uint16_t age_ms;  ///< age of the last valid set-point, saturated at 65535 [ms]
};

/// Tracks set-point freshness. A trip is counted on each change from driving
/// to neutral (stale set-point or bad state).
class Failsafe {
 public:
  explicit Failsafe(const FailsafeConfig& config) : config_(config) {}

  /// A valid set-point arrived at now_ms carrying a command age_ms old [ms]; only a command
  /// newer than the newest so far moves the watchdog.
  void on_valid_setpoint(uint32_t now_ms, uint16_t age_ms = 0u);
  /// Decides at now_ms [ms]; state_ok is false when the state forbids driving.
  FailsafeDecision evaluate(uint32_t now_ms, bool state_ok);
  /// Forgets the last set-point (e.g. on a state change): the next one is needed.
  void invalidate() { have_setpoint_ = false; }

  /// Failsafe entries since construction.
  uint16_t trips() const { return trips_; }

 private:
  FailsafeConfig config_;
  bool have_setpoint_ = false;
  uint32_t last_ms_ = 0u;  // time of the newest command [ms]
  bool driving_ = false;
  uint16_t trips_ = 0u;
};

}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_APP_FAILSAFE_HPP
