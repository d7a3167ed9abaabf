// A UTM-30LX-class LaserScan for the tools that publish rt/scan themselves
// (chain_latency stream, soak): readings 0.25 deg apart around straight ahead,
// a 2 m wide corridor with walls at y = +-1 m and a small post ahead, gently
// swaying with the scan index k.
#ifndef PASILLO_TESTS_BENCH_CHAIN_CORRIDOR_SCAN_HPP
#define PASILLO_TESTS_BENCH_CHAIN_CORRIDOR_SCAN_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sensor_msgs/msg/LaserScan.h"

namespace pasillo {
namespace bench {

inline void fill_corridor_scan(std::size_t readings, uint64_t k,
                               sensor_msgs::msg::LaserScan* scan) {
  constexpr double kPi = 3.14159265358979323846;
  const double inc = 0.25 * kPi / 180.0;
  const double amin = -0.5 * static_cast<double>(readings - 1) * inc;
  scan->angle_min(static_cast<float>(amin));
  scan->angle_increment(static_cast<float>(inc));
  scan->angle_max(static_cast<float>(amin + static_cast<double>(readings - 1) * inc));
  scan->range_min(0.023f);
  scan->range_max(30.0f);
  scan->scan_time(0.025f);
  scan->time_increment(static_cast<float>(0.025 / 1440.0));
  scan->header().frame_id("laser");
  std::vector<float>& r = scan->ranges();
  r.resize(readings);
  const double sway = 0.1 * std::sin(0.05 * static_cast<double>(k));
  for (std::size_t i = 0; i < readings; ++i) {
    const double a = amin + static_cast<double>(i) * inc + sway;
    const double s = std::sin(a);
    double range = std::fabs(s) > 1e-3 ? 1.0 / std::fabs(s) : INFINITY;
    if (std::fabs(a - sway - 0.3) < 0.05) range = std::min(range, 1.5);
    r[i] = range > 30.0 ? INFINITY : static_cast<float>(range);
  }
}

}  // namespace bench
}  // namespace pasillo

#endif  // PASILLO_TESTS_BENCH_CHAIN_CORRIDOR_SCAN_HPP
