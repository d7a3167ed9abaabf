// Launch files (deploy/**/launch/*.yaml): the processes `pasillo launch` starts,
// in order, with their arguments, environment, readiness and restart policy.
// Values may use ${name} and ${name:-default}: launch arguments first, then
// the built-ins (run_dir, launch_dir), then the environment.
#ifndef PASILLO_COMPONENTS_CLI_LAUNCH_LAUNCH_FILE_HPP
#define PASILLO_COMPONENTS_CLI_LAUNCH_LAUNCH_FILE_HPP

#include <map>
#include <stdexcept>
#include <string>
#include <vector>
#include "components/common/one_line.hpp"

namespace pasillo {
namespace launch {

/// A bad launch file or argument: "<file>:<line>: <what>", one line.
class LaunchError : public std::runtime_error {
 public:
  /// what, with control characters escaped (one_line): always one line.
  explicit LaunchError(const std::string& what) : std::runtime_error(one_line(what)) {}
};

/// When a process that exited is started again.
enum class RestartPolicy { kNever, kOnFailure, kAlways };

/// One process of a launch file, with every ${...} expanded.
struct ProcessSpec {
  std::string name;                        ///< log prefix, unique in the file
  std::vector<std::string> argv;           ///< program (PATH or the pasillo folder) and arguments
  std::map<std::string, std::string> env;  ///< added to the launcher's environment
  RestartPolicy restart = RestartPolicy::kOnFailure;
  bool required = false;          ///< when it ends for good, the launch stops everything
  std::string ready_path;         ///< start the next process once this path exists
  double ready_timeout_s = 10.0;  ///< [s] give up (and stop) if ready_path does not appear
  double stop_timeout_s = 5.0;    ///< [s] SIGTERM -> SIGKILL grace
  int max_restarts = -1;          ///< < 0: unlimited
};

/// A parsed launch file.
struct LaunchFile {
  std::string path;                         ///< the file it came from
  std::map<std::string, std::string> args;  ///< launch arguments after overrides
  std::vector<ProcessSpec> processes;       ///< in start order
};

/// Reads `path`; `overrides` ("name=value") replace declared arguments (an
/// undeclared name is an error); `run_dir` is the value of ${run_dir}.
LaunchFile load_launch_file(const std::string& path, const std::vector<std::string>& overrides,
                            const std::string& run_dir);

/// Expands ${name} / ${name:-default} in `text` from `vars`, then the
/// environment; throws LaunchError("<where>: ...") for an unknown name or a bad reference.
std::string expand(const std::string& text, const std::map<std::string, std::string>& vars,
                   const std::string& where);

}  // namespace launch
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_LAUNCH_LAUNCH_FILE_HPP
