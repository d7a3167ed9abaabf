// Streaming read throughput of McapReader on one file: every message through
// the chunk indexes (indexed), in log-time order by merging chunks (logtime),
// by the linear scan (scan), or check() (check: scan, every CRC, every index).
// Prints the file's size, the time, MB/s of file bytes and of message bytes,
// the reader's largest buffers and the process's peak RSS; times are medians
// of REPEATS. Usage: mcap_read_bench FILE [indexed|logtime|scan|check] [REPEATS]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "components/common/mcap/reader.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mcap_read_bench FILE [indexed|logtime|scan|check] [REPEATS]\n");
    return 2;
  }
  const std::string mode = argc > 2 ? argv[2] : "indexed";
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 1;
  std::vector<double> times;
  uint64_t messages = 0;
  uint64_t message_bytes = 0;
  uint64_t file_bytes = 0;
  uint64_t buffers = 0;
  for (int i = 0; i < repeats; ++i) {
    pasillo::mcap::McapReader reader;
    const auto start = std::chrono::steady_clock::now();
    if (!reader.open(argv[1])) {
      std::fprintf(stderr, "mcap_read_bench: %s\n", reader.error().c_str());
      return 1;
    }
    messages = 0;
    message_bytes = 0;
    auto count = [&](const pasillo::mcap::MessageRef& m) {
      ++messages;
      message_bytes += m.message.size;
      return true;
    };
    if (mode == "indexed") {
      reader.for_each_message(count);
    } else if (mode == "logtime") {
      reader.for_each_message_by_log_time(count);
    } else if (mode == "scan") {
      reader.for_each_scanned_message(count);
    } else {
      const auto problems = reader.check();
      if (!problems.empty()) std::fprintf(stderr, "%s\n", problems.front().c_str());
      messages = reader.scanned_statistics().message_count;
    }
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    times.push_back(s);
    file_bytes = reader.file_size();
    buffers = reader.peak_buffer_bytes();
  }
  std::sort(times.begin(), times.end());
  const double median_s = times[times.size() / 2];
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  std::printf(
      "%s %s: %.1f MB in %.3f s (median of %d): %.0f MB/s of file, %.0f MB/s of messages; "
      "%llu messages; reader buffers %.2f MB; peak RSS %.1f MB\n",
      argv[1], mode.c_str(), static_cast<double>(file_bytes) / 1e6, median_s, repeats,
      static_cast<double>(file_bytes) / 1e6 / median_s,
      static_cast<double>(message_bytes) / 1e6 / median_s,
      static_cast<unsigned long long>(messages), static_cast<double>(buffers) / 1e6,
      static_cast<double>(usage.ru_maxrss) / 1024.0);
  return 0;
}
