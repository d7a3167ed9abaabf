// The viewer's keys (see keys.hpp) and the samples they send.
#include "components/viewer/keys.hpp"

#include <algorithm>

#include "components/common/dds/conversions.hpp"
#include "pasillo/msg/YawCommand.h"

namespace pasillo {
namespace viewer {
namespace {

// A method code outside 0..2: the navigator keeps its method (components/navigator/selection.cpp).
constexpr uint8_t kKeepMethod = 255;

}  // namespace

KeyAction action_for_key(int key) {
  namespace y = pasillo::msg::YawCommand_Constants;
  namespace l = pasillo::msg::LaserCommand_Constants;
  if (key < 0) return {};
  switch (key & 0xFF) {
    case '1': return {ActionKind::kMethod, y::METHOD_AXIS};
    case '2': return {ActionKind::kMethod, y::METHOD_POTENTIAL};
    case '3': return {ActionKind::kMethod, y::METHOD_ND};
    case 'n': return {ActionKind::kNextNavigator, 0};
    case 'i': return {ActionKind::kLaser, l::INIT};
    case 's': return {ActionKind::kLaser, l::START};
    case 'x': return {ActionKind::kLaser, l::STOP};
    case ']': return {ActionKind::kParamSelect, 1};
    case '[': return {ActionKind::kParamSelect, 0};
    case '+':
    case '=': return {ActionKind::kParamStep, 1};
    case '-': return {ActionKind::kParamStep, 0};
    case 'p': return {ActionKind::kSnapshot, 0};
    case 'q':
    case 27: return {ActionKind::kQuit, 0};
    default: return {};
  }
}

std::vector<std::string> key_help() {
  return {"1 / 2 / 3  method axis / potential / nd (all)",
          "n          next navigator takes rt/yaw_cmd",
          "i / s / x  laser init / start / stop",
          "[ ] + -    pick / step a navigator parameter",
          "p          snapshot now (--snapshot)",
          "q, Esc     quit"};
}

pasillo::msg::NavigatorSelect method_selection(uint8_t method) {
  pasillo::msg::NavigatorSelect msg;
  msg.target("");
  msg.method(method);
  msg.active(true);
  msg.strength(-1);
  return msg;
}

pasillo::msg::NavigatorSelect navigator_selection(const std::string& id) {
  pasillo::msg::NavigatorSelect msg;
  msg.target(id);
  msg.method(kKeepMethod);
  msg.active(true);
  msg.strength(-1);
  return msg;
}

std::string next_navigator(const std::vector<std::string>& ids, const std::string& current) {
  if (ids.empty()) return "";
  const auto it = std::find(ids.begin(), ids.end(), current);
  if (it == ids.end() || it + 1 == ids.end()) return ids.front();
  return *(it + 1);
}

pasillo::msg::LaserCommand laser_command(uint8_t command) {
  pasillo::msg::LaserCommand msg;
  msg.stamp(dds::now_time());
  msg.command(command);
  return msg;
}

}  // namespace viewer
}  // namespace pasillo
