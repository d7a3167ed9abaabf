// Printing a replay (see replay_output.hpp).
#include "components/cli/offline/replay_output.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "components/common/one_line.hpp"

namespace pasillo {
namespace cli {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

double share(std::size_t part, std::size_t whole) {
  return whole == 0 ? 100.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
}

double t0(const ReplayReport& r) {
  return r.rows.empty() ? 0.0 : r.rows.front().stamp_s;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + one_line(n);
  return s;
}

// JSON has no infinity: an error the replay could not compute is null.
nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nullptr;
}

}  // namespace

void print_replay_summary(std::FILE* out, const ReplayContext& c, const ReplayReport& r) {
  std::fprintf(out, "pasillo nav replay: %s\n", c.path.c_str());
  std::fprintf(out, "  source            %s (%zu commands", one_line(r.source).c_str(), r.commands);
  if (!r.other_sources.empty())
    std::fprintf(out, "; other sources: %s", joined(r.other_sources).c_str());
  std::fprintf(out, ")\n  configuration     %s\n", c.config_origin.c_str());
  std::fprintf(out, "  method            %s%s, %zu recorded selections applied\n", c.method.c_str(),
               c.method_fixed ? " (--method: recorded selections ignored)" : "", r.selections);
  std::fprintf(out,
               "  scans             %zu on /scan_filtered: %zu fed (--feed %s; %zu without a "
               "recorded command), %zu not consumed by %s, %zu rejected\n",
               r.rows.size(), r.fed, c.feed.c_str(), r.fed_without_command, r.not_consumed,
               one_line(r.source).c_str(), r.rejected);
  std::fprintf(out,
               "  recorded          %zu commands paired, %zu without a recorded scan, %zu held "
               "copies ignored; %zu sequence gaps, %zu restarts\n",
               r.paired, r.unpaired_commands, r.held_copies, r.sequence_gaps, r.restarts);
  std::fprintf(out,
               "  agreement         %zu/%zu bit-identical (%.1f %%), %zu/%zu within %g rad (%.1f "
               "%%), %zu situation mismatches\n",
               r.exact, r.paired, share(r.exact, r.paired), r.agrees, r.paired, c.tolerance_rad,
               share(r.agrees, r.paired), r.situation_mismatches);
  std::fprintf(out, "  yaw error         median %.4f deg, max %.4f deg\n",
               kDeg * r.median_error_rad, kDeg * r.max_error_rad);
  if (r.first_divergence) {
    const ReplayRow& row = r.rows[*r.first_divergence];
    std::fprintf(out,
                 "  first divergence  scan %zu at %.3f s (stamp %.6f s): recorded %.4f deg (%s), "
                 "replayed ",
                 row.scan_index, row.stamp_s - t0(r), row.stamp_s, kDeg * row.recorded_yaw,
                 situation_label(row.recorded_situation).c_str());
    if (row.rejected) {
      std::fprintf(out, "none (scan rejected)\n");
    } else {
      std::fprintf(out, "%.4f deg (%s)\n", kDeg * row.replayed_yaw,
                   situation_label(row.replayed_situation).c_str());
    }
  } else {
    std::fprintf(out, "  first divergence  none\n");
  }
  std::fprintf(out, "  per situation    ");
  for (const auto& [code, s] : r.by_situation) {
    std::fprintf(out, " %s %zu: %.1f %% within, max %.4f deg;", situation_label(code).c_str(),
                 s.paired, share(s.agrees, s.paired), kDeg * s.max_error_rad);
  }
  std::fprintf(out, "\n");
}

std::string replay_json(const ReplayContext& c, const ReplayReport& r) {
  nlohmann::json j;
  j["file"] = c.path;
  j["source"] = r.source;
  j["other_sources"] = r.other_sources;
  j["config"] = c.config_origin;
  j["method"] = c.method;
  j["method_fixed"] = c.method_fixed;
  j["feed"] = c.feed;
  j["tolerance_rad"] = c.tolerance_rad;
  j["scans"] = r.rows.size();
  j["fed"] = r.fed;
  j["not_consumed"] = r.not_consumed;
  j["rejected"] = r.rejected;
  j["fed_without_command"] = r.fed_without_command;
  j["commands"] = r.commands;
  j["held_copies"] = r.held_copies;
  j["unpaired_commands"] = r.unpaired_commands;
  j["sequence_gaps"] = r.sequence_gaps;
  j["restarts"] = r.restarts;
  j["selections"] = r.selections;
  j["paired"] = r.paired;
  j["exact"] = r.exact;
  j["agrees"] = r.agrees;
  j["agree_share"] = share(r.agrees, r.paired) / 100.0;
  j["situation_mismatches"] = r.situation_mismatches;
  j["median_error_rad"] = finite_or_null(r.median_error_rad);
  j["max_error_rad"] = finite_or_null(r.max_error_rad);
  if (r.first_divergence) {
    const ReplayRow& row = r.rows[*r.first_divergence];
    j["first_divergence"] = {{"scan", row.scan_index},
                             {"t_s", row.stamp_s - t0(r)},
                             {"stamp_s", row.stamp_s},
                             {"recorded_yaw_rad", row.recorded_yaw},
                             {"recorded_situation", situation_label(row.recorded_situation)},
                             {"replayed_yaw_rad", row.rejected ? nlohmann::json(nullptr)
                                                               : nlohmann::json(row.replayed_yaw)},
                             {"replayed_situation",
                              row.rejected ? "rejected" : situation_label(row.replayed_situation)}};
  } else {
    j["first_divergence"] = nullptr;
  }
  nlohmann::json per = nlohmann::json::object();
  for (const auto& [code, s] : r.by_situation) {
    per[situation_label(code)] = {{"paired", s.paired},
                                  {"exact", s.exact},
                                  {"agrees", s.agrees},
                                  {"max_error_rad", finite_or_null(s.max_error_rad)}};
  }
  j["by_situation"] = per;
  return j.dump();
}

void print_replay_csv(std::FILE* out, const ReplayReport& r) {
  std::fprintf(out,
               "scan,stamp_s,fed,rejected,recorded_yaw_rad,replayed_yaw_rad,error_rad,"
               "recorded_situation,replayed_situation,agrees,exact\n");
  for (const ReplayRow& row : r.rows) {
    std::fprintf(out, "%zu,%.6f,%d,%d,", row.scan_index, row.stamp_s, row.fed, row.rejected);
    if (row.recorded) std::fprintf(out, "%.9g", static_cast<double>(row.recorded_yaw));
    std::fprintf(out, ",");
    if (row.fed && !row.rejected) std::fprintf(out, "%.9g", static_cast<double>(row.replayed_yaw));
    std::fprintf(out, ",");
    if (row.recorded && row.fed) std::fprintf(out, "%.9g", row.error_rad);
    std::fprintf(out, ",%s,%s,%d,%d\n",
                 row.recorded ? situation_label(row.recorded_situation).c_str() : "",
                 row.fed && !row.rejected ? situation_label(row.replayed_situation).c_str() : "",
                 row.agrees, row.exact);
  }
}

YawPlot replay_plot(const ReplayContext& c, const ReplayReport& r) {
  YawPlot plot;
  plot.title = c.path.substr(c.path.find_last_of('/') + 1) + ": " + r.source + ", recorded vs " +
               "replayed (" + c.config_origin + ")";
  for (const ReplayRow& row : r.rows) {
    plot.t_s.push_back(row.stamp_s - t0(r));
    plot.recorded_deg.push_back(row.recorded ? kDeg * row.recorded_yaw : std::nan(""));
    plot.replayed_deg.push_back(row.fed && !row.rejected ? kDeg * row.replayed_yaw : std::nan(""));
  }
  if (r.first_divergence) plot.divergence_t_s = r.rows[*r.first_divergence].stamp_s - t0(r);
  return plot;
}

}  // namespace cli
}  // namespace pasillo
