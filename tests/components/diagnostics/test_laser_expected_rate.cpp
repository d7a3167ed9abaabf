// The laser's expected scan rate range from its own settings: the full MS at
// 115200 bit/s is line-bound (8.03 Hz) below the motor's 10 Hz; at 750000 bit/s
// the motor sets both ends.
#include <gtest/gtest.h>

#include "components/laser/laser_diagnostics.hpp"
#include "core/scip/angle_model.hpp"

namespace pasillo {
namespace {

TEST(LaserExpectedRate, LineBoundAtTheThesisRateMotorBoundAtHighRates) {
  const core::scip::SessionConfig session;  // MS 44..725, no clustering
  double lo = 0.0, hi = 0.0;
  ASSERT_TRUE(laser::expected_scan_rate(session, 115200, core::scip::kUrg04lxModel, &lo, &hi));
  EXPECT_NEAR(lo, 8.03, 0.01);
  EXPECT_NEAR(hi, 10.0, 1e-9);
  ASSERT_TRUE(laser::expected_scan_rate(session, 750000, core::scip::kUrg04lxModel, &lo, &hi));
  EXPECT_NEAR(lo, 10.0, 1e-9);
  EXPECT_NEAR(hi, 10.0, 1e-9);
  EXPECT_FALSE(laser::expected_scan_rate(session, 0, core::scip::kUrg04lxModel, &lo, &hi));
}

}  // namespace
}  // namespace pasillo
