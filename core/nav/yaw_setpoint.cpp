// Yaw set-point shaping: wrap, clamp, rate limit.
#include "core/nav/yaw_setpoint.hpp"

#include "core/common/math.hpp"

namespace pasillo {
namespace core {

ConfigCheck YawSetpointConfig::validate() const {
  return params_check(kYawSetpointParams, this, "yaw.");
}

YawSetpoint::YawSetpoint(const YawSetpointConfig& config)
    : config_(config), config_ok_(config.validate().is_ok()), value_(0.0f) {}

Status YawSetpoint::set_config(const YawSetpointConfig& config) {
  if (!config.validate().is_ok()) return Status::kInvalidArgument;
  config_ = config;
  config_ok_ = true;
  return Status::kOk;
}

float YawSetpoint::update(float target_rad, float dt_s) {
  if (!config_ok_ || !is_finite(target_rad) || abs_f(target_rad) > 16.0f * kPi ||
      !is_finite(dt_s) || dt_s <= 0.0f) {
    return hold();
  }
  float next = clamp_f(wrap_angle(target_rad), -config_.max_yaw_rad, config_.max_yaw_rad);
  if (config_.max_rate_rad_s > 0.0f) {
    const float step = config_.max_rate_rad_s * dt_s;
    next = clamp_f(next, value_ - step, value_ + step);
  }
  value_ = next;
  return value_;
}

float YawSetpoint::hold() {
  value_ = 0.0f;
  return value_;
}

}  // namespace core
}  // namespace pasillo
