// Scenario files: every shipped family loads and yields sane, reproducible
// variants; expressions; bad files give one line naming file, line and key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "sim/expression.hpp"
#include "sim/scenario.hpp"
#include "sim/sim_params.hpp"
#include "sim/vehicle.hpp"

namespace pasillo {
namespace sim {
namespace {

// The navigator's vehicle footprint [m].
const double kRadius = footprint_radius_m(core::NavigatorConfig());

const char* const kFamilies[] = {"gallery", "gap",      "two_obstacles", "door",    "t_junction",
                                 "cross",   "l_corner", "pipe",          "dead_end"};

std::string family_path(const std::string& name) {
  return std::string(PASILLO_SIM_SCENARIO_DIR) + "/" + name + ".yaml";
}

class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    char name[] = "/tmp/pasillo_sim_test_XXXXXX";
    const int fd = mkstemp(name);
    close(fd);
    path_ = name;
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string load_error(const std::string& text, std::string* path = nullptr) {
  TempFile f(text);
  if (path != nullptr) *path = f.path();
  try {
    ScenarioFamily::load(f.path());
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal =
    "family: t\n"
    "parameters:\n"
    "  w: [2, 3]\n"
    "walls:\n"
    "  - segment: [0, \"-w/2\", 10, \"-w/2\"]\n"
    "start: {x_m: 1, y_m: 0}\n"
    "goal: [[8, -1, 9, 1]]\n"
    "success: {kind: reach_goal, time_limit_s: 30}\n";

TEST(Expression, Arithmetic) {
  const Variables v{{"w", 2.5}, {"l", 10.0}};
  double x = 0;
  std::string err;
  ASSERT_TRUE(evaluate_expression("-w / 2", v, &x, &err));
  EXPECT_DOUBLE_EQ(x, -1.25);
  ASSERT_TRUE(evaluate_expression("(l - 1) * 2 + max(w, 3) - abs(-1) + min(1, 2)", v, &x, &err));
  EXPECT_DOUBLE_EQ(x, 18.0 + 3.0 - 1.0 + 1.0);
  EXPECT_FALSE(evaluate_expression("q + 1", v, &x, &err));
  EXPECT_NE(err.find("unknown parameter 'q'"), std::string::npos);
  EXPECT_FALSE(evaluate_expression("1 / 0", v, &x, &err));
  EXPECT_FALSE(evaluate_expression("(1 + 2", v, &x, &err));
  EXPECT_FALSE(evaluate_expression("sqrt(4)", v, &x, &err));
  EXPECT_FALSE(evaluate_expression("2 3", v, &x, &err));
}

TEST(Scenario, EveryFamilyLoadsWithSaneVariants) {
  for (const char* name : kFamilies) {
    const ScenarioFamily family = ScenarioFamily::load(family_path(name));
    EXPECT_EQ(family.name(), name);
    for (uint64_t seed = 1; seed <= 30; ++seed) {
      const Scenario s = family.instantiate(seed);
      const Vec2 start{s.start.x, s.start.y};
      EXPECT_GT(s.world.clearance(start), kRadius + 0.1) << name << " seed " << seed;
      EXPECT_FALSE(s.world.segments().empty());
      if (s.success.kind == SuccessKind::kReachGoal) {
        ASSERT_FALSE(s.success.goal.empty());
        const Box& g = s.success.goal[0];
        const Vec2 centre{0.5 * (g.x_min + g.x_max), 0.5 * (g.y_min + g.y_max)};
        EXPECT_GT(s.world.clearance(centre), kRadius) << name << " seed " << seed;
      } else {
        EXPECT_FALSE(s.success.blocked_region.empty());
      }
    }
  }
}

TEST(Scenario, SameSeedSameWorldOtherSeedOtherWorld) {
  const ScenarioFamily family = ScenarioFamily::load(family_path("gap"));
  const Scenario a = family.instantiate(5), b = family.instantiate(5), c = family.instantiate(6);
  EXPECT_EQ(a.parameters, b.parameters);
  ASSERT_EQ(a.world.segments().size(), b.world.segments().size());
  for (size_t i = 0; i < a.world.segments().size(); ++i) {
    EXPECT_EQ(a.world.segments()[i].a.x, b.world.segments()[i].a.x);
    EXPECT_EQ(a.world.segments()[i].b.y, b.world.segments()[i].b.y);
  }
  EXPECT_NE(a.parameters, c.parameters);
}

TEST(Scenario, ConcreteFileAndExpressions) {
  TempFile f(kMinimal);
  const Scenario s = ScenarioFamily::load(f.path()).instantiate(3);
  ASSERT_EQ(s.world.segments().size(), 1u);
  const double w = s.parameters.at("w");
  EXPECT_GE(w, 2.0);
  EXPECT_LT(w, 3.0);
  EXPECT_DOUBLE_EQ(s.world.segments()[0].a.y, -w / 2);
  EXPECT_EQ(s.start.yaw, 0.0);
  EXPECT_EQ(s.success.time_limit_s, 30.0);
  EXPECT_TRUE(s.centre_lines.empty());
  EXPECT_TRUE(std::isnan(s.centre_offset({0, 0})));
}

TEST(Scenario, CorridorShapeBuildsMitredWallsAndTheCentreLine) {
  TempFile f(
      "family: c\nwalls:\n  - corridor: {centre: [[0, 0], [10, 0], [10, 10]], width_m: 2}\n"
      "start: {x_m: 1, y_m: 0}\ngoal: [[9, 8, 11, 9]]\n"
      "success: {kind: reach_goal, time_limit_s: 60}\n");
  const Scenario s = ScenarioFamily::load(f.path()).instantiate(1);
  ASSERT_EQ(s.world.segments().size(), 4u);
  ASSERT_EQ(s.centre_lines.size(), 1u);
  // The outer (right) wall's corner is mitred at (11, -1), the inner one at (9, 1).
  EXPECT_NEAR(s.world.clearance({5, 0}), 1.0, 1e-9);
  EXPECT_NEAR(s.world.cast({5, 0}, -M_PI / 2), 1.0, 1e-9);
  EXPECT_NEAR(s.world.cast({10, 0}, 0.0), 1.0, 1e-9);
  EXPECT_NEAR(s.centre_offset({10, 5}), 0.0, 1e-12);
}

// The vehicle: and sensor: sections are read through kSimModelParams: every key of the
// tables is accepted with its exact value (expressions too), others are rejected, and an
// out-of-range value names file, line and key with the table's range.
TEST(Scenario, ModelSectionsReadThroughTheirTables) {
  // Every key of the tables, each at an end of its range: accepted, stored exactly.
  std::string text = kMinimal;
  std::vector<std::pair<std::string, double>> written;  // key path, value
  for (size_t g = 0; g < kSimModelParams.count; ++g) {
    const core::ParamEntry& group = kSimModelParams.entries[g];
    text += std::string(group.key) + ":\n";
    for (size_t i = 0; i < group.group->count; ++i) {
      const core::ParamEntry& entry = group.group->entries[i];
      const float end =
          entry.range.lo_kind == core::Bound::kClosed ? entry.range.lo : entry.range.hi;
      char value[32];
      core::format_real(end, value, sizeof value);
      text += std::string("  ") + entry.key + ": " + value + "\n";
      written.emplace_back(std::string(group.key) + "." + entry.key, std::stod(value));
    }
  }
  {
    TempFile all(text);
    const Scenario sc = ScenarioFamily::load(all.path()).instantiate(1);
    const SimModelConfig m{sc.vehicle, sc.sensor};
    for (const auto& w : written) {
      core::ParamValue v;
      ASSERT_EQ(core::param_get(kSimModelParams, &m, w.first.c_str(), &v), core::Status::kOk);
      EXPECT_EQ(v.real, w.second) << w.first;
    }
  }

  TempFile f(std::string(kMinimal) +
             "vehicle:\n  speed_m_s: \"w / 4\"\n  drift_sigma_m_s: 0.05\n  neutral_us: 1520\n"
             "sensor:\n  spurious_rate: 0.002\n  error_rate: 0.003\n  near_limit_m: 1.5\n");
  const ScenarioFamily family = ScenarioFamily::load(f.path());
  for (uint64_t seed : {1u, 2u, 3u}) {
    const Scenario sc = family.instantiate(seed);
    EXPECT_EQ(sc.vehicle.speed_m_s, sc.parameters.at("w") / 4);  // the expression, exactly
    EXPECT_EQ(sc.vehicle.drift_sigma_m_s, 0.05);
    EXPECT_EQ(sc.vehicle.neutral_us, 1520.0);
    EXPECT_EQ(sc.vehicle.yaw_lag_s, VehicleConfig().yaw_lag_s);  // absent: the default
    EXPECT_EQ(sc.sensor.spurious_rate, 0.002);
    EXPECT_EQ(sc.sensor.error_rate, 0.003);
    EXPECT_EQ(sc.sensor.near_limit_m, 1.5);
    EXPECT_EQ(sc.sensor.sigma_near_m, UrgSensorConfig().sigma_near_m);
  }

  std::string path;
  std::string e = load_error(std::string(kMinimal) + "vehicle:\n  speed: 1\n", &path);
  EXPECT_EQ(e, path + ":10: key 'vehicle.speed': unknown key");
  e = load_error(std::string(kMinimal) + "sensor:\n  error_rate: 0.1\n  start_step: 0\n", &path);
  EXPECT_EQ(e, path + ":11: key 'sensor.start_step': unknown key");
  e = load_error(std::string(kMinimal) + "sensor:\n  error_rate: 1.5\n", &path);
  EXPECT_EQ(e, path + ":10: key 'sensor.error_rate': must be in [0, 1], got '1.5'");
  e = load_error(std::string(kMinimal) + "vehicle:\n  max_yaw_rate_rad_s: \"w * 10\"\n", &path);
  EXPECT_EQ(e, path +
                   ":10: key 'vehicle.max_yaw_rate_rad_s': must be in [0.01, 20] rad/s, got "
                   "'w * 10'");
  e = load_error(std::string(kMinimal) + "vehicle:\n  drift_tau_s: q\n", &path);
  EXPECT_EQ(e, path + ":10: key 'vehicle.drift_tau_s': 'q': unknown parameter 'q'");
  e = load_error(std::string(kMinimal) + "vehicle: 3\n", &path);
  EXPECT_EQ(e, path + ":9: key 'vehicle': expected a mapping");
}

TEST(Scenario, BadFilesNameFileLineAndKey) {
  std::string path;
  std::string e = load_error(std::string(kMinimal) + "colour: red\n", &path);
  EXPECT_EQ(e, path + ":9: key 'colour': unknown key");

  e = load_error(
      "family: t\nwalls:\n  - segment: [0, 0, \"len\", 0]\nstart: {x_m: 1, y_m: 0}\n"
      "goal: [[8, -1, 9, 1]]\nsuccess: {kind: reach_goal, time_limit_s: 30}\n",
      &path);
  EXPECT_EQ(e, path + ":3: key 'walls[0].segment[2]': 'len': unknown parameter 'len'");

  e = load_error(
      "family: t\nobstacles:\n  - box: [2, 1, 1, 2]\nstart: {x_m: 0, y_m: 0}\n"
      "goal: [[8, -1, 9, 1]]\nsuccess: {kind: reach_goal, time_limit_s: 30}\n",
      &path);
  EXPECT_NE(e.find(path + ":3: key 'obstacles[0].box': box [x_min, y_min, x_max, y_max] is empty"),
            std::string::npos)
      << e;

  e = load_error("family: t\nwalls:\n  - circle: [1, 1, 1]\n", &path);
  EXPECT_EQ(e, path + ":3: key 'walls[0].circle': unknown shape here");

  e = load_error("family: t\nwalls: [\n", &path);
  EXPECT_EQ(e.rfind(path + ":", 0), 0u);
  EXPECT_NE(e.find("not valid YAML"), std::string::npos);

  e = load_error("family: t\nwalls: []\n", &path);
  EXPECT_EQ(e, path + ":1: key 'start': expected {x_m, y_m, yaw_rad}");

  e = load_error("family: t\nstart:\n  x_m: 1\n", &path);
  EXPECT_EQ(e, path + ":3: key 'start.y_m': missing value");

  e = load_error(std::string(kMinimal) + "vehicle: {speed_m_s: -1}\n", &path);
  EXPECT_EQ(e, path + ":9: key 'vehicle.speed_m_s': must be in [0, 10] m/s, got '-1'");

  e = load_error("family: t\nparameters:\n  w: [3, 2]\nstart: {x_m: 0, y_m: 0}\n", &path);
  EXPECT_EQ(e, path + ":3: key 'parameters.w': range [lo, hi] needs lo <= hi");

  // Found by fuzz_scenario: what the file holds is quoted with its control characters
  // escaped, so the error stays one line (a key with a line break, the YAML parser's
  // message quoting a control character).
  e = load_error(std::string(kMinimal) + "\"col\\nour\": red\n", &path);
  EXPECT_EQ(e, path + ":9: key 'col\\nour': unknown key");
  e = load_error(
      "family: \"a\\\x01"
      "b\"\n",
      &path);
  EXPECT_EQ(e.rfind(path + ":1: not valid YAML: unknown escape character: \\x01", 0), 0u) << e;

  EXPECT_THROW(ScenarioFamily::load("/nonexistent/x.yaml"), ScenarioError);
  try {
    ScenarioFamily::load("/nonexistent/x.yaml");
  } catch (const ScenarioError& err) {
    EXPECT_STREQ(err.what(), "/nonexistent/x.yaml: cannot read the file");
  }
  for (const std::string& error : {e}) EXPECT_EQ(error.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace sim
}  // namespace pasillo
