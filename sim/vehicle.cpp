// Vehicle kinematics: exact first-order lag of the yaw rate per sub-step, then
// midpoint heading for the translation; exact discretisation of the drift.
#include "sim/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pasillo {
namespace sim {

Vehicle::Vehicle(const VehicleConfig& config, const Pose& start, uint64_t seed)
    : config_(config), state_{start, 0.0, 0.0}, random_(seed, 3) {
  const core::ConfigCheck check = config_.validate();
  if (!check.is_ok()) {
    throw std::invalid_argument(std::string("vehicle.") + check.field + ": " + check.reason);
  }
}

double Vehicle::commanded_rate(double pulse_us) const {
  const double u = std::clamp((pulse_us - config_.neutral_us) / config_.full_scale_us, -1.0, 1.0);
  return u * config_.max_yaw_rate_rad_s;
}

void Vehicle::step(double pulse_us, double dt_s) {
  if (!(dt_s > 0.0)) return;
  const double target = commanded_rate(pulse_us);
  const double r0 = state_.yaw_rate_rad_s;
  double r1 = target;
  double turned = target * dt_s;
  if (config_.yaw_lag_s > 0.0) {
    const double k = std::exp(-dt_s / config_.yaw_lag_s);
    r1 = target + (r0 - target) * k;
    turned = target * dt_s + (r0 - target) * config_.yaw_lag_s * (1.0 - k);
  }
  const double mid_yaw = state_.pose.yaw + 0.5 * turned;
  if (config_.drift_sigma_m_s > 0.0) {
    const double a = std::exp(-dt_s / config_.drift_tau_s);
    state_.drift_m_s =
        a * state_.drift_m_s + config_.drift_sigma_m_s * std::sqrt(1.0 - a * a) * random_.normal();
  }
  const double v = config_.speed_m_s, d = state_.drift_m_s * drift_scale_;
  state_.pose.x += (v * std::cos(mid_yaw) - d * std::sin(mid_yaw)) * dt_s;
  state_.pose.y += (v * std::sin(mid_yaw) + d * std::cos(mid_yaw)) * dt_s;
  state_.pose.yaw = std::remainder(state_.pose.yaw + turned, 2.0 * M_PI);
  state_.yaw_rate_rad_s = r1;
}

}  // namespace sim
}  // namespace pasillo
