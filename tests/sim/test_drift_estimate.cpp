// The navigator's drift estimate against the simulator's truth: scans of the simulated
// URG-04LX (noise on) from a vehicle moving with a known velocity give back that
// velocity and the sideslip, in a corridor with features and in a featureless one
// (where only the sideways motion is observable).
#include <gtest/gtest.h>

#include <cmath>

#include "core/nav/drift_estimator.hpp"
#include "sim/urg_sensor.hpp"
#include "sim/world.hpp"

namespace pasillo {
namespace {

// A 2 m corridor along x from -2 to length, with columns when features is true.
sim::World corridor(double length, bool features) {
  sim::World world;
  world.add_segment({{-2.0, 1.0}, {length, 1.0}});
  world.add_segment({{-2.0, -1.0}, {length, -1.0}});
  if (features) {
    for (double x = 1.0; x < length; x += 2.5) {
      world.add_circle({{x, 0.75}, 0.15});
      world.add_box({x + 1.2, -1.0, x + 1.5, -0.8});
    }
  }
  return world;
}

struct Flight {
  double vx, vy, w;  // body-frame velocity [m/s, m/s, rad/s]
};

// Flies `scans` scans at 10 Hz from (0, y0, yaw0) with the body-frame velocity, feeding
// each scan to the estimator; returns the last estimate.
core::DriftEstimate fly(const sim::World& world, const Flight& f, int scans, double y0, double yaw0,
                        const core::DriftConfig& config) {
  sim::UrgSensor sensor(sim::UrgSensorConfig{}, 7);
  core::DriftEstimator estimator(config);
  static core::DriftWorkspace workspace;
  workspace.count = 0;
  core::DriftEstimate out{};
  sim::Pose pose{0.0, y0, yaw0};
  const double dt = 0.1;
  sim::UrgScan scan;
  for (int k = 0; k < scans; ++k) {
    sensor.scan(world, pose, &scan);
    EXPECT_EQ(estimator.update(scan.view(), static_cast<float>(dt), &workspace, &out),
              core::Status::kOk);
    // Exact motion over dt with constant body velocity (midpoint heading).
    const double mid = pose.yaw + 0.5 * f.w * dt;
    pose.x += (f.vx * std::cos(mid) - f.vy * std::sin(mid)) * dt;
    pose.y += (f.vx * std::sin(mid) + f.vy * std::cos(mid)) * dt;
    pose.yaw += f.w * dt;
  }
  return out;
}

TEST(DriftEstimate, VelocityAndSideslipInACorridorWithFeatures) {
  const core::DriftConfig config;
  const Flight f{0.5, 0.1, 0.0};
  const core::DriftEstimate e = fly(corridor(30.0, true), f, 30, -0.2, 0.05, config);
  ASSERT_TRUE(e.registered);
  EXPECT_GT(e.matches, 40);
  EXPECT_NEAR(e.vx_m_s, 0.5, 0.03);
  EXPECT_NEAR(e.vy_m_s, 0.1, 0.02);
  EXPECT_NEAR(e.crab_rad, std::atan2(0.1, 0.5), 0.04);
}

TEST(DriftEstimate, TurningVehicleDriftingRight) {
  const core::DriftConfig config;
  const Flight f{0.5, -0.08, 0.3};
  const core::DriftEstimate e = fly(corridor(30.0, true), f, 12, 0.2, -0.3, config);
  ASSERT_TRUE(e.registered);
  EXPECT_NEAR(e.vy_m_s, -0.08, 0.03);
  EXPECT_NEAR(e.yaw_rate_rad_s, 0.3, 0.05);
  EXPECT_LT(e.crab_rad, -0.08);
}

// Along bare walls the forward motion is unobservable; the sideways one is seen.
TEST(DriftEstimate, FeaturelessCorridorStillSeesTheSidewaysMotion) {
  const core::DriftConfig config;
  const Flight f{0.5, 0.1, 0.0};
  const core::DriftEstimate e = fly(corridor(60.0, false), f, 30, -0.3, 0.0, config);
  ASSERT_TRUE(e.registered);
  EXPECT_NEAR(e.vy_m_s, 0.1, 0.02);
  // The crab is bounded whatever the unobserved forward speed.
  EXPECT_LE(std::fabs(e.crab_rad), config.max_crab_rad + 1e-6f);
}

TEST(DriftEstimate, HoveringGivesNoCrab) {
  const core::DriftConfig config;
  const core::DriftEstimate e =
      fly(corridor(30.0, true), Flight{0.0, 0.0, 0.0}, 20, 0.0, 0.0, config);
  ASSERT_TRUE(e.registered);
  // Forward is the weaker direction here (columns and boxes only): noisier.
  EXPECT_NEAR(e.vx_m_s, 0.0, 0.05);
  EXPECT_NEAR(e.vy_m_s, 0.0, 0.02);
  EXPECT_NEAR(e.crab_rad, 0.0, 0.05);
}

TEST(DriftEstimate, DisabledGivesNothing) {
  core::DriftConfig config;
  config.enabled = false;
  const core::DriftEstimate e =
      fly(corridor(30.0, true), Flight{0.5, 0.1, 0.0}, 10, 0.0, 0.0, config);
  EXPECT_FALSE(e.registered);
  EXPECT_EQ(e.crab_rad, 0.0f);
}

TEST(DriftEstimate, BadArgumentsAndAGapStartAgain) {
  core::DriftEstimator estimator{core::DriftConfig{}};
  core::DriftEstimate out{};
  core::ScanView empty{nullptr, 0, 0.0f, 0.01f, 0.02f, 4.0f};
  EXPECT_EQ(estimator.update(empty, 0.1f, nullptr, &out), core::Status::kInvalidArgument);
  static core::DriftWorkspace workspace;
  workspace.count = 0;
  EXPECT_EQ(estimator.update(empty, 0.1f, &workspace, &out), core::Status::kOk);
  EXPECT_FALSE(out.registered);
  // A 2 s gap: no registration across it.
  EXPECT_EQ(estimator.update(empty, 2.0f, &workspace, &out), core::Status::kOk);
  EXPECT_FALSE(out.registered);
}

}  // namespace
}  // namespace pasillo
