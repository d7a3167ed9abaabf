// Which navigator configuration a replay runs with: --config FILE (read as
// pasillo-navigator reads its --config), else the configuration recorded with
// the flight, else the built-in defaults (pasillo-navigator without --config).
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_REPLAY_CONFIG_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_REPLAY_CONFIG_HPP

#include <optional>
#include <string>

#include "components/cli/offline/recording.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace cli {

/// A configuration and where it came from (for the report).
struct ReplayConfig {
  core::NavigatorConfig config;
  std::string origin;  ///< "FILE", "recorded (...)", "built-in defaults"
};

/// THE HOOK for "the recorded configuration": the navigator YAML the recorder
/// attached to the recording for navigator `source`, as text. Always empty for
/// now: the recorder does not attach the components' configuration files yet
/// (they will be MCAP Attachment records; McapReader will expose them).
std::optional<std::string> recorded_navigator_yaml(const Recording& recording,
                                                   const std::string& source);

/// --config path, else the recorded one, else the defaults; false with *error
/// (one line naming the file, line and key) for a configuration that does not load.
bool choose_replay_config(const std::string& config_path, const Recording& recording,
                          const std::string& source, ReplayConfig* out, std::string* error);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_REPLAY_CONFIG_HPP
