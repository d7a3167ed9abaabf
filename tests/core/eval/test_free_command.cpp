// The free-command share: the exact segment test against a sampled brute-force
// reference on random scans, and hand-made scans with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/eval/free_command.hpp"

namespace pasillo {
namespace {

using core::Command;
using core::FreeCommandConfig;
using core::FreeCommandTally;
using core::ScanView;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kPi = 3.14159265358979323846;

// 361 readings over [-pi/2, pi/2] (0.5 deg), all +inf unless set.
struct HandScan {
  std::vector<float> range = std::vector<float>(361, kInf);
  ScanView view() const {
    return ScanView{
        range.data(), range.size(), static_cast<float>(-kPi / 2), static_cast<float>(kPi / 360.0),
        0.02f,        30.0f};
  }
  // The reading nearest angle_deg.
  HandScan& at(double angle_deg, float r) {
    range[static_cast<size_t>(std::lround((angle_deg + 90.0) * 2.0))] = r;
    return *this;
  }
};

// Reference: the ray sampled every 0.1 mm, the distance of every usable reading
// to the nearest sample.
bool reference_free(const ScanView& scan, double theta, const FreeCommandConfig& c) {
  for (size_t i = 0; i < scan.count; ++i) {
    if (!scan.is_usable(i)) continue;
    const double a = scan.angle_at(i), r = scan.range_m[i];
    const double px = r * std::cos(a), py = r * std::sin(a);
    for (int k = 0; k <= 6000; ++k) {
      const double t = static_cast<double>(c.ray_length_m) * k / 6000.0;
      if (std::hypot(px - t * std::cos(theta), py - t * std::sin(theta)) <= c.clearance_m) {
        return false;
      }
    }
  }
  return true;
}

TEST(FreeCommand, EmptyScanIsFreeEverywhere) {
  const HandScan s;
  for (double deg = -180.0; deg <= 180.0; deg += 15.0) {
    EXPECT_TRUE(core::ray_is_free(s.view(), static_cast<float>(deg * kPi / 180.0), {}));
  }
  EXPECT_TRUE(core::scan_counts(s.view(), {}));
}

TEST(FreeCommand, PointAheadBlocksOnlyNearbyDirections) {
  HandScan s;
  s.at(0.0, 0.8f);  // 0.8 m ahead: 0.2 m beyond the ray's end
  EXPECT_FALSE(core::ray_is_free(s.view(), 0.0f, {}));
  // Rotated by theta the end point (0.6 cos, 0.6 sin) is at distance
  // sqrt(0.8^2 + 0.6^2 - 0.96 cos theta) from the point: 0.3 at cos = 0.91146.
  const double edge = std::acos((0.64 + 0.36 - 0.09) / 0.96);
  EXPECT_FALSE(core::ray_is_free(s.view(), static_cast<float>(edge - 0.01), {}));
  EXPECT_TRUE(core::ray_is_free(s.view(), static_cast<float>(edge + 0.01), {}));
  EXPECT_TRUE(core::ray_is_free(s.view(), static_cast<float>(-edge - 0.01), {}));
  EXPECT_TRUE(core::ray_is_free(s.view(), static_cast<float>(kPi / 2), {}));
}

TEST(FreeCommand, BeyondTheRayEndAndBehindAreFree) {
  HandScan s;
  s.at(0.0, 0.95f);  // 0.35 m past the end of the ray
  EXPECT_TRUE(core::ray_is_free(s.view(), 0.0f, {}));
  s.at(0.0, kInf).at(80.0, 0.4f);  // beside the sensor, 0.4 m away
  EXPECT_TRUE(core::ray_is_free(s.view(), static_cast<float>(-kPi / 2), {}));
  EXPECT_FALSE(core::ray_is_free(s.view(), static_cast<float>(80.0 * kPi / 180.0), {}));
}

TEST(FreeCommand, SideWallCloserThanClearanceBlocksEveryForwardRay) {
  HandScan s;
  for (double deg = 10.0; deg <= 90.0; deg += 0.5) {  // wall y = 0.25 m on the left
    s.at(deg, static_cast<float>(0.25 / std::sin(deg * kPi / 180.0)));
  }
  EXPECT_FALSE(core::ray_is_free(s.view(), 0.0f, {}));
  EXPECT_FALSE(core::ray_is_free(s.view(), -0.3f, {}));  // the ray's origin is 0.25 m away
  EXPECT_FALSE(core::scan_counts(s.view(), {}));         // and the vehicle is too close
}

TEST(FreeCommand, UnusableReadingsNeverBlock) {
  HandScan s;
  s.at(0.0, std::numeric_limits<float>::quiet_NaN()).at(1.0, 0.01f).at(-1.0, 31.0f);
  EXPECT_TRUE(core::ray_is_free(s.view(), 0.0f, {}));
  EXPECT_TRUE(core::scan_counts(s.view(), {}));
}

TEST(FreeCommand, TooCloseThreshold) {
  HandScan s;
  s.at(120.0 - 180.0, 0.36f);
  EXPECT_TRUE(core::scan_counts(s.view(), {}));
  s.at(-60.0, 0.34f);
  EXPECT_FALSE(core::scan_counts(s.view(), {}));
}

TEST(FreeCommand, AgreesWithSampledReferenceOnRandomScans) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<float> range(0.1f, 1.2f);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::bernoulli_distribution hit(0.01);
  const FreeCommandConfig c;
  int disagreements = 0, free = 0;
  for (int trial = 0; trial < 300; ++trial) {
    HandScan s;
    for (float& r : s.range) r = hit(rng) ? range(rng) : kInf;
    const double theta = angle(rng);
    const bool exact = core::ray_is_free(s.view(), static_cast<float>(theta), c);
    free += exact ? 1 : 0;
    if (exact != reference_free(s.view(), theta, c)) ++disagreements;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(free, 20);  // both answers occur
  EXPECT_LT(free, 280);
}

TEST(FreeCommand, TallyCountsBlockedAsNotFreeAndSkipsTooClose) {
  HandScan open_scan, near_scan;
  open_scan.at(0.0, 0.8f);
  near_scan.at(45.0, 0.2f);
  FreeCommandTally tally;
  const FreeCommandConfig c;
  tally.add(open_scan.view(), Command{false, 1.0f}, c);   // free
  tally.add(open_scan.view(), Command{false, 0.0f}, c);   // into the point
  tally.add(open_scan.view(), Command{true, 1.0f}, c);    // blocked: never free
  tally.add(near_scan.view(), Command{false, -1.0f}, c);  // too close: not counted
  EXPECT_EQ(tally.scans, 4u);
  EXPECT_EQ(tally.counted, 3u);
  EXPECT_EQ(tally.excluded(), 1u);
  EXPECT_EQ(tally.free, 1u);
  EXPECT_EQ(tally.blocked, 1u);
  EXPECT_EQ(tally.toward_reading(), 1u);
  EXPECT_DOUBLE_EQ(tally.share(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(FreeCommandTally{}.share(), 0.0);
}

}  // namespace
}  // namespace pasillo
