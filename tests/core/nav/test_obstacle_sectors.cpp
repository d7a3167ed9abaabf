// nearest_per_sector against a brute-force reference over random scans, and
// its edge cases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/nav/obstacle_sectors.hpp"

using pasillo::core::Point2;
using pasillo::core::ScanView;

namespace {

// Reference: the sector of each reading by search; nearest inside R per sector.
std::vector<Point2> reference(const ScanView& scan, float radius, size_t sectors) {
  std::vector<int> best(sectors, -1);
  for (size_t i = 0; i < scan.count; ++i) {
    const float r = scan.range_m[i];
    if (!(r >= scan.range_min_m && r <= scan.range_max_m && r < radius)) continue;
    size_t s = 0;  // sector s holds readings [s * count / sectors, (s + 1) * count / sectors)
    while (i >= (s + 1) * scan.count / sectors) ++s;
    if (best[s] < 0 || r < scan.range_m[static_cast<size_t>(best[s])])
      best[s] = static_cast<int>(i);
  }
  std::vector<Point2> out;
  for (int i : best) {
    if (i < 0) continue;
    const double a = scan.angle_min_rad + i * static_cast<double>(scan.angle_increment_rad);
    const double r = scan.range_m[static_cast<size_t>(i)];
    out.push_back(Point2{static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))});
  }
  return out;
}

}  // namespace

TEST(ObstacleSectors, MatchesTheReferenceOnRandomScans) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> range(0.0f, 5.0f);
  std::uniform_int_distribution<int> kind(0, 9);
  for (int trial = 0; trial < 300; ++trial) {
    const size_t count = 1u + static_cast<size_t>(trial * 7 % 700);
    std::vector<float> r(count);
    for (float& v : r) {
      const int k = kind(rng);
      v = k == 0   ? std::numeric_limits<float>::infinity()
          : k == 1 ? std::numeric_limits<float>::quiet_NaN()
                   : range(rng);
    }
    const ScanView scan{r.data(), count, -2.086f, 0.006136f, 0.02f, 4.0f};
    const size_t sectors = 1u + static_cast<size_t>(trial % 20);
    std::vector<Point2> out(sectors);
    const size_t n = pasillo::core::nearest_per_sector(scan, 2.5f, sectors, out.data(), out.size());
    const std::vector<Point2> expected = reference(scan, 2.5f, sectors);
    ASSERT_EQ(n, expected.size()) << trial;
    for (size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(out[i].x, expected[i].x, 1e-4f) << trial << " " << i;
      EXPECT_NEAR(out[i].y, expected[i].y, 1e-4f) << trial << " " << i;
    }
  }
}

TEST(ObstacleSectors, EdgeCases) {
  std::vector<float> r = {3.0f, 1.0f, 0.01f, 2.0f};  // 0.01 is below range_min: not usable
  const ScanView scan{r.data(), r.size(), 0.0f, 0.5f, 0.02f, 4.0f};
  Point2 out[4];
  // One sector: the nearest usable reading inside R (1.0 m at 0.5 rad).
  ASSERT_EQ(pasillo::core::nearest_per_sector(scan, 2.5f, 1, out, 4), 1u);
  EXPECT_NEAR(out[0].x, std::cos(0.5f), 1e-6f);
  // Nothing inside R, no capacity, bad radius, empty scan: no points.
  EXPECT_EQ(pasillo::core::nearest_per_sector(scan, 0.5f, 4, out, 4), 0u);
  EXPECT_EQ(pasillo::core::nearest_per_sector(scan, 2.5f, 4, out, 0), 0u);
  EXPECT_EQ(pasillo::core::nearest_per_sector(scan, std::nanf(""), 4, out, 4), 0u);
  EXPECT_EQ(pasillo::core::nearest_per_sector(scan, 2.5f, 4, nullptr, 4), 0u);
  const ScanView empty{r.data(), 0, 0.0f, 0.5f, 0.02f, 4.0f};
  EXPECT_EQ(pasillo::core::nearest_per_sector(empty, 2.5f, 4, out, 4), 0u);
  // More sectors than readings: each reading its own sector at most.
  EXPECT_EQ(pasillo::core::nearest_per_sector(scan, 2.5f, 10, out, 4), 2u);  // 1.0 and 2.0
}
