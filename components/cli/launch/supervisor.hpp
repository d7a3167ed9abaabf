// Supervisor of a launch: starts the processes in order (each in its own
// process group, its output prefixed with its name), restarts one that
// exits with exponential back-off, and on SIGINT/SIGTERM stops them all in
// reverse order (SIGTERM, then SIGKILL after the grace time), leaving no
// process and no Fast DDS /dev/shm file of theirs behind.
#ifndef PASILLO_COMPONENTS_CLI_LAUNCH_SUPERVISOR_HPP
#define PASILLO_COMPONENTS_CLI_LAUNCH_SUPERVISOR_HPP

#include <cstdio>
#include <string>

#include "components/cli/launch/launch_file.hpp"

namespace pasillo {
namespace launch {

/// Restart back-off: the delay doubles from initial_s up to max_s, and starts
/// again from initial_s once a process ran for reset_after_s.
struct Backoff {
  double initial_s = 0.5;       ///< [s]
  double max_s = 8.0;           ///< [s]
  double reset_after_s = 10.0;  ///< [s]
  /// Delay before restart number `consecutive` (1, 2, ...) [s].
  double delay_s(int consecutive) const;
};

struct SupervisorOptions {
  Backoff backoff;
  std::string program_dir;  ///< searched before PATH for a program without '/'
  FILE* out = stdout;       ///< where prefixed lines go
};

/// Runs `launch` until a signal, or until a required process ends for good.
/// Returns the exit status: 0 after a clean stop on a signal, the required
/// process's status when it ended the launch, 1 when a process never became
/// ready or could not be started.
int supervise(const LaunchFile& launch, const SupervisorOptions& options);

/// Folder of the running executable (the component programs live beside pasillo);
/// "" when /proc/self/exe cannot be read.
std::string executable_dir();

}  // namespace launch
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_LAUNCH_SUPERVISOR_HPP
