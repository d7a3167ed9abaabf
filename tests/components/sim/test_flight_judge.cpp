// FlightJudge: the closed loop's rules (sim/closed_loop.cpp) on the scenario
// files: collision below the footprint radius, goal inside a goal region,
// timeout at the limit (the scenario's or an override), progress 0..1, and a
// dead end judged on the navigator's first blocked report (where and how still).
#include <gtest/gtest.h>

#include <string>

#include "components/sim/flight_judge.hpp"
#include "core/nav/navigator.hpp"
#include "sim/scenario.hpp"
#include "sim/vehicle.hpp"

namespace pasillo {
namespace simproc {
namespace {

const uint8_t kBlocked = static_cast<uint8_t>(core::Situation::kBlocked);
const uint8_t kGap = static_cast<uint8_t>(core::Situation::kGap);
// The navigator's vehicle (0.35 m with the default 0.7 m diameter).
const double kRadius = sim::footprint_radius_m(core::NavigatorConfig());

sim::Scenario load(const std::string& family, uint64_t seed) {
  return sim::ScenarioFamily::load(std::string(PASILLO_SIM_SCENARIO_DIR) + "/" + family + ".yaml")
      .instantiate(seed);
}

double half_width(const sim::Scenario& s) {
  return s.parameters.at("width_m") / 2.0;
}

TEST(FlightJudge, GoalAfterProgressAlongTheGallery) {
  const sim::Scenario s = load("gallery", 3);
  FlightJudge judge(s, -1.0, kRadius);
  EXPECT_DOUBLE_EQ(judge.time_limit_s(), s.success.time_limit_s);
  const double length = s.parameters.at("length_m");
  EXPECT_FALSE(judge.observe({0.0, 0.0}, 0.0).finished);
  EXPECT_NEAR(judge.status().progress, 0.0, 0.05);
  EXPECT_FALSE(judge.observe({length / 2.0, 0.0}, 10.0).finished);
  EXPECT_GT(judge.status().progress, 0.4);
  EXPECT_LT(judge.status().progress, 0.6);
  EXPECT_NEAR(judge.status().clearance_m, half_width(s), 1e-9);
  const FlightStatus& end = judge.observe({length - 0.5, 0.3}, 20.0);
  EXPECT_TRUE(end.finished);
  EXPECT_TRUE(end.success);
  EXPECT_TRUE(end.goal_reached);
  EXPECT_EQ(end.outcome, "goal");
  EXPECT_DOUBLE_EQ(end.progress, 1.0);
  EXPECT_NEAR(end.min_clearance_m, half_width(s) - 0.3, 1e-9);
  // Nothing changes once finished.
  EXPECT_EQ(judge.observe({0.0, half_width(s)}, 21.0).outcome, "goal");
}

TEST(FlightJudge, CollisionBelowTheFootprintRadius) {
  const sim::Scenario s = load("gallery", 3);
  FlightJudge judge(s, -1.0, kRadius);
  const double edge = half_width(s) - kRadius;  // clearance exactly the radius
  EXPECT_FALSE(judge.observe({2.0, edge}, 1.0).finished);
  const FlightStatus& hit = judge.observe({2.1, edge + 0.01}, 1.1);
  EXPECT_TRUE(hit.finished);
  EXPECT_TRUE(hit.collision);
  EXPECT_FALSE(hit.success);
  EXPECT_EQ(hit.outcome, "collision");
  EXPECT_NEAR(hit.min_clearance_m, kRadius - 0.01, 1e-9);
}

TEST(FlightJudge, TimeoutAtTheLimitOrTheOverride) {
  const sim::Scenario s = load("gallery", 3);
  FlightJudge judge(s, 5.0, kRadius);
  EXPECT_FALSE(judge.observe({1.0, 0.0}, 4.99).finished);
  const FlightStatus& t = judge.observe({1.0, 0.0}, 5.0);
  EXPECT_TRUE(t.timeout);
  EXPECT_FALSE(t.success);
  EXPECT_EQ(t.outcome, "timeout");
  FlightJudge no_link(s, -1.0, kRadius);
  no_link.fail("no_setpoint");
  EXPECT_TRUE(no_link.status().finished);
  EXPECT_FALSE(no_link.status().success);
  EXPECT_EQ(no_link.status().outcome, "no_setpoint");
}

TEST(FlightJudge, DeadEndEndsAtTheFirstBlockedReport) {
  const sim::Scenario s = load("dead_end", 5);
  const double length = s.parameters.at("length_m");
  {
    FlightJudge judge(s, -1.0, kRadius);
    judge.observe({length - 1.5, 0.0}, 10.0);
    EXPECT_FALSE(judge.on_navigation(kGap, 0.0, {length - 1.5, 0.0}).finished);
    const FlightStatus& b = judge.on_navigation(kBlocked, 0.01, {length - 1.5, 0.0});
    EXPECT_TRUE(b.finished);
    EXPECT_TRUE(b.success);
    EXPECT_TRUE(b.blocked_reported);
    EXPECT_EQ(b.outcome, "blocked");
  }
  {
    FlightJudge judge(s, -1.0, kRadius);
    EXPECT_EQ(judge.on_navigation(kBlocked, 0.3, {length - 1.5, 0.0}).outcome, "turned_blocked");
    EXPECT_FALSE(judge.status().success);
  }
  {
    FlightJudge judge(s, -1.0, kRadius);
    EXPECT_EQ(judge.on_navigation(kBlocked, 0.0, {1.0, 0.0}).outcome, "blocked_early");
    EXPECT_FALSE(judge.status().success);
  }
  // In a goal scenario a blocked report is only counted.
  const sim::Scenario g = load("gallery", 3);
  FlightJudge judge(g, -1.0, kRadius);
  EXPECT_FALSE(judge.on_navigation(kBlocked, 0.0, {1.0, 0.0}).finished);
  EXPECT_TRUE(judge.status().blocked_reported);
}

}  // namespace
}  // namespace simproc
}  // namespace pasillo
