// `pasillo nav offline`: the core scan pipeline (median filter, scan interval
// from the log's stamps, navigator) over a scan source (a log, or a recording's
// scan topic: nav_offline_open.cpp picks it), one CSV row per scan, a readable
// summary or its JSON (nav_offline_summary.cpp), with the free-command share.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "components/cli/commands.hpp"
#include "components/cli/offline/nav_offline.hpp"
#include "components/cli/offline/nav_offline_summary.hpp"
#include "components/cli/offline/svg_scene.hpp"
#include "core/eval/nav_command.hpp"
#include "core/nav/scan_pipeline.hpp"

namespace pasillo {
namespace cli {
namespace {

bool write_text(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  return std::fclose(f) == 0 && ok;
}

}  // namespace

int run_nav_offline_on(const NavOfflineOptions& options, ScanSource& source) {
  core::PipelineConfig pipeline_config;
  core::NavigatorConfig& config = pipeline_config.navigator;
  if (!core::parse_method(options.method.c_str(), &config.method)) {
    std::fprintf(stderr, "pasillo: error: --method: unknown method '%s' (axis, potential, nd)\n",
                 options.method.c_str());
    return kExitBadInput;
  }
  core::MedianFilterConfig& filter_config = pipeline_config.filter;
  filter_config.half_window = static_cast<uint16_t>(options.median_half_window);
  for (const core::ConfigCheck& check : {config.validate(), filter_config.validate()}) {
    if (!check.is_ok()) {
      std::fprintf(stderr, "pasillo: error: navigator config: %s: %s\n", check.field, check.reason);
      return kExitBadInput;
    }
  }

  std::string error;
  // The workspace is large (fixed capacity): keep it off the stack.
  auto workspace = std::make_unique<core::NavigatorWorkspace>();
  core::ScanPipeline pipeline(pipeline_config, workspace->nd, &workspace->potential);
  std::vector<float> filtered(core::kMaxScanReadings);
  const bool csv = options.format == "csv";
  if (csv) std::printf("index,stamp_s,yaw_rad,situation,compute_us\n");

  NavOfflineSummary summary;
  SourceScan next;
  const logs::LoggedScan& scan = next.scan;
  while (source.next(&next, &error)) {
    const auto start = std::chrono::steady_clock::now();
    core::ScanView raw = scan.view();
    core::NavResult result{};
    core::Status status;
    if (source.filtered()) {  // a recorded /scan_filtered: the navigator stage alone
      std::copy_n(scan.range_m.begin(), std::min(scan.range_m.size(), filtered.size()),
                  filtered.begin());
      status = pipeline.navigate(raw, next.stamp_ms, &result);
    } else {
      status = pipeline.step(raw, next.stamp_ms, filtered.data(), filtered.size(), &result);
    }
    const auto stop = std::chrono::steady_clock::now();
    if (status != core::Status::kOk) {
      std::fprintf(stderr, "pasillo: error: %s: scan rejected by the core: %s\n",
                   source.position(next).c_str(), core::status_name(status));
      return kExitBadInput;
    }
    const double compute_us = std::chrono::duration<double, std::micro>(stop - start).count();
    const char* situation = core::situation_name(result.situation);
    if (csv) {
      // The set-point with every bit (%.9g reads back as the same float).
      std::printf("%zu,%.6f,%.9g,%s,%.1f\n", summary.scans, scan.stamp_s,
                  static_cast<double>(result.yaw_rad), situation, compute_us);
    }
    core::ScanView view = raw;  // what the navigator saw
    view.range_m = filtered.data();
    summary.free_commands.add(view, core::nav_command(result), summary.free_config);
    if (!options.svg_path.empty() && summary.scans == options.svg_scan) {
      SvgSceneInfo info;
      info.title = options.path.substr(options.path.find_last_of('/') + 1) + ", scan " +
                   std::to_string(summary.scans);
      info.safety_radius_m = config.safety_radius_m;
      info.vehicle_radius_m = 0.5f * config.nd.vehicle_diameter_m;
      if (!write_text(options.svg_path, render_svg_scene(view, result, info))) {
        std::fprintf(stderr, "pasillo: error: --svg: cannot write %s\n", options.svg_path.c_str());
        return kExitBadInput;
      }
    }
    if (summary.scans == 0) summary.first_stamp_s = scan.stamp_s;
    summary.last_stamp_s = scan.stamp_s;
    ++summary.scans;
    ++summary.situations[situation];
    const double yaw = static_cast<double>(result.yaw_rad);
    if (!std::isfinite(yaw)) {
      ++summary.non_finite_yaw;
    } else {
      summary.sum_abs_yaw += std::fabs(yaw);
      summary.max_abs_yaw = std::max(summary.max_abs_yaw, std::fabs(yaw));
    }
    summary.compute_us.push_back(compute_us);
  }
  if (!error.empty()) {
    std::fprintf(stderr, "pasillo: error: %s\n", error.c_str());
    return kExitBadInput;
  }
  if (!options.svg_path.empty() && options.svg_scan >= summary.scans) {
    std::fprintf(stderr, "pasillo: error: --svg-scan %zu: %s has only %zu scans\n",
                 options.svg_scan, options.path.c_str(), summary.scans);
    return kExitBadInput;
  }
  if (options.format == "json") {
    print_nav_offline_json(stdout, options, source, summary);
  } else {
    print_nav_offline_summary(csv ? stderr : stdout, options, source, summary);
  }
  return summary.non_finite_yaw == 0 ? 0 : 1;
}

}  // namespace cli
}  // namespace pasillo
