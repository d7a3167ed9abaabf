// `pasillo nav offline`'s summary, readable or JSON, from one set of totals.
#include "components/cli/offline/nav_offline_summary.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace pasillo {
namespace cli {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = p * static_cast<double>(v.size() - 1);
  return v[static_cast<std::size_t>(std::lround(pos))];
}

// A float parameter as its decimal value (0.3, not 0.30000001192092896).
double decimal(float v) {
  return std::round(static_cast<double>(v) * 1e6) / 1e6;
}

double mean_abs_yaw_deg(const NavOfflineSummary& s) {
  return s.scans == 0 ? 0.0 : kDeg * s.sum_abs_yaw / static_cast<double>(s.scans);
}

}  // namespace

void print_nav_offline_summary(std::FILE* out, const NavOfflineOptions& options,
                               const ScanSource& source, const NavOfflineSummary& s) {
  std::fprintf(out, "pasillo nav offline: %s\n", options.path.c_str());
  std::fprintf(out, "  log format        %s (%zu non-scan lines skipped)\n",
               source.format_name().c_str(), source.skipped());
  if (source.filtered()) {
    std::fprintf(out, "  method            %s, median filter skipped (scans already filtered)\n",
                 options.method.c_str());
  } else {
    std::fprintf(out, "  method            %s, median filter K=%d\n", options.method.c_str(),
                 options.median_half_window);
  }
  std::fprintf(out, "  scans             %zu over %.1f s\n", s.scans,
               s.last_stamp_s - s.first_stamp_s);
  std::fprintf(out, "  situations       ");
  for (const auto& kv : s.situations) {
    std::fprintf(out, " %s %zu (%.1f %%)", kv.first.c_str(), kv.second,
                 100.0 * static_cast<double>(kv.second) / static_cast<double>(s.scans));
  }
  std::fprintf(out, "\n");
  if (s.scans > 0) {
    std::fprintf(out,
                 "  yaw set-point     mean |yaw| %.2f deg, max |yaw| %.2f deg, non-finite %zu\n",
                 mean_abs_yaw_deg(s), kDeg * s.max_abs_yaw, s.non_finite_yaw);
    std::fprintf(out,
                 "  free commands     %.1f %% (%zu of %zu scans; %zu with a reading nearer than "
                 "%.2f m left out; not free: %zu blocked, %zu toward a reading)\n",
                 100.0 * s.free_commands.share(), s.free_commands.free, s.free_commands.counted,
                 s.free_commands.excluded(), static_cast<double>(s.free_config.too_close_m),
                 s.free_commands.blocked, s.free_commands.toward_reading());
    std::fprintf(out,
                 "  compute           median %.1f us, p95 %.1f us, max %.1f us per scan (filter + "
                 "navigator)\n",
                 percentile(s.compute_us, 0.5), percentile(s.compute_us, 0.95),
                 percentile(s.compute_us, 1.0));
  }
}

void print_nav_offline_json(std::FILE* out, const NavOfflineOptions& options,
                            const ScanSource& source, const NavOfflineSummary& s) {
  nlohmann::json situations = nlohmann::json::object();
  for (const auto& kv : s.situations) situations[kv.first] = kv.second;
  const core::FreeCommandTally& t = s.free_commands;
  const nlohmann::json j = {
      {"path", options.path},
      {"log_format", source.format_name()},
      {"method", options.method},
      {"median_half_window",
       source.filtered() ? nlohmann::json(nullptr) : nlohmann::json(options.median_half_window)},
      {"scans", s.scans},
      {"duration_s", s.last_stamp_s - s.first_stamp_s},
      {"situations", situations},
      {"yaw",
       {{"mean_abs_deg", mean_abs_yaw_deg(s)},
        {"max_abs_deg", kDeg * s.max_abs_yaw},
        {"non_finite", s.non_finite_yaw}}},
      {"free_commands",
       {{"share", t.share()},
        {"free", t.free},
        {"counted", t.counted},
        {"excluded_too_close", t.excluded()},
        {"blocked", t.blocked},
        {"toward_reading", t.toward_reading()},
        {"ray_length_m", decimal(s.free_config.ray_length_m)},
        {"clearance_m", decimal(s.free_config.clearance_m)},
        {"too_close_m", decimal(s.free_config.too_close_m)}}},
      {"compute_us",
       {{"median", percentile(s.compute_us, 0.5)},
        {"p95", percentile(s.compute_us, 0.95)},
        {"max", percentile(s.compute_us, 1.0)}}},
  };
  std::fprintf(out, "%s\n", j.dump(2).c_str());
}

}  // namespace cli
}  // namespace pasillo
