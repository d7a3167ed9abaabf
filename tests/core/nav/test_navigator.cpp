// Navigator facade on hand-built URG-04LX scenes: corridors at several
// angles, avoidance, dead end, yaw clamp and rate limit, method switching.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/nav/navigator.hpp"
#include "tests/support/scene.hpp"

namespace pasillo {
namespace {

using core::Method;
using core::NavigatorConfig;
using core::NavResult;
using core::Situation;
using core::Status;

struct Nav {
  std::unique_ptr<core::NavigatorWorkspace> ws = std::make_unique<core::NavigatorWorkspace>();
  std::unique_ptr<NavResult> out = std::make_unique<NavResult>();
  std::unique_ptr<core::Navigator> nav;

  explicit Nav(Method m, NavigatorConfig c = NavigatorConfig{}) {
    c.method = m;
    c.yaw.max_rate_rad_s = 0.0f;  // unlimited unless a test sets it
    nav = std::make_unique<core::Navigator>(c, *ws);
  }
  const NavResult& step(const std::vector<float>& r, float dt = 0.1f) {
    EXPECT_EQ(nav->step(test::urg_view(r), dt, out.get()), Status::kOk);
    return *out;
  }
};

const Method kAll[] = {Method::kAxis, Method::kPotential, Method::kNd};

// With R = 1 m the walls of a 2.4 m corridor are outside R: free flight on the axis.
TEST(Navigator, StraightCorridorAtSeveralAnglesFollowsTheAxis) {
  NavigatorConfig c;
  c.safety_radius_m = 1.0f;
  for (Method m : kAll) {
    for (double yaw : {-0.3, -0.1, 0.0, 0.15, 0.3}) {
      Nav nav(m, c);
      const NavResult& out = nav.step(test::corridor(2.4).scan(0.0, 0.0, yaw));
      EXPECT_EQ(out.situation, Situation::kFree) << core::method_name(m) << " " << yaw;
      EXPECT_FALSE(out.obstacle_in_safety_radius);
      EXPECT_NEAR(out.yaw_rad, -yaw, 0.04) << core::method_name(m) << " " << yaw;
      EXPECT_TRUE(out.axis.valid);
    }
  }
}

// A wall across the way: the axis lies across the robot (|axis| > 1 rad,
// ambiguous by pi), so ND's goal is the heading; along a corridor it is the axis.
TEST(Navigator, NdGoalIsTheHeadingWhenTheAxisLiesAcross) {
  test::Scene across;
  across.wall(1.2, -4.0, 1.2, 4.0);
  NavigatorConfig c;
  c.safety_radius_m = 2.5f;  // deploy/config/navigator.yaml
  Nav nav(Method::kNd, c);
  const NavResult& a = nav.step(across.scan());
  ASSERT_TRUE(a.axis.valid);
  EXPECT_GT(std::fabs(a.axis.angle_rad), core::kNdAxisGoalLimitRad);
  EXPECT_TRUE(a.obstacle_in_safety_radius);
  EXPECT_EQ(a.nd.goal_rad, 0.0f);
  Nav along(Method::kNd, c);
  const NavResult& b = along.step(test::corridor(2.0).scan(0.0, 0.0, 0.3));
  ASSERT_TRUE(b.axis.valid);
  EXPECT_LT(std::fabs(b.axis.angle_rad), core::kNdAxisGoalLimitRad);
  EXPECT_EQ(b.nd.goal_rad, b.axis.angle_rad);
  EXPECT_NEAR(b.nd.goal_rad, -0.3, 0.05);
}

TEST(Navigator, NarrowCorridorWithWallsInsideTheRadiusStillGoesStraight) {
  for (Method m : {Method::kPotential, Method::kNd}) {
    Nav nav(m);
    const NavResult& out = nav.step(test::corridor(1.6).scan(0.0, 0.0, 0.1));
    EXPECT_TRUE(out.obstacle_in_safety_radius);
    EXPECT_TRUE(out.situation == Situation::kGap || out.situation == Situation::kAvoiding)
        << core::situation_name(out.situation);
    EXPECT_NEAR(out.yaw_rad, -0.1, 0.1) << core::method_name(m);
  }
}

TEST(Navigator, ObstacleAheadIsAvoidedByNdAndPotential) {
  test::Scene scene;
  scene.wall(-5, -1.1, 5, -1.1).wall(-5, 1.5, 5, 1.5).circle(0.9, 0.0, 0.15);
  const std::vector<float> r = scene.scan();
  NavigatorConfig deployed;
  deployed.safety_radius_m = 2.5f;  // deploy/config/navigator.yaml: both walls inside R
  Nav nd(Method::kNd, deployed);
  const NavResult& a = nd.step(r);
  EXPECT_EQ(a.situation, Situation::kGap);
  EXPECT_GT(a.yaw_rad, 0.1f);  // wider side: left
  Nav pot(Method::kPotential);
  const NavResult& b = pot.step(r);
  EXPECT_TRUE(b.situation == Situation::kAvoiding || b.situation == Situation::kLocalMinimum);
  EXPECT_TRUE(std::isfinite(b.yaw_rad));
  Nav axis(Method::kAxis);
  EXPECT_EQ(axis.step(r).situation, Situation::kFree);  // the baseline ignores obstacles
  EXPECT_TRUE(axis.out->obstacle_in_safety_radius);
}

TEST(Navigator, DeadEndHoldsWithoutTurningIntoAWall) {
  test::Scene scene = test::corridor(1.4, -5.0, 0.9);
  scene.wall(0.9, -0.7, 0.9, 0.7);
  Nav nav(Method::kNd);
  nav.step(test::corridor(3.0).scan(0.0, 0.0, -0.3));  // some previous set-point
  const NavResult& out = nav.step(scene.scan());
  EXPECT_EQ(out.situation, Situation::kBlocked);
  EXPECT_EQ(out.yaw_rad, 0.0f);
}

TEST(Navigator, SymmetricPlateIsALocalMinimumForThePotentialField) {
  test::Scene scene = test::corridor(2.0);
  scene.wall(1.0, -0.5, 1.0, 0.5);
  NavigatorConfig c;
  c.safety_radius_m = 1.2f;
  Nav nav(Method::kPotential, c);
  const NavResult& out = nav.step(scene.scan());
  EXPECT_EQ(out.situation, Situation::kLocalMinimum);
  EXPECT_EQ(out.yaw_rad, 0.0f);
  EXPECT_TRUE(out.potential.local_minimum);
  // The viewer can evaluate the field of that step on a grid.
  core::PotentialGridSpec spec;
  std::vector<float> u(spec.cells());
  EXPECT_EQ(nav.nav->potential_field().evaluate_grid(spec, u.data(), nullptr, nullptr, u.size()),
            Status::kOk);
}

TEST(Navigator, ClampAndRateLimit) {
  NavigatorConfig c;
  c.method = Method::kAxis;
  c.yaw.max_yaw_rad = 0.2f;
  c.yaw.max_rate_rad_s = 1.0f;
  auto ws = std::make_unique<core::NavigatorWorkspace>();
  core::Navigator nav(c, *ws);
  auto out = std::make_unique<NavResult>();
  const std::vector<float> r = test::corridor(2.4).scan(0.0, 0.0, -0.6);  // axis at +0.6
  ASSERT_EQ(nav.step(test::urg_view(r), 0.05f, out.get()), Status::kOk);
  EXPECT_NEAR(out->yaw_rad, 0.05, 1e-5);  // rate: 1 rad/s * 0.05 s
  EXPECT_NEAR(out->target_yaw_rad, 0.6, 0.1);
  for (int k = 0; k < 10; ++k)
    ASSERT_EQ(nav.step(test::urg_view(r), 0.05f, out.get()), Status::kOk);
  EXPECT_NEAR(out->yaw_rad, 0.2, 1e-5);  // clamp
  nav.reset();
  ASSERT_EQ(nav.step(test::urg_view(r), 0.05f, out.get()), Status::kOk);
  EXPECT_NEAR(out->yaw_rad, 0.05, 1e-5);
}

TEST(Navigator, NoValidDataAndBadArguments) {
  Nav nav(Method::kNd);
  std::vector<float> empty(682, std::numeric_limits<float>::infinity());
  const NavResult& out = nav.step(empty);
  EXPECT_EQ(out.situation, Situation::kNoValidData);
  EXPECT_EQ(out.yaw_rad, 0.0f);
  const std::vector<float> r = test::corridor(2.0).scan();
  EXPECT_EQ(nav.nav->step(test::urg_view(r), 0.0f, nav.out.get()), Status::kInvalidArgument);
  EXPECT_EQ(nav.nav->step(test::urg_view(r), NAN, nav.out.get()), Status::kInvalidArgument);
  EXPECT_EQ(nav.nav->step(test::urg_view(r), 0.1f, nullptr), Status::kInvalidArgument);
  NavigatorConfig bad;
  bad.safety_radius_m = -1.0f;
  auto ws = std::make_unique<core::NavigatorWorkspace>();
  core::Navigator broken(bad, *ws);
  EXPECT_EQ(broken.step(test::urg_view(r), 0.1f, nav.out.get()), Status::kInvalidArgument);
}

TEST(Navigator, MethodNamesParseAndSwitch) {
  for (Method m : kAll) {
    Method parsed = Method::kAxis;
    EXPECT_TRUE(core::parse_method(core::method_name(m), &parsed));
    EXPECT_EQ(parsed, m);
  }
  Method m = Method::kNd;
  EXPECT_FALSE(core::parse_method("ND", &m));
  EXPECT_FALSE(core::parse_method("nd ", &m));
  EXPECT_FALSE(core::parse_method("", &m));
  EXPECT_FALSE(core::parse_method(nullptr, &m));
  EXPECT_EQ(m, Method::kNd);
  EXPECT_STREQ(core::situation_name(Situation::kFree), "free");
  EXPECT_STREQ(core::situation_name(Situation::kAvoiding), "avoiding");
  EXPECT_STREQ(core::situation_name(Situation::kGap), "gap");
  EXPECT_STREQ(core::situation_name(Situation::kBlocked), "blocked");
  EXPECT_STREQ(core::situation_name(Situation::kLocalMinimum), "local_minimum");
  EXPECT_STREQ(core::situation_name(Situation::kNoValidData), "no_valid_data");

  Nav nav(Method::kAxis);
  EXPECT_EQ(nav.nav->set_method(Method::kNd), Status::kOk);
  EXPECT_EQ(nav.nav->method(), Method::kNd);
  EXPECT_EQ(nav.nav->set_method(static_cast<Method>(9)), Status::kInvalidArgument);
  test::Scene scene = test::corridor(1.4, -5.0, 0.9);
  scene.wall(0.9, -0.7, 0.9, 0.7);
  EXPECT_EQ(nav.step(scene.scan()).situation, Situation::kBlocked);
  EXPECT_EQ(nav.out->method, Method::kNd);
}

// Live tuning (pasillo param set): a new configuration counts from the next step, the
// set-point goes on from the last one (rate limit), and an invalid one changes nothing.
TEST(Navigator, SetConfigTakesEffectOnTheNextStepKeepingTheSetPoint) {
  NavigatorConfig c;
  c.safety_radius_m = 1.0f;
  Nav nav(Method::kNd, c);
  const std::vector<float> corridor = test::corridor(2.4).scan(0.0, 0.0, 0.3);
  EXPECT_FALSE(nav.step(corridor).obstacle_in_safety_radius);
  NavigatorConfig wider = nav.nav->config();
  wider.safety_radius_m = 2.5f;
  wider.yaw.max_rate_rad_s = 1.0f;
  ASSERT_EQ(nav.nav->set_config(wider), Status::kOk);
  EXPECT_FLOAT_EQ(nav.nav->config().safety_radius_m, 2.5f);
  EXPECT_TRUE(nav.step(corridor).obstacle_in_safety_radius);
  // Rate limited from where it was: one step moves at most 0.1 rad (1 rad/s over 0.1 s).
  const float before = nav.out->yaw_rad;
  NavigatorConfig margin = nav.nav->config();
  margin.nd.margin_m = 0.2f;
  ASSERT_EQ(nav.nav->set_config(margin), Status::kOk);
  nav.step(test::corridor(2.4).scan(0.0, 0.0, -0.3));
  EXPECT_LE(std::fabs(nav.out->yaw_rad - before), 0.1f + 1e-5f);
  // Refused whole: the combination validate() rejects.
  NavigatorConfig bad = nav.nav->config();
  bad.nd.vehicle_diameter_m = 5.0f;
  bad.nd.margin_m = 2.0f;
  EXPECT_EQ(nav.nav->set_config(bad), Status::kInvalidArgument);
  EXPECT_FLOAT_EQ(nav.nav->config().nd.margin_m, 0.2f);
}

}  // namespace
}  // namespace pasillo
