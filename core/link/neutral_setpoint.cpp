// The neutral yaw set-point (see neutral_setpoint.hpp).
#include "core/link/neutral_setpoint.hpp"

#include "core/nav/navigator.hpp"

namespace pasillo {
namespace core {
namespace link {

YawSetpoint neutral_setpoint(uint32_t stamp_ms) {
  YawSetpoint sp{};
  sp.yaw_rad = 0.0f;
  sp.yaw_rate_limit_rad_s = 0.0f;
  sp.stamp_ms = stamp_ms;
  sp.situation = static_cast<uint8_t>(Situation::kNoValidData);
  sp.method = static_cast<uint8_t>(Method::kAxis);
  return sp;
}

}  // namespace link
}  // namespace core
}  // namespace pasillo
