// `pasillo param list|describe|get|set|dump|load NODE ...`: a running node's parameters
// over DDS (components/common/params, docs/CLI_LIVE.md). Exit status: 0 answered and
// accepted, 1 refused (the node's reason on one line), 2 bad usage, 3 no reply in time.
#ifndef PASILLO_COMPONENTS_CLI_PARAM_PARAM_COMMAND_HPP
#define PASILLO_COMPONENTS_CLI_PARAM_PARAM_COMMAND_HPP

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "components/cli/commands.hpp"

namespace pasillo {
namespace cli {

/// Exit status of `pasillo param` when the node did not answer in time.
constexpr int kExitNoReply = 3;

/// Options of `pasillo param`.
struct ParamOptions {
  DdsOptions dds;                 ///< where to join DDS
  std::string action;             ///< list | describe | get | set | dump | load
  std::string node;               ///< target node name (a navigator's --id, filter, ...)
  std::vector<std::string> args;  ///< keys (describe, get), KEY=VALUE (set), FILE (load)
  std::string format = "text";    ///< text | json
  double timeout_s = 5.0;         ///< [s] wait for the node's reply
  bool save = false;              ///< set/load: also write the node's YAML file
};

/// Adds `param` with its actions to app; returns the `param` subcommand (selected when
/// parsed; its DDS options are the caller's to add).
CLI::App* add_param_command(CLI::App& app, ParamOptions* options);
/// Runs the parsed action; returns the exit status above.
int run_param(const ParamOptions& options);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_PARAM_PARAM_COMMAND_HPP
