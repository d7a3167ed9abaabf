// soak: the whole chain as real processes for a long time at its highest rate
// (issue 13 item 2, docs/RELIABILITY.md "Soak"): this tool publishes rt/scan
// (40 Hz x 1081 readings) into pasillo-filter -> pasillo-navigator ->
// pasillo-gateway -> a pty line -> pasillo-firmware-host, with a headless
// pasillo-viewer on every topic and pasillo-urg-emulator -> pasillo-laser on a
// second domain; samples every process's RSS, fds, threads and CPU once a
// second into a CSV; counts drops end to end; judges growth, drops and
// restarts; draws RSS and CPU over time (PNG). Exit status 0 PASS, 1 FAIL,
// 2 bad option.
//   soak --seconds 3600 --out out/soak-1h      the long run
//   soak --judge out/soak-1h/soak.csv          judge and plot a CSV again
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "components/cli/launch/shm_cleanup.hpp"
#include "tests/bench/chain/corridor_scan.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/soak/chain_watch.hpp"
#include "tests/soak/proc_sample.hpp"
#include "tests/soak/scan_ledger.hpp"
#include "tests/soak/soak_chain.hpp"
#include "tests/soak/soak_csv.hpp"
#include "tests/soak/soak_judge.hpp"
#include "tests/soak/soak_plot.hpp"

namespace pasillo {
namespace soak {
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
void on_stop_signal(int) {
  g_stop = true;
}

struct Options {
  double seconds = 60.0;
  double rate_hz = 40.0;
  std::size_t readings = 1081;
  double warmup_s = -1.0;  // < 0: max(15 s, 10 % of the run)
  std::string out;
  bool laser = true;
  int drop_timeout_ms = 2000;
  GrowthLimits limits;
  std::string judge_csv;
};

// Sleeps until `until` or a stop signal; false on the signal.
bool sleep_until(Clock::time_point until) {
  while (Clock::now() < until) {
    if (g_stop) return false;
    std::this_thread::sleep_for(
        std::min<Clock::duration>(until - Clock::now(), std::chrono::milliseconds(50)));
  }
  return !g_stop;
}

double since_s(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Publishes rt/scan at rate_hz until `stop`; scans after the warm-up are judged. A tick
// more than one period late is not caught up (no burst): it is counted in `late`.
class ScanPublisher {
 public:
  ScanPublisher(ChainWatch* watch, ScanLedger* ledger, const Options& o, Clock::time_point t0)
      : thread_([=] { run(watch, ledger, o, t0); }) {}
  ~ScanPublisher() { stop(); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  uint64_t late() const { return late_.load(); }
  uint64_t refused() const { return refused_.load(); }

 private:
  void run(ChainWatch* watch, ScanLedger* ledger, const Options& o, Clock::time_point t0) {
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate_hz));
    sensor_msgs::msg::LaserScan scan;
    auto next = t0;
    for (uint64_t k = 1; !stop_; ++k) {
      std::this_thread::sleep_until(next);
      next += period;
      if (Clock::now() > next) {
        ++late_;
        next = Clock::now() + period;
      }
      bench::fill_corridor_scan(o.readings, k, &scan);
      const int64_t stamp = real_ns();
      scan.header().stamp().sec(static_cast<int32_t>(stamp / 1000000000LL));
      scan.header().stamp().nanosec(static_cast<uint32_t>(stamp % 1000000000LL));
      ledger->sent(stamp, mono_ns(), since_s(t0) >= o.warmup_s);
      if (!watch->scan_writer()->write(scan)) ++refused_;
    }
  }
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> late_{0}, refused_{0};
  std::thread thread_;
};

// The verdict lines that are not about growth.
struct Checks {
  std::vector<std::string> failures;
  void require(bool ok, const std::string& what) {
    if (!ok) failures.push_back(what);
  }
};

std::string fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* format, ...) {
  char line[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  return line;
}

// Judges and plots the CSV; prints the table; false when a process failed.
bool judge_csv(const std::string& csv, double warmup_s, const GrowthLimits& limits,
               std::string* report) {
  std::map<std::string, std::vector<Row>> rows;
  std::vector<std::string> order;
  std::string error;
  if (!read_csv(csv, &rows, &order, &error)) {
    *report += "soak: " + error + "\n";
    return false;
  }
  if (warmup_s < 0.0) {
    double end = 0.0;
    for (const auto& [name, r] : rows) end = std::max(end, r.empty() ? 0.0 : r.back().t_s);
    warmup_s = std::max(15.0, 0.1 * end);
  }
  *report +=
      fmt("growth after a warm-up of %.0f s: RSS slope < %.0f KiB/min and growth (mean of the last "
          "10 samples - first 10) < %.0f KiB; fds and threads never above their value at the end "
          "of the warm-up\n",
          warmup_s, limits.rss_slope_kib_per_min, limits.rss_growth_kib);
  *report += fmt("%-14s %7s %30s %10s %9s %9s %11s %15s  %s\n", "process", "samples",
                 "RSS start / end / max [MiB]", "slope", "growth", "fds", "threads",
                 "CPU mean / p99", "verdict");
  *report += fmt("%-14s %7s %30s %10s %9s %9s %11s %15s\n", "", "", "", "[KiB/min]", "[KiB]",
                 "start/max", "start/max", "[% of a core]");
  bool pass = true;
  for (const std::string& name : order) {
    const ProcessVerdict v = judge_process(name, rows[name], warmup_s, limits);
    pass = pass && v.pass;
    std::string verdict = v.pass ? "ok" : "FAIL:";
    for (const std::string& r : v.reasons) verdict += " " + r + ";";
    *report += fmt(
        "%-14s %7zu %10.2f %9.2f %9.2f %10.1f %9.0f %4d/%-4d %5d/%-5d %7.1f / %5.1f  %s\n",
        name.c_str(), v.samples, v.rss_start_kib / 1024.0, v.rss_end_kib / 1024.0,
        v.rss_max_kib / 1024.0, v.rss_slope_kib_per_min, v.rss_growth_kib, v.fds_start, v.fds_max,
        v.threads_start, v.threads_max, v.cpu_mean_pct, v.cpu_p99_pct, verdict.c_str());
  }
  const std::string png = csv.substr(0, csv.rfind('.')) + ".png";
  double end_s = 0.0;
  for (const auto& [name, r] : rows) end_s = std::max(end_s, r.empty() ? 0.0 : r.back().t_s);
  const std::string title =
      fmt("pasillo soak: RSS and CPU per process, one sample a second, %.0f s (warm-up %.0f s)",
          end_s, warmup_s);
  if (!write_plot(png, order, rows, warmup_s, title, &error)) {
    *report += "soak: plot: " + error + "\n";
    return false;
  }
  *report += "plot: " + png + "\n";
  return pass;
}

int run(Options o) {
  if (o.warmup_s < 0.0) o.warmup_s = std::max(15.0, 0.1 * o.seconds);
  if (o.out.empty()) o.out = "/tmp/pasillo-soak-" + std::to_string(::getpid());
  if (o.warmup_s + 20.0 > o.seconds) {
    std::fprintf(stderr, "soak: --seconds must exceed the warm-up (%.0f s) by 20 s or more\n",
                 o.warmup_s);
    return 2;
  }
  if (std::system(("mkdir -p '" + o.out + "'").c_str()) != 0) {
    std::fprintf(stderr, "soak: cannot make %s\n", o.out.c_str());
    return 2;
  }
  const std::string profiles = std::string(PASILLO_SOURCE_DIR) + "/deploy/profiles";
  const std::set<std::string> shm_before = launch::fastdds_shm_files();
  const int domain = kit::fresh_domain_id();
  const int laser_domain = o.laser ? kit::fresh_domain_id() : -1;
  std::string report = fmt(
      "soak: %.0f s of rt/scan at %.1f Hz x %zu readings, warm-up %.0f s, domain %d%s, out %s\n",
      o.seconds, o.rate_hz, o.readings, o.warmup_s, domain,
      o.laser ? fmt(" (laser driver on domain %d)", laser_domain).c_str() : "", o.out.c_str());
  std::fputs(report.c_str(), stdout);
  std::fflush(stdout);

  Checks checks;
  ScanLedger ledger(static_cast<int64_t>(o.drop_timeout_ms) * 1000000LL);
  ChainWatch watch(domain, laser_domain, profiles, &ledger);
  ChainOptions co;
  co.run_dir = o.out;
  co.config_dir = std::string(PASILLO_SOURCE_DIR) + "/deploy/config";
  co.urg_log = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";
  co.domain = domain;
  co.laser_domain = laser_domain;
  co.profiles_dir = profiles;
  SoakChain chain(co);
  std::string error;
  if (!chain.start(&error)) {
    std::fprintf(stderr, "soak: %s\n", error.c_str());
    return 1;
  }

  // Ready: the navigator answers the soak's scans and the gateway forwards them to a firmware
  // that reports back.
  {
    sensor_msgs::msg::LaserScan scan;
    bench::fill_corridor_scan(o.readings, 0, &scan);
    const auto give_up = Clock::now() + std::chrono::seconds(60);
    for (;;) {
      const LinkSnapshot s = watch.snapshot();
      if (watch.commands() > 0 && s.gateway_commands > 0 && s.have_telemetry) break;
      if (const auto ended = chain.ended()) error = *ended;
      if (Clock::now() > give_up) error = "the chain did not answer within 60 s";
      if (g_stop) error = "interrupted";
      if (!error.empty()) {
        std::fprintf(stderr, "soak: %s\n", error.c_str());
        return 1;
      }
      const int64_t stamp = real_ns();
      scan.header().stamp().sec(static_cast<int32_t>(stamp / 1000000000LL));
      scan.header().stamp().nanosec(static_cast<uint32_t>(stamp % 1000000000LL));
      if (watch.scan_writer()->matched() > 0) watch.scan_writer()->write(scan);
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the chain drains
  }
  const LinkSnapshot at_start = watch.snapshot();
  const uint64_t commands_at_start = watch.commands();

  // The run: one sample of every process a second, the publisher on its own thread.
  const std::string csv_path = o.out + "/soak.csv";
  std::FILE* csv = std::fopen(csv_path.c_str(), "w");
  if (csv == nullptr) {
    std::fprintf(stderr, "soak: cannot write %s\n", csv_path.c_str());
    return 1;
  }
  std::fprintf(csv, "%s\n", kCsvHeader);
  std::vector<std::pair<std::string, pid_t>> watched = chain.processes();
  watched.emplace_back("soak", ::getpid());
  std::vector<std::optional<ProcSample>> previous;
  for (const auto& w : watched) previous.push_back(read_proc_sample(w.second));
  const Clock::time_point t0 = Clock::now();
  LinkSnapshot at_warm;
  bool window_open = false;
  std::string early_end;
  {
    ScanPublisher publisher(&watch, &ledger, o, t0);
    for (int tick = 1; tick <= static_cast<int>(std::ceil(o.seconds)); ++tick) {
      if (!sleep_until(t0 + std::chrono::seconds(tick))) break;
      const double t = since_s(t0);
      for (std::size_t i = 0; i < watched.size(); ++i) {
        const std::optional<ProcSample> s = read_proc_sample(watched[i].second);
        if (s && previous[i]) {
          write_row(csv, watched[i].first,
                    Row{t, static_cast<double>(s->rss_kib), s->fds, s->threads,
                        cpu_percent(*previous[i], *s)});
        }
        previous[i] = s;
      }
      std::fflush(csv);
      if (const auto ended = chain.ended(); ended && !g_stop) {
        early_end = *ended;
        break;
      }
      if (!window_open && t >= o.warmup_s) {
        at_warm = watch.snapshot();
        watch.set_window(true);
        window_open = true;
      }
      ledger.retire(mono_ns());
    }
    publisher.stop();
    report +=
        fmt("publisher: %llu ticks more than a period late (not caught up), %llu writes "
            "refused\n",
            static_cast<unsigned long long>(publisher.late()),
            static_cast<unsigned long long>(publisher.refused()));
  }
  const double ran_s = since_s(t0);
  watch.set_window(false);
  const LinkSnapshot at_end = watch.snapshot();
  std::fclose(csv);
  // The last scans' commands come in; then every scan is judged.
  std::this_thread::sleep_for(std::chrono::milliseconds(o.drop_timeout_ms));
  ledger.retire(0, true);
  const LedgerCounts c = ledger.counts();
  const uint64_t commands_in_run = watch.commands() - commands_at_start;
  const WindowCounts w = watch.window();
  watch.close();
  const ChainFigures figures = chain.stop();
  const int removed_shm = launch::remove_orphan_shm_files(shm_before);

  // Restarts and clean ends.
  checks.require(!g_stop, fmt("interrupted after %.0f s", ran_s));
  checks.require(early_end.empty(), "restart: " + early_end);
  for (const auto& [name, code] : figures.exit_codes) {
    checks.require(code == 0, fmt("%s did not exit 0 on SIGTERM (%d)", name.c_str(), code));
  }
  // Drops: every scan after the warm-up answered within the timeout.
  report += fmt(
      "drops: scans sent %llu, judged (after the warm-up) %llu, answered %llu, dropped %llu; "
      "duplicate commands %llu, commands for no pending scan %llu; write -> rt/yaw_cmd p50 %.2f "
      "ms, p99 %.2f ms, max %.1f ms\n",
      static_cast<unsigned long long>(c.sent), static_cast<unsigned long long>(c.judged),
      static_cast<unsigned long long>(c.answered), static_cast<unsigned long long>(c.dropped),
      static_cast<unsigned long long>(c.duplicates), static_cast<unsigned long long>(c.unknown),
      c.latency_p50_ms, c.latency_p99_ms, c.latency_max_ms);
  checks.require(c.judged > 0 && c.dropped == 0 && c.answered == c.judged,
                 fmt("%llu of %llu scans after the warm-up without a command within %d ms",
                     static_cast<unsigned long long>(c.dropped),
                     static_cast<unsigned long long>(c.judged), o.drop_timeout_ms));
  checks.require(c.unknown == 0, fmt("%llu commands for no pending scan (late or never sent)",
                                     static_cast<unsigned long long>(c.unknown)));
  // The gateway took every command of the run, and the firmware every frame the gateway sent.
  const auto stop_line = [&](const char* name) {
    const auto it = figures.stop_lines.find(name);
    return it == figures.stop_lines.end() ? std::string() : it->second;
  };
  const int64_t gw_commands = counter_in(stop_line("gateway"), "stopped", "commands=");
  const int64_t gw_frames = counter_in(stop_line("gateway"), "stopped", "frames_sent=");
  const int64_t fw_good = counter_in(stop_line("firmware-host"), "stopped", "messages good ");
  const int64_t fw_bad = counter_in(stop_line("firmware-host"), "stopped", " bad ");
  const int64_t gw_in_run = gw_commands - static_cast<int64_t>(at_start.gateway_commands);
  report +=
      fmt("gateway: rt/yaw_cmd samples in the run %lld (the soak's reader %llu); link "
          "frames sent %lld, accepted by the firmware %lld, rejected %lld\n",
          static_cast<long long>(gw_in_run), static_cast<unsigned long long>(commands_in_run),
          static_cast<long long>(gw_frames), static_cast<long long>(fw_good),
          static_cast<long long>(fw_bad));
  checks.require(gw_commands >= 0 && gw_in_run == static_cast<int64_t>(commands_in_run),
                 "the gateway's rt/yaw_cmd count differs from the soak's reader's");
  checks.require(gw_frames >= 0 && fw_good == gw_frames && fw_bad == 0,
                 "frames lost or rejected between the gateway and the firmware");
  // The judged window: the firmware never in failsafe, the gateway never without a command.
  const double window_s = ran_s - o.warmup_s;
  report += fmt(
      "after the warm-up (%.0f s): firmware telemetry %llu (failsafe %llu), watchdog trips +%u, "
      "sequence_gaps +%u, firmware frames bad +%u; link status %llu (disconnected "
      "%llu), "
      "deadline alarms +%u, neutral set-points +%u, gateway frames bad +%u\n",
      window_s, static_cast<unsigned long long>(w.telemetry),
      static_cast<unsigned long long>(w.failsafe), at_end.watchdog_trips - at_warm.watchdog_trips,
      at_end.telemetry_gaps - at_warm.telemetry_gaps,
      at_end.firmware_frames_bad - at_warm.firmware_frames_bad,
      static_cast<unsigned long long>(w.statuses), static_cast<unsigned long long>(w.disconnected),
      at_end.deadline_alarms - at_warm.deadline_alarms, at_end.neutral_sent - at_warm.neutral_sent,
      at_end.gateway_frames_bad - at_warm.gateway_frames_bad);
  // Telemetry and status are 5 Hz: at least 80 % of them (best effort, sampled by DDS).
  // No message of the firmware lost on the way back either (sequence_gaps).
  checks.require(
      static_cast<double>(w.telemetry) >= 0.8 * 5.0 * window_s && w.failsafe == 0 &&
          at_end.watchdog_trips == at_warm.watchdog_trips &&
          at_end.telemetry_gaps == at_warm.telemetry_gaps &&
          at_end.firmware_frames_bad == at_warm.firmware_frames_bad,
      "the firmware's telemetry is missing or shows a failsafe, a lost message or a bad frame");
  checks.require(static_cast<double>(w.statuses) >= 0.8 * 5.0 * window_s && w.disconnected == 0 &&
                     at_end.deadline_alarms == at_warm.deadline_alarms &&
                     at_end.neutral_sent == at_warm.neutral_sent &&
                     at_end.gateway_frames_bad == at_warm.gateway_frames_bad,
                 "the gateway's link status shows a deadline alarm, a neutral or a bad frame");
  if (o.laser) {
    report +=
        fmt("laser driver: %llu scans after the warm-up (10 Hz: %.0f expected), longest "
            "gap %.3f s; %s\n",
            static_cast<unsigned long long>(w.laser_scans), 10.0 * window_s, w.laser_max_gap_s,
            stop_line("laser").c_str());
    checks.require(w.laser_max_gap_s < 1.0 && static_cast<double>(w.laser_scans) >= 9.0 * window_s,
                   "the laser driver's rt/scan stalled");
  }
  for (const char* name : {"filter", "navigator", "viewer"}) {
    report += fmt("%s: %s\n", name, stop_line(name).c_str());
  }
  // The flight recorder kept every sample of every topic (its own count of what the writers
  // sent it and what it could not keep), and all the soak's scans.
  const std::string& rec = figures.recorder_log;
  const auto rec_count = [&](const char* topic, const char* key) {
    return counter_in(rec, std::string("summary topic=") + topic + " ", key);
  };
  report +=
      fmt("recorder: rt/scan written %lld (the soak sent %llu in the run), lost %lld; "
          "rt/scan_filtered written %lld, lost %lld; rt/yaw_cmd written %lld, lost %lld\n",
          static_cast<long long>(rec_count("rt/scan", "written=")),
          static_cast<unsigned long long>(c.sent),
          static_cast<long long>(rec_count("rt/scan", "lost=")),
          static_cast<long long>(rec_count("rt/scan_filtered", "written=")),
          static_cast<long long>(rec_count("rt/scan_filtered", "lost=")),
          static_cast<long long>(rec_count("rt/yaw_cmd", "written=")),
          static_cast<long long>(rec_count("rt/yaw_cmd", "lost=")));
  {
    std::istringstream lines(rec);
    uint64_t topics = 0, lost = 0, failed = 0;
    for (std::string line; std::getline(lines, line);) {
      const std::size_t at = line.find("summary topic=");
      if (at == std::string::npos) continue;
      ++topics;
      const std::string l = line.substr(at);
      lost += static_cast<uint64_t>(std::max<int64_t>(0, counter_in(l, "summary", "lost=")));
      failed += static_cast<uint64_t>(std::max<int64_t>(0, counter_in(l, "summary", "rejected=")));
      failed +=
          static_cast<uint64_t>(std::max<int64_t>(0, counter_in(l, "summary", "write_errors=")));
    }
    checks.require(
        topics >= 3 && lost == 0 && failed == 0,
        fmt("the recorder's %llu topics: %llu samples lost, %llu not written",
            static_cast<unsigned long long>(topics), static_cast<unsigned long long>(lost),
            static_cast<unsigned long long>(failed)));
    checks.require(rec_count("rt/scan", "written=") >= static_cast<int64_t>(c.sent),
                   "the recorder kept fewer rt/scan samples than the soak sent");
  }
  report += fmt("Fast DDS files left in /dev/shm and removed: %d\n", removed_shm);

  const bool growth_ok = judge_csv(csv_path, o.warmup_s, o.limits, &report);
  const bool pass = growth_ok && checks.failures.empty();
  for (const std::string& f : checks.failures) report += "FAIL: " + f + "\n";
  report += pass ? "PASS\n" : "FAIL\n";
  std::fputs(report.c_str() + report.find('\n') + 1, stdout);
  if (std::FILE* out = std::fopen((o.out + "/summary.txt").c_str(), "w")) {
    std::fputs(report.c_str(), out);
    std::fclose(out);
  }
  return pass ? 0 : 1;
}

}  // namespace
}  // namespace soak
}  // namespace pasillo

int main(int argc, char** argv) {
  using pasillo::soak::Options;
  Options o;
  CLI::App app{
      "soak: the whole pasillo chain at its highest rate for a long time; growth, "
      "drops and restarts judged (docs/RELIABILITY.md \"Soak\")",
      "soak"};
  app.add_option("--seconds", o.seconds, "length of the run after the chain is up [s] (default 60)")
      ->check(CLI::Range(1.0, 7.0 * 86400.0));
  app.add_option("--rate-hz", o.rate_hz, "rt/scan rate (default 40)")
      ->check(CLI::Range(1.0, 200.0));
  app.add_option("--readings", o.readings, "readings per scan, 0.25 deg apart (default 1081)")
      ->check(CLI::Range(2, 2880));
  app.add_option("--warmup-s", o.warmup_s,
                 "samples and scans before this are not judged [s] (default max(15, 10 % of "
                 "--seconds))")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--out", o.out,
                 "folder of soak.csv, soak.png, summary.txt and the logs (default "
                 "/tmp/pasillo-soak-PID)");
  app.add_flag("!--no-laser", o.laser, "without the URG emulator and laser driver (domain B)");
  app.add_option("--drop-timeout-ms", o.drop_timeout_ms,
                 "a scan without its command this long after it was sent is a drop (default 2000)")
      ->check(CLI::Range(100, 60000));
  app.add_option("--rss-slope-kib-per-min", o.limits.rss_slope_kib_per_min,
                 "RSS slope limit after the warm-up (default 64)")
      ->check(CLI::PositiveNumber);
  app.add_option("--rss-growth-kib", o.limits.rss_growth_kib,
                 "RSS growth limit, last 10 samples minus first 10 (default 256)")
      ->check(CLI::PositiveNumber);
  app.add_option("--judge", o.judge_csv, "only judge and plot this soak.csv (PNG beside it)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (!o.judge_csv.empty()) {
    std::string report;
    const bool pass = pasillo::soak::judge_csv(
        o.judge_csv, app.count("--warmup-s") > 0 ? o.warmup_s : -1.0, o.limits, &report);
    std::fputs(report.c_str(), stdout);
    std::puts(pass ? "PASS" : "FAIL");
    return pass ? 0 : 1;
  }
  struct sigaction action {};
  action.sa_handler = pasillo::soak::on_stop_signal;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  return pasillo::soak::run(o);
}
