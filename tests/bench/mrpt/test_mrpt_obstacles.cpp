// MRPT's obstacle sectors from our scans: the disc's free travel against a
// marching reference, unseen directions, touching readings, bare ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "tests/bench/mrpt/mrpt_obstacles.hpp"

namespace pasillo {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kInf = std::numeric_limits<float>::infinity();

// 181 readings over [-pi/2, pi/2] (1 deg), as a CARMEN log.
struct Scan {
  std::vector<float> range = std::vector<float>(181, kInf);
  core::ScanView view() const {
    return core::ScanView{
        range.data(), range.size(), static_cast<float>(-kPi / 2), static_cast<float>(kPi / 180.0),
        0.02f,        30.0f};
  }
};

// Reference: march the disc along the sector's direction in 0.1 mm steps.
double reference_travel(const core::ScanView& scan, double c, double range, double angle) {
  for (double t = 0.0; t <= range; t += 1e-4) {
    for (std::size_t i = 0; i < scan.count; ++i) {
      if (!scan.is_usable(i)) continue;
      const double a = scan.angle_at(i), r = scan.range_m[i];
      if (std::hypot(r * std::cos(a) - t * std::cos(angle), r * std::sin(a) - t * std::sin(angle)) <
          c) {
        return t / range;
      }
    }
  }
  return 1.0;
}

TEST(MrptObstacles, SectorsSpanTheCircle) {
  const Scan s;
  EXPECT_EQ(bench::sector_count_for(s.view()), 360u);
  EXPECT_NEAR(bench::sector_angle(0, 360), -kPi + kPi / 360, 1e-12);
  EXPECT_NEAR(bench::sector_angle(359, 360), kPi - kPi / 360, 1e-12);
}

TEST(MrptObstacles, EmptyScanIsFreeInViewAndBlockedBehind) {
  const Scan s;
  std::vector<double> out;
  bench::straight_ray_clearance(s.view(), 0.35, 2.5, 360, &out);
  ASSERT_EQ(out.size(), 360u);
  EXPECT_EQ(out[180], 1.0);  // just left of ahead
  EXPECT_EQ(out[0], 0.0);    // behind: unseen
  EXPECT_EQ(out[90], 1.0);   // -89.5 deg: inside the field of view
  EXPECT_EQ(out[80], 0.0);   // -99.5 deg: outside
}

TEST(MrptObstacles, DiscTravelMatchesMarchingReference) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<float> range(0.4f, 3.0f);
  std::bernoulli_distribution hit(0.05);
  for (int trial = 0; trial < 5; ++trial) {
    Scan s;
    for (float& r : s.range) r = hit(rng) ? range(rng) : kInf;
    std::vector<double> out;
    bench::straight_ray_clearance(s.view(), 0.35, 2.5, 360, &out);
    for (std::size_t k = 91; k < 270; k += 7) {  // sectors inside the field of view
      EXPECT_NEAR(out[k], reference_travel(s.view(), 0.35, 2.5, bench::sector_angle(k, 360)), 1e-4)
          << "trial " << trial << " sector " << k;
    }
  }
}

TEST(MrptObstacles, TouchingReadingBlocksEveryDirection) {
  Scan s;
  s.range[90] = 0.3f;
  std::vector<double> out;
  bench::straight_ray_clearance(s.view(), 0.35, 2.5, 360, &out);
  for (double v : out) EXPECT_EQ(v, 0.0);
}

TEST(MrptObstacles, NearestRangeIsTheBareReading) {
  Scan s;
  s.range[89] = s.range[90] = s.range[91] = 1.25f;                        // -1..1 deg
  s.range[100] = s.range[101] = std::numeric_limits<float>::quiet_NaN();  // 10, 11 deg
  std::vector<double> out;
  bench::nearest_range_sectors(s.view(), 2.5, 360, &out);
  EXPECT_NEAR(out[179], 0.5, 1e-6);  // -0.5 deg: reading 89 or 90
  EXPECT_NEAR(out[180], 0.5, 1e-6);  // +0.5 deg: reading 90 or 91
  EXPECT_EQ(out[190], 1.0);          // +10.5 deg: an error reading is free
  EXPECT_EQ(out[0], 0.0);
}

}  // namespace
}  // namespace pasillo
