// Side by side on the same real scans in one run (issue 16, docs/PERFORMANCE.md
// "ND against MRPT"): per log, the median wall time per scan of our ND step
// (nd_compute on the filtered scan), of our filter + navigator
// (ScanPipeline::step) and of MRPT's CHolonomicND::navigate() on the same
// filtered scan, and both navigators' free-command share (core/eval). The three
// measured calls are noinline extern "C" functions, so that callgrind counts
// each (count_nd_vs_mrpt.sh). Usage:
//   nd_vs_mrpt [--passes N] [--mrpt-obstacles disc|range] LOG...
// (disc: the benchmark's mapping, mrpt_nd_peer.cpp; range: bare laser ranges).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "components/common/scan_log.hpp"
#include "core/eval/free_command.hpp"
#include "core/eval/nav_command.hpp"
#include "core/nav/nd.hpp"
#include "core/nav/scan_interval.hpp"
#include "core/nav/scan_pipeline.hpp"
#include "tests/bench/mrpt/mrpt_nd_peer.hpp"

namespace {

namespace core = pasillo::core;
namespace bench = pasillo::bench;

struct Ours {
  std::unique_ptr<core::NdWorkspace> pipeline_ws = std::make_unique<core::NdWorkspace>();
  std::unique_ptr<core::ScanPipeline> pipeline;
  std::vector<float> filtered = std::vector<float>(core::kMaxScanReadings);
  core::NavResult result{};
  // The ND step alone, with its own storage and hysteresis.
  core::NdConfig nd_config;
  float radius_m = 0.0f;
  std::unique_ptr<core::NdWorkspace> nd_ws = std::make_unique<core::NdWorkspace>();
  std::unique_ptr<core::NdResult> nd_out = std::make_unique<core::NdResult>();
  core::NdState nd_state{false, 0.0f};
};

}  // namespace

// The measured calls.
extern "C" __attribute__((noinline)) void pasillo_bench_pipeline_step(Ours* o,
                                                                      const core::ScanView* scan,
                                                                      int64_t stamp_ms) {
  o->pipeline->step(*scan, stamp_ms, o->filtered.data(), o->filtered.size(), &o->result);
}
extern "C" __attribute__((noinline)) void pasillo_bench_nd_step(Ours* o,
                                                                const core::ScanView* filtered,
                                                                float goal_rad) {
  core::nd_compute(o->nd_config, *filtered, o->radius_m, goal_rad, &o->nd_state, o->nd_ws.get(),
                   o->nd_out.get());
}
extern "C" __attribute__((noinline)) void pasillo_bench_mrpt_navigate(bench::MrptNd* peer) {
  peer->navigate();
}

namespace {

struct LogFigures {
  std::string name;
  std::size_t scans = 0;
  std::vector<double> nd_ns, pipeline_ns, mrpt_ns;  // per pass: the median per scan
  core::FreeCommandTally ours, mrpt;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// "intel-corrected.log.gz" -> "intel", "exp1.dat" -> "exp1".
std::string short_name(const std::string& path) {
  std::string base = path.substr(path.find_last_of('/') + 1);
  return base.substr(0, base.find_first_of("-."));
}

double ns_between(std::chrono::steady_clock::time_point a,
                  std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::nano>(b - a).count();
}

bool run_log(const std::string& path, int passes, bool disc, LogFigures* fig) {
  std::string error;
  auto reader = pasillo::logs::ScanLogReader::open(path, pasillo::logs::LogOptions{}, &error);
  std::vector<pasillo::logs::LoggedScan> scans;
  pasillo::logs::LoggedScan scan;
  while (reader && reader->next(&scan, &error)) scans.push_back(scan);
  if (!reader || !error.empty()) {
    std::fprintf(stderr, "nd_vs_mrpt: %s: %s\n", path.c_str(), error.c_str());
    return false;
  }
  fig->name = short_name(path);
  fig->scans = scans.size();
  const core::PipelineConfig config;
  const core::FreeCommandConfig metric;
  using Clock = std::chrono::steady_clock;
  for (int pass = 0; pass < passes; ++pass) {
    Ours ours;
    ours.pipeline = std::make_unique<core::ScanPipeline>(config, *ours.pipeline_ws);
    ours.nd_config = config.navigator.nd;
    ours.radius_m = config.navigator.safety_radius_m;
    bench::MrptNd peer(config.navigator, disc);
    std::vector<double> nd_ns, pipeline_ns, mrpt_ns;
    for (const auto& s : scans) {
      const core::ScanView raw = s.view();
      const auto t0 = Clock::now();
      pasillo_bench_pipeline_step(&ours, &raw, core::seconds_to_ms(s.stamp_s));
      const auto t1 = Clock::now();
      core::ScanView filtered = raw;  // what both navigators see
      filtered.range_m = ours.filtered.data();
      const float goal = ours.result.axis.valid ? ours.result.axis.angle_rad : 0.0f;
      const auto t2 = Clock::now();
      pasillo_bench_nd_step(&ours, &filtered, goal);
      const auto t3 = Clock::now();
      peer.prepare(filtered, ours.nd_out->goal_rad);
      const auto t4 = Clock::now();
      pasillo_bench_mrpt_navigate(&peer);
      const auto t5 = Clock::now();
      pipeline_ns.push_back(ns_between(t0, t1));
      nd_ns.push_back(ns_between(t2, t3));
      mrpt_ns.push_back(ns_between(t4, t5));
      if (pass == 0) {
        fig->ours.add(filtered, core::nav_command(ours.result), metric);
        fig->mrpt.add(filtered, peer.command(), metric);
      }
    }
    fig->nd_ns.push_back(median(nd_ns));
    fig->pipeline_ns.push_back(median(pipeline_ns));
    fig->mrpt_ns.push_back(median(mrpt_ns));
  }
  return true;
}

void print_table(const std::vector<LogFigures>& figs, int passes, bool disc) {
  std::printf(
      "median wall time per scan [ns] (median of %d passes); free = free-command share "
      "(core/eval); blk = blocked commands among the counted scans; MRPT obstacles: %s\n",
      passes, disc ? "disc clearance" : "nearest range");
  std::printf("%-6s %5s %9s %10s %10s %9s %12s %8s %8s %8s %8s\n", "log", "scans", "ND_ns",
              "filt+nav", "MRPT_ns", "MRPT/ND", "MRPT/f+n", "free_ND", "free_MR", "blk_ND",
              "blk_MR");
  for (const LogFigures& f : figs) {
    const double nd = median(f.nd_ns), pipe = median(f.pipeline_ns), mrpt = median(f.mrpt_ns);
    std::printf("%-6s %5zu %9.0f %10.0f %10.0f %8.2fx %11.2fx %7.1f%% %7.1f%% %8zu %8zu\n",
                f.name.c_str(), f.scans, nd, pipe, mrpt, mrpt / nd, mrpt / pipe,
                100.0 * f.ours.share(), 100.0 * f.mrpt.share(), f.ours.blocked, f.mrpt.blocked);
  }
  for (const LogFigures& f : figs) {
    std::printf(
        "%s: counted %zu of %zu scans (too close: %zu); free ND %zu, MRPT %zu; toward a reading "
        "ND %zu, MRPT %zu\n",
        f.name.c_str(), f.ours.counted, f.ours.scans, f.ours.excluded(), f.ours.free, f.mrpt.free,
        f.ours.toward_reading(), f.mrpt.toward_reading());
  }
}

}  // namespace

int main(int argc, char** argv) {
  int passes = 5;
  bool disc = true;
  std::vector<std::string> logs;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--passes") == 0 && i + 1 < argc) {
      passes = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--mrpt-obstacles") == 0 && i + 1 < argc) {
      const std::string mode = argv[++i];
      if (mode != "disc" && mode != "range") {
        std::fprintf(stderr, "nd_vs_mrpt: --mrpt-obstacles: disc or range\n");
        return 2;
      }
      disc = mode == "disc";
    } else {
      logs.emplace_back(argv[i]);
    }
  }
  if (logs.empty()) {
    std::fprintf(stderr, "usage: %s [--passes N] [--mrpt-obstacles disc|range] LOG...\n", argv[0]);
    return 2;
  }
  std::vector<LogFigures> figs;
  for (const std::string& path : logs) {
    figs.emplace_back();
    if (!run_log(path, passes, disc, &figs.back())) return 2;
  }
  print_table(figs, passes, disc);
  return 0;
}
