// Closed loop through the batch runner: determinism, every family with a few
// seeds (ND reaches every goal and reports blocked at the dead end), the
// baselines behaving as baselines, the firmware's pulse mapping. The 200-run
// figures are in docs/SIMULATION.md (pasillo sim batch), not here.
#include <gtest/gtest.h>

#include <cmath>

#include <string>
#include <vector>

#include "components/common/config/config.hpp"
#include "sim/batch_runner.hpp"

namespace pasillo {
namespace sim {
namespace {

ScenarioFamily family(const std::string& name) {
  return ScenarioFamily::load(std::string(PASILLO_SIM_SCENARIO_DIR) + "/" + name + ".yaml");
}

// deploy/config/navigator.yaml and filter.yaml (as `pasillo sim batch`) with method m.
LoopConfig loop(core::Method m) {
  static const LoopConfig deployed = [] {
    LoopConfig c;
    const std::string dir = PASILLO_SIM_DEPLOY_CONFIG_DIR;
    c.navigator = config::load_navigator_config(dir + "/navigator.yaml");
    c.filter = config::load_filter_config(dir + "/filter.yaml");
    return c;
  }();
  LoopConfig c = deployed;
  c.navigator.method = m;
  return c;
}

std::string failures(const BatchSummary& s) {
  std::string text;
  for (size_t i = 0; i < s.failing_seeds.size(); ++i) {
    text += " seed " + std::to_string(s.failing_seeds[i]) + ": " + s.failing_outcomes[i];
  }
  return text;
}

TEST(ClosedLoop, SameSeedSameRun) {
  const ScenarioFamily f = family("two_obstacles");
  std::vector<StepRecord> a, b;
  const RunResult ra = run_closed_loop(f.instantiate(4), loop(core::Method::kNd), 4, &a);
  const RunResult rb = run_closed_loop(f.instantiate(4), loop(core::Method::kNd), 4, &b);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 50u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].pose.x, b[i].pose.x);
    EXPECT_EQ(a[i].pose.y, b[i].pose.y);
    EXPECT_EQ(a[i].yaw_cmd_rad, b[i].yaw_cmd_rad);
    EXPECT_EQ(a[i].situation, b[i].situation);
  }
  EXPECT_EQ(ra.outcome, rb.outcome);
  EXPECT_EQ(ra.min_clearance_m, rb.min_clearance_m);
  std::vector<StepRecord> c;
  run_closed_loop(f.instantiate(4), loop(core::Method::kNd), 5, &c);  // other noise seed
  EXPECT_TRUE(c.size() != a.size() || c.back().pose.x != a.back().pose.x);
}

// The issue-5 targets on a handful of seeds per family (the 200-run figures
// are in docs/SIMULATION.md): ND reaches the goal in every obstacle and
// corridor family, without a collision.
TEST(ClosedLoop, NdMeetsTheTargetInEveryFamily) {
  for (const char* name :
       {"gallery", "gap", "two_obstacles", "door", "t_junction", "cross", "l_corner", "pipe"}) {
    const BatchSummary s = run_batch(family(name), loop(core::Method::kNd), 1, 8);
    EXPECT_EQ(s.successes, 8u) << name << failures(s);
    EXPECT_EQ(s.collisions, 0u) << name;
    EXPECT_EQ(s.timeouts, 0u) << name;
    EXPECT_GT(s.mean_time_s, 10.0) << name;
  }
  for (const char* name : {"gallery", "t_junction", "cross", "l_corner", "pipe"}) {
    const BatchSummary s = run_batch(family(name), loop(core::Method::kNd), 1, 5);
    EXPECT_GE(s.rms_centering_m, 0.0) << name;  // every one of these declares a centre line
    EXPECT_LT(s.rms_centering_m, 0.4) << name;
  }
}

// Every family with every method on a few seeds: the baselines are flown and
// summarised like ND (their rates are in docs/SIMULATION.md, not asserted),
// and in every batch ND does at least as well as each baseline.
TEST(ClosedLoop, EveryFamilyWithEveryMethodIsFlownAndSummarised) {
  for (const char* name : {"gallery", "gap", "two_obstacles", "door", "t_junction", "cross",
                           "l_corner", "pipe", "dead_end"}) {
    const BatchSummary nd = run_batch(family(name), loop(core::Method::kNd), 1, 3);
    for (core::Method m : {core::Method::kAxis, core::Method::kPotential}) {
      const BatchSummary s = run_batch(family(name), loop(m), 1, 3);
      EXPECT_EQ(s.runs, 3u) << name << " " << core::method_name(m);
      EXPECT_EQ(s.method, core::method_name(m));
      EXPECT_EQ(s.successes + s.failing_seeds.size(), 3u) << name;
      EXPECT_TRUE(std::isfinite(s.min_clearance_m)) << name << " " << core::method_name(m);
      EXPECT_GT(s.simulated_s, 0.0) << name;
      EXPECT_GE(nd.successes, s.successes) << name << " " << core::method_name(m);
    }
    EXPECT_EQ(nd.successes, 3u) << name << failures(nd);
  }
}

// Issue 13, finding 7: the seeds that grazed under the simulated drift before the
// drift estimate (two_obstacles 2000 runs, door 600) fly without a collision with it,
// and with it off at least one of them still collides (the test sees the estimate).
TEST(ClosedLoop, DriftSeedsOfFinding7) {
  const struct {
    const char* family;
    std::vector<uint64_t> seeds;
  } cases[] = {{"two_obstacles", {559, 1028, 1072, 1361, 1844, 1861}},
               {"door", {165, 195, 333, 541}}};
  LoopConfig off = loop(core::Method::kNd);
  off.navigator.drift.enabled = false;
  size_t off_collisions = 0;
  for (const auto& c : cases) {
    const ScenarioFamily f = family(c.family);
    for (uint64_t seed : c.seeds) {
      const BatchSummary on = run_batch(f, loop(core::Method::kNd), seed, 1);
      EXPECT_EQ(on.collisions, 0u) << c.family << " seed " << seed << failures(on);
      off_collisions += run_batch(f, off, seed, 1).collisions;
    }
  }
  EXPECT_GT(off_collisions, 0u);
}

TEST(ClosedLoop, GalleryCentringIsTight) {
  const BatchSummary s = run_batch(family("gallery"), loop(core::Method::kNd), 1, 5);
  EXPECT_LT(s.rms_centering_m, 0.15);
}

// At the dead end ND stops turning and reports blocked: the run ends at the
// first blocked report, near the end wall, with a neutral pulse.
TEST(ClosedLoop, NdReportsTheDeadEndWithoutTurning) {
  const ScenarioFamily dead = family("dead_end");
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    std::vector<StepRecord> t;
    const RunResult r = run_closed_loop(dead.instantiate(seed), loop(core::Method::kNd), seed, &t);
    EXPECT_TRUE(r.success) << "seed " << seed << ": " << r.outcome;
    EXPECT_EQ(r.outcome, "blocked");
    EXPECT_TRUE(r.blocked_reported);
    EXPECT_FALSE(r.collision);
    ASSERT_FALSE(t.empty());
    EXPECT_EQ(t.back().situation, core::Situation::kBlocked);
    EXPECT_EQ(t.back().yaw_cmd_rad, 0.0);
    EXPECT_EQ(t.back().pulse_us, 1500.0);
  }
}

TEST(ClosedLoop, NdAvoidsObstaclesThatTheAxisBaselineHits) {
  const BatchSummary nd = run_batch(family("two_obstacles"), loop(core::Method::kNd), 1, 12);
  const BatchSummary axis = run_batch(family("two_obstacles"), loop(core::Method::kAxis), 1, 12);
  EXPECT_EQ(nd.successes, 12u) << failures(nd);
  EXPECT_GT(axis.collisions, 0u);  // the baseline ignores obstacles and hits some
  EXPECT_GT(nd.successes, axis.successes);
}

// The loop's pulse is the firmware's own mapping (firmware/app/yaw_pwm).
TEST(ClosedLoop, PulseIsTheFirmwareMapping) {
  std::vector<StepRecord> t;
  const LoopConfig config = loop(core::Method::kNd);
  run_closed_loop(family("two_obstacles").instantiate(3), config, 3, &t);
  ASSERT_GT(t.size(), 50u);
  size_t turning = 0;
  for (const StepRecord& r : t) {
    EXPECT_EQ(r.pulse_us, static_cast<double>(firmware::yaw_to_pulse_us(
                              config.pulse, static_cast<float>(r.yaw_cmd_rad))));
    if (r.pulse_us != 1500.0) ++turning;
  }
  EXPECT_GT(turning, 10u);
  // Golden values of the default channel: +500 us/rad beyond a 0.01 rad dead band.
  EXPECT_EQ(firmware::yaw_to_pulse_us(config.pulse, 0.2f), 1595u);
  EXPECT_EQ(firmware::yaw_to_pulse_us(config.pulse, -0.2f), 1405u);
  EXPECT_EQ(firmware::yaw_to_pulse_us(config.pulse, 0.005f), 1500u);
  EXPECT_EQ(firmware::yaw_to_pulse_us(config.pulse, 3.0f), 2000u);
}

TEST(ClosedLoop, BaselinesFlyTheGalleryAndHitTheDeadEnd) {
  for (core::Method m : {core::Method::kAxis, core::Method::kPotential}) {
    const BatchSummary g = run_batch(family("gallery"), loop(m), 1, 3);
    EXPECT_EQ(g.successes, 3u) << core::method_name(m) << failures(g);
    const BatchSummary d = run_batch(family("dead_end"), loop(m), 1, 3);
    EXPECT_EQ(d.successes, 0u) << core::method_name(m);
    EXPECT_EQ(d.blocked_reported, 0u);  // only ND reports blocked
    EXPECT_EQ(d.method, core::method_name(m));
  }
}

TEST(ClosedLoop, SingleScenarioUsesNoiseSeeds) {
  const Scenario s = family("gallery").instantiate(7);
  const BatchSummary b = run_scenario(s, loop(core::Method::kNd), 100, 3);
  EXPECT_EQ(b.runs, 3u);
  EXPECT_EQ(b.successes, 3u) << failures(b);
  EXPECT_GT(b.simulated_s, 3 * 20.0);
}

TEST(ClosedLoop, TrajectoryCsvHasAHeaderAndOneRowPerScan) {
  std::vector<StepRecord> t;
  run_closed_loop(family("gallery").instantiate(1), loop(core::Method::kNd), 1, &t);
  const std::string path = ::testing::TempDir() + "/sim_trajectory.csv";
  ASSERT_TRUE(write_trajectory_csv(path, t));
  FILE* f = std::fopen(path.c_str(), "r");
  ASSERT_NE(f, nullptr);
  size_t lines = 0;
  char buf[512];
  std::string first;
  while (std::fgets(buf, sizeof buf, f) != nullptr) {
    if (lines == 0) first = buf;
    ++lines;
  }
  std::fclose(f);
  std::remove(path.c_str());
  EXPECT_EQ(lines, t.size() + 1);
  EXPECT_EQ(first.rfind("t_s,x_m,y_m,yaw_rad,", 0), 0u);
  EXPECT_FALSE(write_trajectory_csv("/nonexistent/dir/x.csv", t));
}

}  // namespace
}  // namespace sim
}  // namespace pasillo
