// One process's resources read from /proc/PID: resident memory, open file
// descriptors, threads and CPU time; and CPU use between two readings.
#ifndef PASILLO_TESTS_SOAK_PROC_SAMPLE_HPP
#define PASILLO_TESTS_SOAK_PROC_SAMPLE_HPP

#include <sys/types.h>

#include <cstdint>
#include <optional>

namespace pasillo {
namespace soak {

/// What /proc says about one process at one moment.
struct ProcSample {
  int64_t rss_kib = 0;     ///< [KiB] VmRSS of /proc/PID/status
  int fds = 0;             ///< entries of /proc/PID/fd
  int threads = 0;         ///< Threads of /proc/PID/status
  uint64_t cpu_ticks = 0;  ///< utime + stime of /proc/PID/stat [clock ticks]
  double at_s = 0.0;       ///< [s] CLOCK_MONOTONIC when read
};

/// Reads /proc/PID; nullopt when the process is gone (or not readable).
std::optional<ProcSample> read_proc_sample(pid_t pid);

/// CPU use between two readings of one process, as % of one core.
double cpu_percent(const ProcSample& before, const ProcSample& after);

}  // namespace soak
}  // namespace pasillo

#endif  // PASILLO_TESTS_SOAK_PROC_SAMPLE_HPP
