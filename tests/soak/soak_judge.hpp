// The growth test of the soak: per process, over the samples after the
// warm-up, a least-squares slope of RSS and its end-minus-start growth
// against thresholds, and file descriptors and threads that never rise above
// their value at the end of the warm-up; with the figures of the summary.
#ifndef PASILLO_TESTS_SOAK_SOAK_JUDGE_HPP
#define PASILLO_TESTS_SOAK_SOAK_JUDGE_HPP

#include <string>
#include <vector>

namespace pasillo {
namespace soak {

/// One once-a-second reading of one process (a CSV row).
struct Row {
  double t_s = 0.0;  ///< [s] since the soak started
  double rss_kib = 0.0;
  int fds = 0;
  int threads = 0;
  double cpu_pct = 0.0;  ///< % of one core over the second before
};

/// Growth limits, both of which RSS must stay under (docs/RELIABILITY.md "Soak").
struct GrowthLimits {
  double rss_slope_kib_per_min = 64.0;  ///< least-squares slope after the warm-up
  double rss_growth_kib = 256.0;        ///< mean of the last 10 samples minus the first 10
};

/// Least-squares slope of y over x (dy/dx); 0 with fewer than two distinct x.
double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y);

/// The figures and verdict of one process.
struct ProcessVerdict {
  std::string name;
  std::size_t samples = 0;  ///< after the warm-up
  double rss_start_kib = 0, rss_end_kib = 0, rss_max_kib = 0;
  double rss_slope_kib_per_min = 0, rss_growth_kib = 0;
  int fds_start = 0, fds_max = 0, threads_start = 0, threads_max = 0;
  double cpu_mean_pct = 0, cpu_p99_pct = 0;
  bool pass = false;
  std::vector<std::string> reasons;  ///< why it failed
};

/// Judges the rows of one process (in time order) after `warmup_s`.
ProcessVerdict judge_process(const std::string& name, const std::vector<Row>& rows, double warmup_s,
                             const GrowthLimits& limits);

}  // namespace soak
}  // namespace pasillo

#endif  // PASILLO_TESTS_SOAK_SOAK_JUDGE_HPP
