// Fast DDS's shared-memory files (fastrtps_*, sem.fastrtps_*, fast_datasharing_*)
// in /dev/shm that no live process uses: leftovers of processes that did not shut
// down cleanly. A file is in use when a process maps it or holds it open
// (/proc/*/maps, /proc/*/fd); a port's lock and semaphore files count as used
// with their segment.
#ifndef PASILLO_COMPONENTS_CLI_DOCTOR_SHM_LEFTOVERS_HPP
#define PASILLO_COMPONENTS_CLI_DOCTOR_SHM_LEFTOVERS_HPP

#include <string>
#include <vector>

namespace pasillo {
namespace doctor {

/// True for a file name Fast DDS makes in /dev/shm.
bool is_fastdds_shm_name(const std::string& name);

/// What a look at the shared-memory folder found.
struct ShmScan {
  std::vector<std::string> unused;  ///< Fast DDS file names no live process uses, sorted
  std::size_t in_use = 0;           ///< Fast DDS files some process uses
  std::size_t unreadable = 0;       ///< processes whose maps/fd could not be read
};

/// Scans `dir` (normally /dev/shm) against every process in /proc.
ShmScan scan_shm(const std::string& dir);
/// Removes `dir`/name for each name; the names it could not remove.
std::vector<std::string> remove_files(const std::string& dir,
                                      const std::vector<std::string>& names);

}  // namespace doctor
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_DOCTOR_SHM_LEFTOVERS_HPP
