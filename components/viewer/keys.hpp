// The viewer's keys and what they send: a method for every navigator or the
// next navigator as the active one (rt/nav_select, as `pasillo nav select`),
// laser init / start / stop (rt/laser_cmd, as `pasillo laser ...`), the shown
// navigator's parameter to tune and a step of it (rt/param_request, as `pasillo param
// set`), a snapshot, quit. Free of DDS entities, so that the mapping is unit-tested.
#ifndef PASILLO_COMPONENTS_VIEWER_KEYS_HPP
#define PASILLO_COMPONENTS_VIEWER_KEYS_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "pasillo/msg/LaserCommand.h"
#include "pasillo/msg/NavigatorSelect.h"

namespace pasillo {
namespace viewer {

/// What a key does.
enum class ActionKind : uint8_t {
  kNone = 0,       ///< not a viewer key
  kMethod,         ///< code: YawCommand method for every navigator
  kNextNavigator,  ///< make the next navigator seen on rt/nav_telemetry the active one
  kLaser,          ///< code: LaserCommand_Constants::INIT / START / STOP
  kParamSelect,    ///< code 1: the next tuned parameter, 0: the previous one
  kParamStep,      ///< code 1: step the selected parameter up, 0: down
  kSnapshot,       ///< write the --snapshot file now
  kQuit,           ///< end the viewer
};

/// A key's action; code is the method or laser command.
struct KeyAction {
  ActionKind kind = ActionKind::kNone;
  uint8_t code = 0;
};

/// The action of a key code as cv::waitKey returns it (-1: no key).
KeyAction action_for_key(int key);
/// One line per key, for the status panel and --help.
std::vector<std::string> key_help();

/// A broadcast selection: every navigator switches to method (as `pasillo nav select nd`).
pasillo::msg::NavigatorSelect method_selection(uint8_t method);
/// Makes navigator id the active writer of rt/yaw_cmd, method kept (as `pasillo nav select ID`).
pasillo::msg::NavigatorSelect navigator_selection(const std::string& id);
/// The id after current in ids (sorted), wrapping; the first when current is not there;
/// empty when ids is empty.
std::string next_navigator(const std::vector<std::string>& ids, const std::string& current);
/// A laser command (LaserCommand_Constants::*) stamped now.
pasillo::msg::LaserCommand laser_command(uint8_t command);

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_KEYS_HPP
