// Fast DDS shared-memory files (/dev/shm/fastrtps_*, sem.fastrtps_*) that
// appeared during a launch and that no live process still maps or holds open.
#ifndef PASILLO_COMPONENTS_CLI_LAUNCH_SHM_CLEANUP_HPP
#define PASILLO_COMPONENTS_CLI_LAUNCH_SHM_CLEANUP_HPP

#include <set>
#include <string>

namespace pasillo {
namespace launch {

/// Names of the Fast DDS files now in `dir`.
std::set<std::string> fastdds_shm_files(const std::string& dir = "/dev/shm");

/// Removes the files of `dir` not in `before` that no process of this machine
/// maps or has open; returns how many were removed.
int remove_orphan_shm_files(const std::set<std::string>& before,
                            const std::string& dir = "/dev/shm");

}  // namespace launch
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_LAUNCH_SHM_CLEANUP_HPP
