// `pasillo config describe [COMPONENT]`: every parameter of a component's
// configuration from its table (core/common/params.hpp), as a text table or
// Markdown (docs/PARAMETERS.md is generated with it).
#ifndef PASILLO_COMPONENTS_CLI_CONFIG_CONFIG_COMMAND_HPP
#define PASILLO_COMPONENTS_CLI_CONFIG_CONFIG_COMMAND_HPP

#include <string>

#include <CLI/CLI.hpp>

namespace pasillo {
namespace cli {

/// Options of `pasillo config describe`.
struct ConfigDescribeOptions {
  std::string component;         ///< laser, filter, navigator, gateway, firmware; empty: all
  std::string format = "table";  ///< table | markdown
};

/// Adds `config describe` to app; returns the describe subcommand (selected when parsed).
CLI::App* add_config_command(CLI::App& app, ConfigDescribeOptions* options);
/// Prints the listing; 0, or kExitBadInput for an unknown component.
int run_config_describe(const ConfigDescribeOptions& options);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_CONFIG_CONFIG_COMMAND_HPP
