// Yaw set-point shaping (thesis 4.2.3): the chosen direction, robot frame,
// radians, CCW positive, is the yaw correction; clamp it and limit its rate.
#ifndef PASILLO_CORE_NAV_YAW_SETPOINT_HPP
#define PASILLO_CORE_NAV_YAW_SETPOINT_HPP

#include "core/common/params.hpp"
#include "core/common/status.hpp"

namespace pasillo {
namespace core {

/// Clamp and rate limit of the yaw set-point (NavigatorConfig::yaw). Ranges and docs:
/// kYawSetpointParams.
struct YawSetpointConfig {
  float max_yaw_rad = 1.0f;     ///< [rad] |set-point| limit
  float max_rate_rad_s = 3.0f;  ///< [rad/s] set-point change per second (0: unlimited)

  /// Ok, or the offending field ("yaw.<name>") and why: kYawSetpointParams' check.
  ConfigCheck validate() const;
};

/// The description of YawSetpointConfig (core/nav/nav_params.cpp).
extern const ParamTable kYawSetpointParams;

/// Shapes successive yaw directions into set-points. The rate limit acts on
/// the set-point sequence (a relative correction), not on the vehicle's yaw.
class YawSetpoint {
 public:
  /// Starts at 0; an invalid config makes update() return its clamp-free hold (0).
  explicit YawSetpoint(const YawSetpointConfig& config);

  /// Replaces the configuration; kInvalidArgument (and no change) if invalid.
  Status set_config(const YawSetpointConfig& config);
  /// Next set-point toward target_rad [rad] after dt_s [s] (> 0): wrapped to
  /// (-pi, pi], clamped to +/-max_yaw_rad, changed by at most max_rate*dt.
  /// A non-finite (or |target| > 16 pi) target or a bad dt holds (returns 0).
  float update(float target_rad, float dt_s);
  /// Commands no turn at once (dead end, no data): the set-point becomes 0 [rad].
  float hold();
  /// Forgets the previous set-point (0).
  void reset() { value_ = 0.0f; }
  /// Last set-point [rad].
  float value() const { return value_; }

 private:
  YawSetpointConfig config_;
  bool config_ok_;
  float value_;
};

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_YAW_SETPOINT_HPP
