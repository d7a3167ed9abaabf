// Names of the codes the viewer shows: method, situation, laser state, firmware mode.
#ifndef PASILLO_COMPONENTS_VIEWER_LABELS_HPP
#define PASILLO_COMPONENTS_VIEWER_LABELS_HPP

#include <cstdint>
#include <string>

namespace pasillo {
namespace viewer {

/// "axis", "potential", "nd", or "method <code>" for an unknown YawCommand method code.
std::string method_label(uint8_t code);
/// "free", "avoiding", "gap", ... or "situation <code>" (YawCommand situation codes).
std::string situation_label(uint8_t code);
/// "uninitialised", "stopped", "sending" or "state <code>" (LaserState codes).
std::string laser_state_label(uint8_t code);
/// "companion", "standalone" or "mode <code>" (FirmwareTelemetry modes).
std::string firmware_mode_label(uint8_t code);

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_LABELS_HPP
