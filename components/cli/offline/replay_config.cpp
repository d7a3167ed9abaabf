// Picking the replay's navigator configuration (see replay_config.hpp).
#include "components/cli/offline/replay_config.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "components/common/config/config.hpp"

namespace pasillo {
namespace cli {
namespace {

// The navigator's own loader reads files: the recorded text goes through a scratch file.
bool load_yaml_text(const std::string& text, const std::string& name, core::NavigatorConfig* out,
                    std::string* error) {
  char path[] = "/tmp/pasillo-replay-config-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) {
    *error = name + ": cannot make a scratch file for it";
    return false;
  }
  close(fd);
  std::ofstream(path) << text;
  bool ok = true;
  try {
    *out = config::load_navigator_config(path);
  } catch (const config::ConfigError& e) {
    *error = name + ": " + e.what();
    ok = false;
  }
  std::remove(path);
  return ok;
}

}  // namespace

std::optional<std::string> recorded_navigator_yaml(const Recording& /*recording*/,
                                                   const std::string& /*source*/) {
  // To do when the recorder attaches configuration files: return the text of the
  // attachment holding `source`'s navigator YAML (and say which in the origin).
  return std::nullopt;
}

bool choose_replay_config(const std::string& config_path, const Recording& recording,
                          const std::string& source, ReplayConfig* out, std::string* error) {
  if (!config_path.empty()) {
    try {
      out->config = config::load_navigator_config(config_path);
    } catch (const config::ConfigError& e) {
      *error = std::string("--config: ") + e.what();
      return false;
    }
    out->origin = config_path;
    return true;
  }
  if (const std::optional<std::string> yaml = recorded_navigator_yaml(recording, source)) {
    out->origin = "recorded with the flight";
    return load_yaml_text(*yaml, recording.path() + ": recorded navigator configuration",
                          &out->config, error);
  }
  out->config = core::NavigatorConfig();
  out->origin = "built-in defaults (no --config, and the recording carries none)";
  return true;
}

}  // namespace cli
}  // namespace pasillo
