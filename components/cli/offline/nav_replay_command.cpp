// `pasillo nav replay`: re-runs the navigator over a recording's /scan_filtered and
// compares its set-points with the recorded /yaw_cmd of one navigator
// (docs/RECORDING.md, "What-if replay"). Every bad input is one line, exit 2.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "components/cli/commands.hpp"
#include "components/cli/offline/recording.hpp"
#include "components/cli/offline/replay.hpp"
#include "components/cli/offline/replay_config.hpp"
#include "components/cli/offline/replay_output.hpp"
#include "components/cli/offline/yaw_plot.hpp"
#include "components/common/one_line.hpp"

namespace pasillo {
namespace cli {
namespace {

int bad_input(const std::string& message) {
  std::fprintf(stderr, "pasillo: error: %s\n", message.c_str());
  return kExitBadInput;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + one_line(n);
  return s;
}

// The navigator to compare with: --source, else the only one on /yaw_cmd.
bool pick_source(const NavReplayOptions& o, const std::vector<std::string>& sources,
                 std::string* source, std::string* error) {
  if (!o.source.empty()) {
    if (std::find(sources.begin(), sources.end(), o.source) == sources.end()) {
      *error = "--source " + one_line(o.source) + ": " + o.path + " has no /yaw_cmd from it (" +
               "sources: " + quoted_list(sources) + ")";
      return false;
    }
    *source = o.source;
    return true;
  }
  if (sources.size() > 1) {
    *error = o.path + ": /yaw_cmd has several sources (" + quoted_list(sources) +
             "): choose one with --source";
    return false;
  }
  *source = sources.front();
  return true;
}

}  // namespace

int run_nav_replay(const NavReplayOptions& o) {
  core::Method method_override = core::Method::kNd;
  if (!o.method.empty() && !core::parse_method(o.method.c_str(), &method_override)) {
    return bad_input("--method: unknown method '" + one_line(o.method) + "' (axis, potential, nd)");
  }
  ReplayFeed feed = ReplayFeed::kConsumed;
  if (o.feed == "all") {
    feed = ReplayFeed::kAll;
  } else if (o.feed != "consumed") {
    return bad_input("--feed: unknown choice '" + one_line(o.feed) + "' (consumed, all)");
  }
  if (!(o.tolerance_rad >= 0.0)) return bad_input("--tolerance: must be >= 0 rad");
  if (!o.png_path.empty() && !yaw_png_available()) {
    return bad_input("--png " + o.png_path + ": this build has no OpenCV (use --svg)");
  }
  if (!is_mcap_file(o.path)) return bad_input(o.path + ": not an MCAP recording (no MCAP magic)");
  Recording recording;
  if (!recording.open(o.path)) return bad_input(recording.error());
  if (recording.messages("/scan_filtered").empty()) {
    return bad_input(o.path + ": no /scan_filtered messages, nothing to replay (recorded topics: " +
                     recording.topic_list() + ")");
  }
  std::string error;
  std::vector<std::string> sources;
  if (!recorded_sources(recording, &sources, &error)) return bad_input(error);
  if (sources.empty()) {
    return bad_input(o.path + ": no /yaw_cmd messages, nothing to compare with (recorded topics: " +
                     recording.topic_list() + ")");
  }
  ReplaySetup setup;
  if (!pick_source(o, sources, &setup.source, &error)) return bad_input(error);
  ReplayConfig config;
  if (!choose_replay_config(o.config_path, recording, setup.source, &config, &error)) {
    return bad_input(error);
  }
  if (!o.method.empty()) config.config.method = method_override;
  const core::ConfigCheck check = config.config.validate();
  if (!check.is_ok()) {
    return bad_input("navigator config " + config.origin + ": " + check.field + ": " +
                     check.reason);
  }
  setup.config = config.config;
  setup.follow_selections = o.method.empty();
  setup.feed = feed;
  setup.tolerance_rad = o.tolerance_rad;

  // The picture's file is made now: a path that cannot be written fails before the work.
  std::ofstream svg;
  if (!o.svg_path.empty()) {
    svg.open(o.svg_path);
    if (!svg) return bad_input("--svg: cannot write " + o.svg_path);
  }
  ReplayReport report;
  if (!replay_recording(recording, setup, &report, &error)) return bad_input(error);
  if (report.paired == 0) {
    return bad_input(o.path + ": no /yaw_cmd of " + one_line(setup.source) +
                     " carries the stamp of a fed /scan_filtered scan: nothing to compare");
  }

  ReplayContext context{
      o.path, config.origin,  core::method_name(setup.config.method), !o.method.empty(),
      o.feed, o.tolerance_rad};
  if (o.format == "json") {
    std::printf("%s\n", replay_json(context, report).c_str());
  } else if (o.format == "csv") {
    print_replay_csv(stdout, report);
    print_replay_summary(stderr, context, report);
  } else {
    print_replay_summary(stdout, context, report);
  }
  if (!o.svg_path.empty() || !o.png_path.empty()) {
    const YawPlotLayout layout = layout_yaw_plot(replay_plot(context, report));
    if (!o.svg_path.empty()) {
      svg << render_yaw_svg(layout);
      if (!svg.flush()) return bad_input("--svg: cannot write " + o.svg_path);
    }
    if (!o.png_path.empty() && !write_yaw_png(layout, o.png_path, &error)) {
      return bad_input(error);
    }
  }
  return report.first_divergence ? 1 : 0;
}

}  // namespace cli
}  // namespace pasillo
