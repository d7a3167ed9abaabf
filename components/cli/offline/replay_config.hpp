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

/// The navigator YAML `pasillo record --attach` stored with the flight, for
/// navigator `source`.
struct RecordedYaml {
  std::string name;  ///< the attachment's name, e.g. "navigator.yaml"
  std::string text;
};

/// True for an attachment that holds a navigator's configuration: a .yaml/.yml
/// whose name (without the extension) is "navigator", starts with "navigator"
/// ("navigator-nav_main.yaml"), or is the navigator id `source` ("nav_main.yaml").
bool is_navigator_attachment(const std::string& name, const std::string& source);

/// The navigator attachment for `source`: the one named for it
/// ("nav_main.yaml", "navigator-nav_main.yaml", "navigator_nav_main.yaml"), else the only
/// navigator attachment. nullopt when there is none; nullopt with *error (one
/// line asking for --config) when there are several and none is named for `source`,
/// or when the attachment cannot be read.
std::optional<RecordedYaml> recorded_navigator_yaml(const Recording& recording,
                                                    const std::string& source, std::string* error);

/// --config path, else the recorded one, else the defaults; false with *error
/// (one line naming the file, line and key) for a configuration that does not load.
bool choose_replay_config(const std::string& config_path, const Recording& recording,
                          const std::string& source, ReplayConfig* out, std::string* error);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_REPLAY_CONFIG_HPP
