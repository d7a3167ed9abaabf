// Processes of a chaos flight: start one (own process group, output to a
// file), run a helper command to completion, find the processes a supervisor
// started (by parent pid and command line), wait with a timeout. The harness
// only ever signals pids it started or that its own children started.
#ifndef PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_PROCESS_HPP
#define PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_PROCESS_HPP

#include <sys/types.h>

#include <string>
#include <vector>

namespace pasillo {
namespace cli {
namespace chaos {

/// Starts argv (argv[0] a path) in its own process group, stdout and stderr appended to
/// log_path; the pid, or -1 with *error.
pid_t spawn(const std::vector<std::string>& argv, const std::string& log_path, std::string* error);
/// Runs argv (looked up in PATH) to completion with `input` on its stdin and its output
/// discarded; the exit status, or -1 if it could not run.
int run_command(const std::vector<std::string>& argv, const std::string& input = "");
/// Waits for pid at most timeout_s [s]; true (with *status, waitpid's) once it ended.
bool wait_for(pid_t pid, double timeout_s, int* status);
/// SIGTERM to pid's group, SIGKILL after timeout_s [s]; reaps it.
void stop_process(pid_t pid, double timeout_s);

/// One process seen in /proc.
struct ProcInfo {
  pid_t pid = 0;
  pid_t ppid = 0;
  std::vector<std::string> argv;
};
/// Every process in /proc whose parent is ppid.
std::vector<ProcInfo> children_of(pid_t ppid);
/// The child of ppid whose argv[0] ends with program and, if `arg` is not empty, whose
/// command line holds arg; 0 when none.
pid_t find_child(pid_t ppid, const std::string& program, const std::string& arg);

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_PROCESS_HPP
