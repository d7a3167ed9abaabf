// `pasillo launch FILE`: runs the processes of a launch file under the supervisor.
#ifndef PASILLO_COMPONENTS_CLI_LAUNCH_LAUNCH_COMMAND_HPP
#define PASILLO_COMPONENTS_CLI_LAUNCH_LAUNCH_COMMAND_HPP

#include <string>
#include <vector>

namespace pasillo {
namespace cli {

struct LaunchOptions {
  std::string path;               ///< launch file
  std::vector<std::string> args;  ///< --arg name=value overrides
  int domain_id = -1;             ///< >= 0: ROS_DOMAIN_ID for every process
  bool dry_run = false;           ///< print the expanded processes and exit
};

/// Exit status: see launch::supervise(); 2 for a bad file or argument.
int run_launch(const LaunchOptions& options);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_LAUNCH_LAUNCH_COMMAND_HPP
