// Names of the codes the viewer shows (the constants of the IDL types).
#include "components/viewer/labels.hpp"

#include "core/nav/navigator.hpp"
#include "pasillo/msg/FirmwareTelemetry.h"
#include "pasillo/msg/LaserState.h"

namespace pasillo {
namespace viewer {

std::string method_label(uint8_t code) {
  if (code <= static_cast<uint8_t>(core::Method::kNd)) {
    return core::method_name(static_cast<core::Method>(code));
  }
  return "method " + std::to_string(code);
}

std::string situation_label(uint8_t code) {
  if (code <= static_cast<uint8_t>(core::Situation::kNoValidData)) {
    return core::situation_name(static_cast<core::Situation>(code));
  }
  return "situation " + std::to_string(code);
}

std::string laser_state_label(uint8_t code) {
  namespace s = pasillo::msg::LaserState_Constants;
  switch (code) {
    case s::UNINITIALISED: return "uninitialised";
    case s::STOPPED: return "stopped";
    case s::SENDING: return "sending";
    default: return "state " + std::to_string(code);
  }
}

std::string firmware_mode_label(uint8_t code) {
  namespace f = pasillo::msg::FirmwareTelemetry_Constants;
  switch (code) {
    case f::MODE_COMPANION: return "companion";
    case f::MODE_STANDALONE: return "standalone";
    default: return "mode " + std::to_string(code);
  }
}

}  // namespace viewer
}  // namespace pasillo
