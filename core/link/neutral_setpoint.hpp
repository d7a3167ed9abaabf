// The neutral yaw set-point: what the ground sends the firmware when no valid
// command arrived within the deadline, and before a graceful exit (yaw 0, so
// the vehicle holds its heading).
#ifndef PASILLO_CORE_LINK_NEUTRAL_SETPOINT_HPP
#define PASILLO_CORE_LINK_NEUTRAL_SETPOINT_HPP

#include <stdint.h>

#include "core/link/messages.hpp"

namespace pasillo {
namespace core {
namespace link {

/// Yaw 0 [rad], no rate limit [rad/s], situation kNoValidData, method kAxis, stamped
/// `stamp_ms` (ground time, low 32 bits) [ms].
YawSetpoint neutral_setpoint(uint32_t stamp_ms);

}  // namespace link
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_LINK_NEUTRAL_SETPOINT_HPP
