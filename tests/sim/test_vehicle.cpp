// Vehicle kinematics (straight flight, yaw-rate lag, clamp, drift seeding).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/vehicle.hpp"

namespace pasillo {
namespace sim {
namespace {

void fly(Vehicle* v, double pulse, double seconds, double dt = 0.01) {
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < n; ++i) v->step(pulse, dt);
}

TEST(Vehicle, NeutralPulseFliesStraightAtTheForwardSpeed) {
  Vehicle v(VehicleConfig{}, Pose{1.0, 2.0, 0.5}, 1);
  fly(&v, 1500.0, 10.0);
  EXPECT_NEAR(v.state().pose.x, 1.0 + 5.0 * std::cos(0.5), 1e-9);
  EXPECT_NEAR(v.state().pose.y, 2.0 + 5.0 * std::sin(0.5), 1e-9);
  EXPECT_NEAR(v.state().pose.yaw, 0.5, 1e-12);
  EXPECT_EQ(v.state().yaw_rate_rad_s, 0.0);
}

TEST(Vehicle, FullPulseReachesTheMaximumRateThroughTheLag) {
  VehicleConfig c;
  c.max_yaw_rate_rad_s = 1.5;
  c.yaw_lag_s = 0.2;
  c.speed_m_s = 0.0;
  Vehicle v(c, Pose{}, 1);
  fly(&v, 2000.0, 0.2);  // one time constant: 1 - 1/e of the final rate
  EXPECT_NEAR(v.state().yaw_rate_rad_s, 1.5 * (1.0 - std::exp(-1.0)), 1e-9);
  // Heading is the integral of the lagged rate: W (T - tau (1 - e^(-T/tau))).
  EXPECT_NEAR(v.state().pose.yaw, 1.5 * (0.2 - 0.2 * (1.0 - std::exp(-1.0))), 1e-9);
  fly(&v, 2000.0, 1.8);
  EXPECT_NEAR(v.state().yaw_rate_rad_s, 1.5, 1.5 * std::exp(-10.0) + 1e-9);
  Vehicle right(c, Pose{}, 1);
  fly(&right, 1000.0, 2.0);
  EXPECT_NEAR(right.state().yaw_rate_rad_s, -1.5, 1e-3);
  Vehicle clamp(c, Pose{}, 1);
  fly(&clamp, 2600.0, 2.0);  // beyond full scale: clamped to the full rate
  EXPECT_NEAR(clamp.state().yaw_rate_rad_s, 1.5, 1e-3);
  EXPECT_NEAR(v.commanded_rate(1750.0), 0.75, 1e-12);
}

TEST(Vehicle, ConstantTurnDrawsACircleOfRadiusSpeedOverRate) {
  VehicleConfig c;
  c.yaw_lag_s = 0.0;
  c.max_yaw_rate_rad_s = 1.0;
  Vehicle v(c, Pose{}, 1);
  fly(&v, 2000.0, 6.28);  // about one full turn at 1 rad/s on a circle of radius 0.5 m
  EXPECT_NEAR(v.state().pose.x, 0.5 * std::sin(6.28), 1e-5);
  EXPECT_NEAR(v.state().pose.y, 0.5 * (1.0 - std::cos(6.28)), 1e-5);
  EXPECT_NEAR(v.state().pose.yaw, std::remainder(6.28, 2.0 * M_PI), 1e-9);
}

TEST(Vehicle, DriftIsSeededAndSidewaysOnly) {
  VehicleConfig c;
  c.drift_sigma_m_s = 0.05;
  Vehicle a(c, Pose{}, 9), b(c, Pose{}, 9), other(c, Pose{}, 10);
  fly(&a, 1500.0, 20.0);
  fly(&b, 1500.0, 20.0);
  fly(&other, 1500.0, 20.0);
  EXPECT_EQ(a.state().pose.y, b.state().pose.y);
  EXPECT_NE(a.state().pose.y, other.state().pose.y);
  EXPECT_NE(a.state().pose.y, 0.0);
  EXPECT_NEAR(a.state().pose.x, 10.0, 1e-9);  // heading 0: drift moves only y
  EXPECT_LT(std::fabs(a.state().pose.y), 2.0);
}

TEST(Vehicle, RejectsBadConfig) {
  VehicleConfig c;
  c.full_scale_us = 0.0;
  EXPECT_THROW(Vehicle(c, Pose{}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace pasillo
