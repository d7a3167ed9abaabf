// `pasillo bag info|export|check|recover`: the subcommands' options and their
// registration on the command line (the commands themselves: bag.hpp).
#ifndef PASILLO_COMPONENTS_CLI_BAG_BAG_COMMAND_HPP
#define PASILLO_COMPONENTS_CLI_BAG_BAG_COMMAND_HPP

#include <CLI/CLI.hpp>

#include <string>

namespace pasillo {
namespace cli {

/// Options of `pasillo bag ...`.
struct BagOptions {
  std::string path;                     ///< the recording (MCAP)
  std::string info_format = "text";     ///< info: text | json
  std::string topic;                    ///< export: "/scan" or "rt/scan"
  std::string export_format = "jsonl";  ///< export: jsonl | csv
  std::string output;                   ///< recover: "" = FILE.recovered.mcap
  CLI::App* info = nullptr;
  CLI::App* export_cmd = nullptr;
  CLI::App* check = nullptr;
  CLI::App* recover = nullptr;
};

/// Adds `bag` and its subcommands to app; returns `bag` (selected when parsed).
CLI::App* add_bag_command(CLI::App& app, BagOptions* options);
/// Runs the selected subcommand; its exit status.
int run_bag(const BagOptions& options);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_BAG_BAG_COMMAND_HPP
