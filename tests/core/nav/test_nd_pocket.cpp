// ND's pocket rule (core/nav/nd_pocket): in one closed room, a far end wall
// across the heading is a dead end (blocked), a near one is a pocket to steer
// out of, and a slit narrower than w_req seen through is no dead end.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/nav/nd.hpp"
#include "core/nav/nd_pocket.hpp"
#include "tests/support/scene.hpp"

namespace pasillo {
namespace {

constexpr float kRadius = 2.5f;

// A room 3 m wide, open behind (the URG sees +-120 deg), closed by end_x.
test::Scene room(double end_x, double slit_m = 0.0) {
  test::Scene s = test::corridor(3.0, -5.0, end_x);
  s.wall(end_x, -1.5, end_x, -0.5 * slit_m).wall(end_x, 0.5 * slit_m, end_x, 1.5);
  return s;
}

struct Pocket {
  std::unique_ptr<core::NdWorkspace> ws = std::make_unique<core::NdWorkspace>();
  std::unique_ptr<core::NdResult> out = std::make_unique<core::NdResult>();
  core::NdConfig config;
  std::vector<float> r;

  // ND at R (must be blocked), then the pocket rule.
  const core::NdResult& run(const test::Scene& scene) {
    r = scene.scan();
    const core::ScanView v = test::urg_view(r);
    EXPECT_EQ(core::nd_compute(config, v, kRadius, 0.0f, nullptr, ws.get(), out.get()),
              core::Status::kOk);
    EXPECT_TRUE(out->blocked);
    EXPECT_EQ(core::nd_pocket_retry(config, v, kRadius, 0.0f, nullptr, ws.get(), out.get()),
              core::Status::kOk);
    return *out;
  }
};

TEST(NdPocket, HorizonIsSecurityDistancePlusHalfTheRequiredWidth) {
  EXPECT_FLOAT_EQ(core::nd_pocket_horizon_m(core::NdConfig{}), 0.8f + 0.4f);
}

TEST(NdPocket, FarEndWallAcrossTheHeadingIsADeadEnd) {
  Pocket p;
  const core::NdResult& out = p.run(room(1.8));
  EXPECT_TRUE(out.blocked);
  EXPECT_FALSE(out.pocket);
}

TEST(NdPocket, NearEndWallIsAPocketToSteerOutOf) {
  Pocket p;
  const test::Scene scene = room(0.8);
  const core::NdResult& out = p.run(scene);
  ASSERT_FALSE(out.blocked);
  EXPECT_TRUE(out.pocket);
  EXPECT_GT(std::fabs(out.direction_rad), 0.5f);  // away from the end wall
  const double d = out.direction_rad;
  EXPECT_GT(scene.cast(0.0, 0.0, std::cos(d), std::sin(d)), 1.2);
}

TEST(NdPocket, SlitSeenThroughIsNoDeadEnd) {
  Pocket p;
  const core::NdResult& out = p.run(room(1.8, 0.7));
  EXPECT_FALSE(out.blocked);
  EXPECT_TRUE(out.pocket);
}

TEST(NdPocket, NoSecurityDistanceKeepsBlocked) {
  Pocket p;
  p.config.security_distance_m = 0.0f;
  EXPECT_TRUE(p.run(room(0.8)).blocked);
}

}  // namespace
}  // namespace pasillo
