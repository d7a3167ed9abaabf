// chain_latency: figures of the process chain over loopback DDS (issue 3, section 5),
// printed, never asserted.
//   latency: emulator -> pasillo-laser -> pasillo-filter -> pasillo-navigator -> rt/yaw_cmd,
//            from the emulator's write of a frame's last byte (--timing-log) to the
//            YawCommand at this tool's reader: p50, p99, max, drops. With
//            CHAIN_LATENCY_DUMP=FILE set, every command and frame time is written to FILE.
//   stream:  this tool publishes rt/scan (UTM-30LX class, 1081 readings) at a fixed rate into
//            pasillo-filter -> pasillo-navigator and counts rt/yaw_cmd samples against scans.
#include <sched.h>
#include <time.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/node.hpp"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/bench/chain/corridor_scan.hpp"
#include "tests/kit/child_process.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace fdds = eprosima::fastdds::dds;

const std::string kProfiles = std::string(PASILLO_SOURCE_DIR) + "/deploy/profiles";
const std::string kLog = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";

int64_t mono_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

int64_t real_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

// CLOCK_REALTIME minus CLOCK_MONOTONIC, from the tightest of a few brackets [ns].
int64_t realtime_minus_monotonic() {
  int64_t best_width = INT64_MAX;
  int64_t best = 0;
  for (int i = 0; i < 50; ++i) {
    const int64_t a = mono_ns();
    const int64_t r = real_ns();
    const int64_t b = mono_ns();
    if (b - a < best_width) {
      best_width = b - a;
      best = r - (a + (b - a) / 2);
    }
  }
  return best;
}

// argv under `chrt -f priority` when priority > 0 (chrt execs: the pid stays the program's).
std::vector<std::string> with_priority(int priority, std::vector<std::string> argv) {
  if (priority <= 0) return argv;
  argv.insert(argv.begin(), {"/usr/bin/chrt", "-f", std::to_string(priority)});
  return argv;
}

// SCHED_FIFO for this process and the threads it creates from now on; false if refused.
bool make_this_process_fifo(int priority) {
  if (priority <= 0) return true;
  sched_param param{};
  param.sched_priority = priority;
  return ::sched_setscheduler(0, SCHED_FIFO, &param) == 0;
}

bool wait_until(const std::function<bool()>& pred, double timeout_s) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (!pred()) {
    if (Clock::now() >= end) return pred();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// Percentile q in 0..1 of sorted values (nearest rank).
double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return NAN;
  const double rank = std::ceil(q * static_cast<double>(sorted.size()));
  const std::size_t i = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return sorted[std::min(i, sorted.size() - 1)];
}

void print_latency(const char* what, std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  std::printf("%s: n=%zu p50=%.3f ms p99=%.3f ms max=%.3f ms min=%.3f ms\n", what, ms.size(),
              percentile(ms, 0.5), percentile(ms, 0.99), ms.empty() ? NAN : ms.back(),
              ms.empty() ? NAN : ms.front());
}

// The "stopped ..." line a component logs with its counters at exit.
std::string stop_line(const pasillo::kit::ChildProcess& p) {
  std::istringstream in(p.stderr_text());
  std::string line, found;
  while (std::getline(in, line)) {
    if (line.find("stopped") != std::string::npos) found = line;
  }
  const std::size_t at = found.find("stopped");
  return at == std::string::npos ? std::string("(no stop line)") : found.substr(at);
}

// One YawCommand as received by this tool.
struct Received {
  int64_t at_mono_ns;
  int64_t stamp_ns;  // YawCommand.stamp, CLOCK_REALTIME based (the scan's stamp)
  uint32_t sequence;
};

// This tool's participant with a reader of rt/yaw_cmd.
class YawListener {
 public:
  YawListener(int domain, std::size_t expected) {
    records_.reserve(expected + 1000);
    pasillo::dds::NodeOptions options;
    options.name = "chain-latency";
    options.profiles_dir = kProfiles;
    options.domain_id = domain;
    node_ = std::make_unique<pasillo::dds::Node>(options);
    node_->make_reader<pasillo::msg::YawCommandPubSubType>(
        "rt/yaw_cmd", "yaw_cmd",
        [this](const pasillo::msg::YawCommand& m, const fdds::SampleInfo&) {
          const int64_t at = mono_ns();
          std::lock_guard<std::mutex> lock(mutex_);
          records_.push_back(Received{
              at, static_cast<int64_t>(m.stamp().sec()) * 1000000000LL + m.stamp().nanosec(),
              m.sequence_number()});
          changed_.notify_all();
        });
  }
  pasillo::dds::Node& node() { return *node_; }
  /// Also records (receive time, stamp) of every LaserScan on `topic` into slot 0 or 1.
  void add_scan_reader(const char* topic, int slot) {
    scan_records_[slot].reserve(records_.capacity());
    node_->make_reader<sensor_msgs::msg::LaserScanPubSubType>(
        topic, "sensor_data",
        [this, slot](const sensor_msgs::msg::LaserScan& m, const fdds::SampleInfo&) {
          const int64_t at = mono_ns();
          std::lock_guard<std::mutex> lock(mutex_);
          scan_records_[slot].push_back(
              Received{at,
                       static_cast<int64_t>(m.header().stamp().sec()) * 1000000000LL +
                           m.header().stamp().nanosec(),
                       0});
        });
  }
  std::vector<Received> scan_records(int slot) {
    std::lock_guard<std::mutex> lock(mutex_);
    return scan_records_[slot];
  }
  std::size_t count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return records_.size();
  }
  std::vector<Received> records() {
    std::lock_guard<std::mutex> lock(mutex_);
    return records_;
  }
  void close() { node_.reset(); }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Received> records_;
  std::vector<Received> scan_records_[2];
  std::unique_ptr<pasillo::dds::Node> node_;
};

struct FrameTime {
  uint32_t sensor_ms;
  int64_t written_mono_ns;
};

std::vector<FrameTime> read_timing_log(const std::string& path) {
  std::vector<FrameTime> frames;
  std::ifstream in(path);
  uint32_t ms = 0;
  long long ns = 0;
  while (in >> ms >> ns) frames.push_back(FrameTime{ms, ns});
  return frames;
}

int run_latency(int scans, int warmup, int period_ms, const std::string& method, int fifo,
                bool stages) {
  if (!make_this_process_fifo(fifo)) {
    std::fprintf(stderr, "chain_latency: SCHED_FIFO refused\n");
    return 1;
  }
  pasillo::kit::ShmGuard shm;
  const int domain = pasillo::kit::fresh_domain_id();
  const std::vector<std::string> env = pasillo::kit::component_env(domain, kProfiles);
  char dir_template[] = "/tmp/pasillo-chain-latency-XXXXXX";
  if (::mkdtemp(dir_template) == nullptr) {
    std::fprintf(stderr, "chain_latency: cannot make a temporary folder\n");
    return 1;
  }
  const std::string dir = dir_template;
  const std::string link = dir + "/urg";
  const std::string timing = dir + "/timing.txt";
  // Removes the timing log and the folder on every return (the emulator removes its link).
  struct FolderCleanup {
    const std::string& dir;
    const std::string& file;
    ~FolderCleanup() {
      ::unlink(file.c_str());
      ::rmdir(dir.c_str());
    }
  } cleanup{dir, timing};

  YawListener listener(domain, static_cast<std::size_t>(scans + warmup));
  if (stages) {
    listener.add_scan_reader("rt/scan", 0);
    listener.add_scan_reader("rt/scan_filtered", 1);
  }
  std::vector<Received> got;
  std::string counters;
  int code = 0;
  {
    using pasillo::kit::ChildProcess;
    ChildProcess emulator(with_priority(fifo, {PASILLO_URG_EMULATOR, "--log", kLog, "--pty-link",
                                               link, "--scan-period-ms", std::to_string(period_ms),
                                               "--timing-log", timing}),
                          env);
    if (!wait_until([&] { return ::access(link.c_str(), F_OK) == 0; }, 10.0)) {
      std::fprintf(stderr, "chain_latency: no emulator link: %s\n", emulator.stderr_text().c_str());
      return 1;
    }
    ChildProcess navigator(with_priority(fifo, {PASILLO_NAVIGATOR, "--id", "bench", "--method",
                                                method, "--strength", "10"}),
                           env);
    ChildProcess filter(with_priority(fifo, {PASILLO_FILTER}), env);
    ChildProcess laser(with_priority(fifo, {PASILLO_LASER, "--port", link}), env);
    const std::size_t want = static_cast<std::size_t>(scans + warmup);
    const double budget_s = 30.0 + 2.0 * static_cast<double>(want) * period_ms / 1000.0;
    if (!wait_until([&] { return listener.count() >= want + 5; }, budget_s)) {
      std::fprintf(stderr, "chain_latency: only %zu commands in %.0f s\n%s", listener.count(),
                   budget_s, laser.stderr_text().c_str());
      code = 1;
    }
    for (ChildProcess* p : {&laser, &filter, &navigator, &emulator}) {
      if (p->terminate() != 0) std::fprintf(stderr, "chain_latency: a child did not exit 0\n");
    }
    counters = "  laser: " + stop_line(laser) + "\n  filter: " + stop_line(filter) +
               "\n  navigator: " + stop_line(navigator) + "\n";
  }
  got = listener.records();
  const std::vector<Received> at_scan = listener.scan_records(0);
  const std::vector<Received> at_filtered = listener.scan_records(1);
  listener.close();
  const int64_t rt_minus_mono = realtime_minus_monotonic();
  std::vector<FrameTime> frames = read_timing_log(timing);
  if (!shm.new_files().empty()) std::fprintf(stderr, "chain_latency: /dev/shm files left\n");
  if (code != 0 || got.size() < static_cast<std::size_t>(warmup) + 2 || frames.empty()) return 1;

  // Match commands to frames through the stamp chain: the laser stamps a scan
  // sensor_ms + offset (its lower envelope of host minus sensor time, which moves by well
  // under a millisecond), and the navigator copies that stamp into YawCommand.stamp. So
  // stamp - sensor_ms of the right frame is nearly constant. First estimate that offset
  // from the commands whose stamp is within a quarter period of a frame's write time (as
  // CLOCK_REALTIME; most are: the write follows the sensor time by microseconds unless the
  // reader stalls), then match every command to the frame whose sensor_ms + offset is
  // nearest its stamp, within half a scan period (frames are a period apart).
  const int64_t half_period_ns = static_cast<int64_t>(period_ms) * 500000LL;
  std::vector<int64_t> first_pass;
  for (const Received& r : got) {
    const auto it = std::lower_bound(
        frames.begin(), frames.end(), r.stamp_ns,
        [&](const FrameTime& f, int64_t s) { return f.written_mono_ns + rt_minus_mono < s; });
    for (auto c : {it, it == frames.begin() ? it : it - 1}) {
      if (c == frames.end()) continue;
      if (std::llabs(c->written_mono_ns + rt_minus_mono - r.stamp_ns) < half_period_ns / 2) {
        first_pass.push_back(r.stamp_ns - static_cast<int64_t>(c->sensor_ms) * 1000000LL);
        break;
      }
    }
  }
  if (first_pass.empty()) {
    std::fprintf(stderr, "chain_latency: no command near a frame\n");
    return 1;
  }
  std::nth_element(first_pass.begin(), first_pass.begin() + first_pass.size() / 2,
                   first_pass.end());
  const int64_t offset_ns = first_pass[first_pass.size() / 2];
  std::vector<int> frame_of(got.size(), -1);
  std::vector<int> commands_of(frames.size(), 0);
  std::vector<double> residual_ms;
  for (std::size_t i = 0; i < got.size(); ++i) {
    const int64_t sensor_ns = got[i].stamp_ns - offset_ns;
    const auto it = std::lower_bound(frames.begin(), frames.end(), sensor_ns,
                                     [](const FrameTime& f, int64_t t) {
                                       return static_cast<int64_t>(f.sensor_ms) * 1000000LL < t;
                                     });
    int best = -1;
    int64_t best_d = INT64_MAX;
    for (auto c : {it, it == frames.begin() ? it : it - 1}) {
      if (c == frames.end()) continue;
      const int64_t d = sensor_ns - static_cast<int64_t>(c->sensor_ms) * 1000000LL;
      if (std::llabs(d) < std::llabs(best_d)) {
        best_d = d;
        best = static_cast<int>(c - frames.begin());
      }
    }
    if (best >= 0 && std::llabs(best_d) < half_period_ns) {
      frame_of[i] = best;
      ++commands_of[static_cast<std::size_t>(best)];
      residual_ms.push_back(1e-6 * static_cast<double>(best_d));
    }
  }
  // The window: from the frame of the warmup-th command to the frame of the last command.
  std::size_t first_cmd = static_cast<std::size_t>(warmup);
  while (first_cmd < got.size() && frame_of[first_cmd] < 0) ++first_cmd;
  int last_frame = -1;
  for (std::size_t i = got.size(); i-- > 0;) {
    if (frame_of[i] >= 0) {
      last_frame = frame_of[i];
      break;
    }
  }
  if (first_cmd >= got.size() || last_frame < 0) {
    std::fprintf(stderr, "chain_latency: no command matched a frame\n");
    return 1;
  }
  const int first_frame = frame_of[first_cmd];
  if (const char* dump = std::getenv("CHAIN_LATENCY_DUMP")) {
    std::FILE* out = std::fopen(dump, "w");
    if (out != nullptr) {
      for (std::size_t i = 0; i < got.size(); ++i) {
        const int j = frame_of[i];
        std::fprintf(
            out, "cmd %zu seq %u stamp %lld recv %lld frame %d write %lld\n", i, got[i].sequence,
            static_cast<long long>(got[i].stamp_ns - rt_minus_mono),
            static_cast<long long>(got[i].at_mono_ns), j,
            j < 0 ? 0LL
                  : static_cast<long long>(frames[static_cast<std::size_t>(j)].written_mono_ns));
      }
      for (const FrameTime& f : frames) {
        std::fprintf(out, "frame %u %lld\n", f.sensor_ms,
                     static_cast<long long>(f.written_mono_ns));
      }
      std::fclose(out);
    }
  }
  std::vector<double> latency_ms;
  std::size_t unmatched = 0, duplicates = 0, out_of_order = 0;
  int previous = -1;
  for (std::size_t i = first_cmd; i < got.size(); ++i) {
    if (frame_of[i] < 0) {
      ++unmatched;
      continue;
    }
    if (frame_of[i] <= previous) ++out_of_order;
    previous = frame_of[i];
    const FrameTime& f = frames[static_cast<std::size_t>(frame_of[i])];
    latency_ms.push_back(1e-6 * static_cast<double>(got[i].at_mono_ns - f.written_mono_ns));
  }
  // Per hop, for the matched commands whose stamp was also seen on rt/scan and rt/scan_filtered.
  std::vector<double> hop_laser, hop_filter, hop_navigator;
  if (stages) {
    std::map<int64_t, int64_t> scan_at, filtered_at;
    for (const Received& r : at_scan) scan_at.emplace(r.stamp_ns, r.at_mono_ns);
    for (const Received& r : at_filtered) filtered_at.emplace(r.stamp_ns, r.at_mono_ns);
    for (std::size_t i = first_cmd; i < got.size(); ++i) {
      if (frame_of[i] < 0) continue;
      const auto a = scan_at.find(got[i].stamp_ns);
      const auto b = filtered_at.find(got[i].stamp_ns);
      if (a == scan_at.end() || b == filtered_at.end()) continue;
      const int64_t written = frames[static_cast<std::size_t>(frame_of[i])].written_mono_ns;
      hop_laser.push_back(1e-6 * static_cast<double>(a->second - written));
      hop_filter.push_back(1e-6 * static_cast<double>(b->second - a->second));
      hop_navigator.push_back(1e-6 * static_cast<double>(got[i].at_mono_ns - b->second));
    }
  }
  std::size_t dropped = 0;
  for (int j = first_frame; j <= last_frame; ++j) {
    const int n = commands_of[static_cast<std::size_t>(j)];
    if (n == 0) ++dropped;
    if (n > 1) duplicates += static_cast<std::size_t>(n - 1);
  }
  std::sort(residual_ms.begin(), residual_ms.end());
  std::printf(
      "chain latency, emulator (last byte written) -> laser -> filter -> navigator (%s) -> "
      "rt/yaw_cmd reader\n"
      "  scan period %d ms, SCHED_FIFO %d, warm-up %d commands, frames in the window %d, "
      "commands %zu\n",
      method.c_str(), period_ms, fifo, warmup, last_frame - first_frame + 1, latency_ms.size());
  print_latency("  latency", latency_ms);
  if (stages) {
    print_latency("    last byte -> rt/scan at this tool (pty + laser)", hop_laser);
    print_latency("    rt/scan -> rt/scan_filtered (filter)", hop_filter);
    print_latency("    rt/scan_filtered -> rt/yaw_cmd (navigator)", hop_navigator);
  }
  std::printf(
      "  drops (frames without a command) %zu, duplicates %zu, out of order %zu, unmatched "
      "commands %zu\n"
      "  match residual (stamp - offset - sensor time): min %.3f ms, max %.3f ms (tolerance "
      "+-%.1f ms)\n%s",
      dropped, duplicates, out_of_order, unmatched, residual_ms.front(), residual_ms.back(),
      period_ms / 2.0, counters.c_str());
  return 0;
}

int run_stream(double rate_hz, std::size_t readings, double seconds, const std::string& method,
               int fifo) {
  if (!make_this_process_fifo(fifo)) {
    std::fprintf(stderr, "chain_latency: SCHED_FIFO refused\n");
    return 1;
  }
  pasillo::kit::ShmGuard shm;
  const int domain = pasillo::kit::fresh_domain_id();
  const std::vector<std::string> env = pasillo::kit::component_env(domain, kProfiles);
  const std::size_t total = static_cast<std::size_t>(std::llround(rate_hz * seconds));
  YawListener listener(domain, total);
  auto* writer =
      listener.node().make_writer<sensor_msgs::msg::LaserScanPubSubType>("rt/scan", "sensor_data");
  std::vector<int64_t> sent_mono(total, 0);
  std::vector<int64_t> sent_stamp(total, 0);
  std::string counters;
  std::size_t sent = 0, refused = 0, before = 0;
  {
    using pasillo::kit::ChildProcess;
    ChildProcess navigator(with_priority(fifo, {PASILLO_NAVIGATOR, "--id", "bench", "--method",
                                                method, "--strength", "10"}),
                           env);
    ChildProcess filter(with_priority(fifo, {PASILLO_FILTER}), env);
    // Ready when the filter reads rt/scan and the navigator's commands reach this reader.
    sensor_msgs::msg::LaserScan scan;
    pasillo::bench::fill_corridor_scan(readings, 0, &scan);
    const bool ready = wait_until(
        [&] {
          if (writer->matched() < 1) return false;
          writer->write(scan);
          return listener.count() > 0;
        },
        30.0);
    if (!ready) {
      std::fprintf(stderr, "chain_latency: the chain did not answer\n%s%s",
                   filter.stderr_text().c_str(), navigator.stderr_text().c_str());
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    before = listener.count();
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
    auto next = Clock::now();
    for (std::size_t k = 0; k < total; ++k) {
      std::this_thread::sleep_until(next);
      next += period;
      pasillo::bench::fill_corridor_scan(readings, k + 1, &scan);
      const int64_t stamp = real_ns();
      scan.header().stamp().sec(static_cast<int32_t>(stamp / 1000000000LL));
      scan.header().stamp().nanosec(static_cast<uint32_t>(stamp % 1000000000LL));
      sent_stamp[k] = stamp;
      sent_mono[k] = mono_ns();
      if (writer->write(scan)) {
        ++sent;
      } else {
        ++refused;
      }
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
    for (ChildProcess* p : {&filter, &navigator}) {
      if (p->terminate() != 0) std::fprintf(stderr, "chain_latency: a child did not exit 0\n");
    }
    counters = "  filter: " + stop_line(filter) + "\n  navigator: " + stop_line(navigator) + "\n";
  }
  const std::vector<Received> got = listener.records();
  listener.close();
  if (!shm.new_files().empty()) std::fprintf(stderr, "chain_latency: /dev/shm files left\n");

  // Commands are matched to scans by stamp (the navigator copies the scan's stamp).
  std::vector<double> latency_ms;
  std::vector<int> answered(total, 0);
  for (std::size_t i = before; i < got.size(); ++i) {
    const auto it = std::lower_bound(sent_stamp.begin(), sent_stamp.end(), got[i].stamp_ns);
    if (it == sent_stamp.end() || *it != got[i].stamp_ns) continue;
    const std::size_t k = static_cast<std::size_t>(it - sent_stamp.begin());
    ++answered[k];
    latency_ms.push_back(1e-6 * static_cast<double>(got[i].at_mono_ns - sent_mono[k]));
  }
  const std::size_t missing =
      static_cast<std::size_t>(std::count(answered.begin(), answered.end(), 0));
  std::printf(
      "stream: %zu-reading LaserScans at %.1f Hz for %.1f s into rt/scan -> filter -> "
      "navigator (%s) -> rt/yaw_cmd, SCHED_FIFO %d\n"
      "  scans sent %zu (refused %zu), commands matched %zu, scans without a command (drops) "
      "%zu\n",
      readings, rate_hz, seconds, method.c_str(), fifo, sent, refused, latency_ms.size(), missing);
  print_latency("  latency write -> command", latency_ms);
  std::printf("%s", counters.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Latency and throughput of the pasillo process chain over loopback DDS"};
  app.require_subcommand(1);
  int scans = 1000, warmup = 50, period_ms = 20;
  std::string method = "nd";
  int fifo = 0;
  bool stages = false;
  CLI::App* latency = app.add_subcommand("latency", "emulator -> ... -> rt/yaw_cmd latency");
  latency->add_option("--scans", scans, "scans measured after the warm-up (default 1000)");
  latency->add_option("--warmup", warmup, "commands ignored at the start (default 50)");
  latency->add_option("--scan-period-ms", period_ms, "emulator scan period [ms] (default 20)")
      ->check(CLI::Range(2, 1000));
  latency->add_option("--method", method, "navigator method: axis, potential, nd (default nd)");
  latency
      ->add_option("--fifo-priority", fifo,
                   "run the chain and this tool at SCHED_FIFO priority N (chrt; 0: off)")
      ->check(CLI::Range(0, 99));
  latency->add_flag("--stages", stages,
                    "also read rt/scan and rt/scan_filtered here and print each hop (adds one "
                    "reader to the laser's and the filter's writers)");
  double rate_hz = 40.0, seconds = 20.0;
  std::size_t readings = 1081;
  CLI::App* stream = app.add_subcommand("stream", "rt/scan at a fixed rate -> rt/yaw_cmd drops");
  stream->add_option("--rate-hz", rate_hz, "scans per second (default 40)")
      ->check(CLI::Range(1.0, 1000.0));
  stream->add_option("--readings", readings, "readings per scan, 0.25 deg apart (default 1081)")
      ->check(CLI::Range(2, 2880));
  stream->add_option("--seconds", seconds, "duration [s] (default 20)")
      ->check(CLI::Range(1.0, 3600.0));
  stream->add_option("--method", method, "navigator method (default nd)");
  stream
      ->add_option("--fifo-priority", fifo,
                   "run the chain and this tool at SCHED_FIFO priority N (chrt; 0: off)")
      ->check(CLI::Range(0, 99));
  CLI11_PARSE(app, argc, argv);
  if (latency->parsed()) return run_latency(scans, warmup, period_ms, method, fifo, stages);
  return run_stream(rate_hz, readings, seconds, method, fifo);
}
