// MRPT's obstacle sectors from a scan. The disc clearance visits, for each
// reading, only the sectors within asin(c / r) of its bearing (the only ones it
// can block), so the work is per reading, not sectors x readings.
#include "tests/bench/mrpt/mrpt_obstacles.hpp"

#include <algorithm>
#include <cmath>

namespace pasillo {
namespace bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// Sets the sectors outside the scan's field of view to 0.
void mark_unseen(const core::ScanView& scan, std::vector<double>* out) {
  const std::size_t sectors = out->size();
  const double step = 2.0 * kPi / static_cast<double>(sectors);
  const double lo = static_cast<double>(scan.angle_min_rad) - 0.5 * step;
  const double hi = static_cast<double>(scan.angle_max_rad()) + 0.5 * step;
  for (std::size_t k = 0; k < sectors; ++k) {
    const double a = sector_angle(k, sectors);
    if (a < lo || a > hi) (*out)[k] = 0.0;
  }
}

}  // namespace

double sector_angle(std::size_t k, std::size_t n) {
  return kPi * (-1.0 + (2.0 * static_cast<double>(k) + 1.0) / static_cast<double>(n));
}

std::size_t sector_count_for(const core::ScanView& scan) {
  const double inc = static_cast<double>(scan.angle_increment_rad);
  return static_cast<std::size_t>(std::max(3.0, std::round(2.0 * kPi / inc)));
}

void straight_ray_clearance(const core::ScanView& scan, double vehicle_radius_m, double range_m,
                            std::size_t sectors, std::vector<double>* out) {
  out->assign(sectors, 1.0);
  mark_unseen(scan, out);
  const double step = 2.0 * kPi / static_cast<double>(sectors);
  const double c = vehicle_radius_m;
  for (std::size_t i = 0; i < scan.count; ++i) {
    if (!scan.is_usable(i)) continue;
    const double r = scan.range_m[i];
    if (r > range_m + c) continue;  // cannot stop the disc within range_m
    if (r <= c) {                   // already touching: no direction moves freely
      std::fill(out->begin(), out->end(), 0.0);
      return;
    }
    const double phi = static_cast<double>(scan.angle_at(i));
    const double half = std::asin(c / r);
    const long first = static_cast<long>(std::floor((phi - half + kPi) / step - 0.5));
    const long last = static_cast<long>(std::ceil((phi + half + kPi) / step - 0.5));
    for (long j = first; j <= last; ++j) {
      const long n = static_cast<long>(sectors);
      const std::size_t k = static_cast<std::size_t>(((j % n) + n) % n);
      const double delta = wrap(phi - sector_angle(k, sectors));
      const double lateral = r * std::sin(delta);
      if (std::fabs(lateral) >= c || std::cos(delta) <= 0.0) continue;
      const double travel = r * std::cos(delta) - std::sqrt(c * c - lateral * lateral);
      (*out)[k] = std::min((*out)[k], std::max(0.0, travel) / range_m);
    }
  }
}

void nearest_range_sectors(const core::ScanView& scan, double range_m, std::size_t sectors,
                           std::vector<double>* out) {
  out->assign(sectors, 1.0);
  mark_unseen(scan, out);
  const double a0 = static_cast<double>(scan.angle_min_rad);
  const double inc = static_cast<double>(scan.angle_increment_rad);
  for (std::size_t k = 0; k < sectors; ++k) {
    if ((*out)[k] == 0.0 || scan.count == 0) continue;
    const double i = std::round((sector_angle(k, sectors) - a0) / inc);
    const std::size_t index =
        static_cast<std::size_t>(std::min(std::max(i, 0.0), static_cast<double>(scan.count - 1)));
    if (scan.is_usable(index)) {
      (*out)[k] = std::min(1.0, static_cast<double>(scan.range_m[index]) / range_m);
    }
  }
}

}  // namespace bench
}  // namespace pasillo
