// `pasillo launch`: loads the launch file, makes the run folder, supervises.
#include "components/cli/launch/launch_command.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "components/cli/commands.hpp"
#include "components/cli/launch/launch_file.hpp"
#include "components/cli/launch/supervisor.hpp"

namespace pasillo {
namespace cli {
namespace {

// Removes the run folder and what the processes left in it (symlinks, logs).
void remove_tree(const std::string& dir) {
  const std::string command = "rm -rf -- '" + dir + "'";
  if (std::system(command.c_str()) != 0)
    std::fprintf(stderr, "[launch] could not remove %s\n", dir.c_str());
}

}  // namespace

int run_launch(const LaunchOptions& options) {
  char run_dir[] = "/tmp/pasillo-launch-XXXXXX";
  if (::mkdtemp(run_dir) == nullptr) {
    std::fprintf(stderr, "pasillo launch: cannot create a run folder in /tmp\n");
    return 1;
  }
  if (options.domain_id >= 0)
    ::setenv("ROS_DOMAIN_ID", std::to_string(options.domain_id).c_str(), 1);
  launch::LaunchFile file;
  try {
    file = launch::load_launch_file(options.path, options.args, run_dir);
  } catch (const launch::LaunchError& e) {
    std::fprintf(stderr, "pasillo launch: %s\n", e.what());
    remove_tree(run_dir);
    return kExitBadInput;
  }
  if (options.dry_run) {
    for (const launch::ProcessSpec& p : file.processes) {
      std::printf("%s:", p.name.c_str());
      for (const auto& kv : p.env) std::printf(" %s=%s", kv.first.c_str(), kv.second.c_str());
      for (const std::string& word : p.argv) std::printf(" %s", word.c_str());
      std::printf("\n");
    }
    remove_tree(run_dir);
    return 0;
  }
  launch::SupervisorOptions supervisor;
  supervisor.program_dir = launch::executable_dir();
  const int status = launch::supervise(file, supervisor);
  remove_tree(run_dir);
  return status;
}

}  // namespace cli
}  // namespace pasillo
