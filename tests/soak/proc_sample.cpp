// Reading /proc/PID/{status,stat,fd}.
#include "tests/soak/proc_sample.hpp"

#include <dirent.h>
#include <time.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

namespace pasillo {
namespace soak {
namespace {

double monotonic_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Entries of a folder other than . and ..; -1 when it cannot be opened.
int count_entries(const std::string& path) {
  DIR* dir = ::opendir(path.c_str());
  if (dir == nullptr) return -1;
  int n = 0;
  while (const dirent* e = ::readdir(dir)) {
    if (e->d_name[0] != '.') ++n;
  }
  ::closedir(dir);
  return n;
}

}  // namespace

std::optional<ProcSample> read_proc_sample(pid_t pid) {
  const std::string base = "/proc/" + std::to_string(pid);
  ProcSample s;
  s.at_s = monotonic_s();
  std::ifstream status(base + "/status");
  bool have_rss = false, have_threads = false;
  for (std::string line; std::getline(status, line);) {
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "VmRSS:") have_rss = static_cast<bool>(in >> s.rss_kib);
    if (key == "Threads:") have_threads = static_cast<bool>(in >> s.threads);
  }
  // /proc/PID/stat: "pid (comm) state ..." - comm may hold spaces, so count from the last ')'.
  std::ifstream stat_file(base + "/stat");
  std::string stat((std::istreambuf_iterator<char>(stat_file)), std::istreambuf_iterator<char>());
  const std::size_t close = stat.rfind(')');
  if (!have_rss || !have_threads || close == std::string::npos) return std::nullopt;
  std::istringstream fields(stat.substr(close + 1));
  std::string field;
  uint64_t utime = 0, stime = 0;
  // After ')': state is field 3; utime and stime are fields 14 and 15.
  for (int i = 3; i <= 13 && fields >> field; ++i) {
  }
  if (!(fields >> utime >> stime)) return std::nullopt;
  s.cpu_ticks = utime + stime;
  s.fds = count_entries(base + "/fd");
  if (s.fds < 0) return std::nullopt;
  return s;
}

double cpu_percent(const ProcSample& before, const ProcSample& after) {
  static const double ticks_per_s = static_cast<double>(::sysconf(_SC_CLK_TCK));
  const double wall = after.at_s - before.at_s;
  if (wall <= 0.0 || after.cpu_ticks < before.cpu_ticks) return 0.0;
  return 100.0 * static_cast<double>(after.cpu_ticks - before.cpu_ticks) / ticks_per_s / wall;
}

}  // namespace soak
}  // namespace pasillo
