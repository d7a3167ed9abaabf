// The soak's growth test.
#include "tests/soak/soak_judge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pasillo {
namespace soak {
namespace {

double mean(std::vector<double>::const_iterator first, std::vector<double>::const_iterator last) {
  double sum = 0.0;
  for (auto it = first; it != last; ++it) sum += *it;
  return first == last ? 0.0 : sum / static_cast<double>(last - first);
}

std::string format(const char* fmt, double a, double b) {
  char line[160];
  std::snprintf(line, sizeof line, fmt, a, b);
  return line;
}

}  // namespace

double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return 0.0;
  const double mx = mean(x.begin(), x.begin() + static_cast<long>(n));
  const double my = mean(y.begin(), y.begin() + static_cast<long>(n));
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0.0 ? sxy / sxx : 0.0;
}

ProcessVerdict judge_process(const std::string& name, const std::vector<Row>& rows, double warmup_s,
                             const GrowthLimits& limits) {
  ProcessVerdict v;
  v.name = name;
  std::vector<double> t_min, rss, cpu;
  for (const Row& r : rows) {
    if (r.t_s < warmup_s) continue;
    if (t_min.empty()) {
      v.fds_start = r.fds;
      v.threads_start = r.threads;
    }
    t_min.push_back(r.t_s / 60.0);
    rss.push_back(r.rss_kib);
    cpu.push_back(r.cpu_pct);
    v.fds_max = std::max(v.fds_max, r.fds);
    v.threads_max = std::max(v.threads_max, r.threads);
  }
  v.samples = rss.size();
  if (v.samples < 20) {
    v.reasons.push_back("only " + std::to_string(v.samples) + " samples after the warm-up");
  }
  if (v.samples == 0) return v;
  const long ends = static_cast<long>(std::min<std::size_t>(10, (v.samples + 1) / 2));
  v.rss_start_kib = rss.front();
  v.rss_end_kib = rss.back();
  v.rss_max_kib = *std::max_element(rss.begin(), rss.end());
  v.rss_slope_kib_per_min = least_squares_slope(t_min, rss);
  v.rss_growth_kib = mean(rss.end() - ends, rss.end()) - mean(rss.begin(), rss.begin() + ends);
  v.cpu_mean_pct = mean(cpu.begin(), cpu.end());
  std::sort(cpu.begin(), cpu.end());
  const double rank = std::ceil(0.99 * static_cast<double>(cpu.size()));
  v.cpu_p99_pct = cpu[std::min(cpu.size() - 1, static_cast<std::size_t>(std::max(rank, 1.0)) - 1)];

  if (v.rss_slope_kib_per_min >= limits.rss_slope_kib_per_min) {
    v.reasons.push_back(format("RSS slope %.1f KiB/min >= %.1f", v.rss_slope_kib_per_min,
                               limits.rss_slope_kib_per_min));
  }
  if (v.rss_growth_kib >= limits.rss_growth_kib) {
    v.reasons.push_back(
        format("RSS growth %.0f KiB >= %.0f", v.rss_growth_kib, limits.rss_growth_kib));
  }
  if (v.fds_max > v.fds_start) {
    v.reasons.push_back(format("fds rose from %.0f to %.0f", v.fds_start, v.fds_max));
  }
  if (v.threads_max > v.threads_start) {
    v.reasons.push_back(format("threads rose from %.0f to %.0f", v.threads_start, v.threads_max));
  }
  v.pass = v.reasons.empty();
  return v;
}

}  // namespace soak
}  // namespace pasillo
