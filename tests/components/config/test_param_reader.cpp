// The table-driven YAML reader: good files read every kind of value; every kind
// of bad value is one line naming file:line and the full key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "components/common/config/config.hpp"
#include "components/common/config/param_reader.hpp"

namespace pasillo {
namespace {

std::string write_yaml(const std::string& text) {
  static int n = 0;
  const std::string path = ::testing::TempDir() + "params-" + std::to_string(getpid()) + "-" +
                           std::to_string(n++) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string nav_error(const std::string& text, std::string* path_out = nullptr) {
  const std::string path = write_yaml(text);
  if (path_out != nullptr) *path_out = path;
  std::string message;
  try {
    config::load_navigator_config(path);
  } catch (const config::ConfigError& e) {
    message = e.what();
  }
  std::remove(path.c_str());
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  return message;
}

TEST(ParamReader, ReadsEveryKindOfValue) {
  const std::string path = write_yaml(
      "method: potential\nsafety_radius_m: 3\naxis:\n  origin: centroid\n  min_points: 0x14\n"
      "  density_weighting: false\npotential:\n  normalisation: none\nnd:\n"
      "  security_distance_m: 0\n  hysteresis_margin_rad: 0.2\n");
  const core::NavigatorConfig c = config::load_navigator_config(path);
  std::remove(path.c_str());
  EXPECT_EQ(c.method, core::Method::kPotential);
  EXPECT_FLOAT_EQ(c.safety_radius_m, 3.0f);
  EXPECT_EQ(c.axis.origin, core::AxisOrigin::kCentroid);
  EXPECT_EQ(c.axis.min_points, 20u);
  EXPECT_FALSE(c.axis.density_weighting);
  EXPECT_EQ(c.potential.normalisation, core::DensityNormalisation::kNone);
  EXPECT_FLOAT_EQ(c.nd.security_distance_m, 0.0f);
  EXPECT_FLOAT_EQ(c.nd.hysteresis_margin_rad, 0.2f);
  // Absent keys keep the defaults.
  EXPECT_FLOAT_EQ(c.nd.margin_m, core::NdConfig{}.margin_m);
}

TEST(ParamReader, EveryBadValueIsOneLineWithFileLineAndKey) {
  std::string path;
  std::string e = nav_error("nd:\n  margin_m: 0.1\n  nope: 1\n", &path);
  EXPECT_EQ(e, path + ":3: key 'nd.nope': unknown key");
  e = nav_error("safety_radius_m: far\n", &path);
  EXPECT_EQ(e,
            path + ":1: key 'safety_radius_m': expected a number, must be in (0, 20] m, got 'far'");
  e = nav_error("method: nd\nsafety_radius_m: 30\n", &path);
  EXPECT_EQ(e, path + ":2: key 'safety_radius_m': must be in (0, 20] m, got '30'");
  e = nav_error("safety_radius_m: .nan\n", &path);
  EXPECT_EQ(e, path +
                   ":1: key 'safety_radius_m': expected a number, must be in (0, 20] m, "
                   "got '.nan'");  // as `pasillo param set` says it (one parser)
  e = nav_error("axis:\n  min_points: 2.5\n", &path);
  EXPECT_EQ(e, path +
                   ":2: key 'axis.min_points': expected an integer, must be in 2..65535 points, "
                   "got '2.5'");
  e = nav_error("axis:\n  min_points: -3\n", &path);
  EXPECT_NE(e.find(":2: key 'axis.min_points': expected an integer"), std::string::npos) << e;
  e = nav_error("axis:\n  min_points: 70000\n", &path);
  EXPECT_NE(e.find(":2: key 'axis.min_points': expected an integer"), std::string::npos) << e;
  e = nav_error("axis:\n  min_points: 1\n", &path);
  EXPECT_EQ(e, path + ":2: key 'axis.min_points': must be in 2..65535 points, got '1'");
  e = nav_error("method: fly\n", &path);
  EXPECT_EQ(e, path + ":1: key 'method': must be one of axis, potential, nd, got 'fly'");
  e = nav_error("axis:\n  density_weighting: maybe\n", &path);
  EXPECT_EQ(e, path + ":2: key 'axis.density_weighting': expected true or false, got 'maybe'");
  e = nav_error("nd: 3\n", &path);
  EXPECT_EQ(e, path + ":1: key 'nd': expected a mapping of keys to values");
  e = nav_error("safety_radius_m: [1, 2]\n", &path);
  EXPECT_EQ(e, path + ":1: key 'safety_radius_m': expected a single value");
  e = nav_error("potential:\n  descent_steps: 65\n", &path);
  EXPECT_EQ(e, path + ":2: key 'potential.descent_steps': must be in 0..64 steps, got '65'");
  // Cross-field rules after the whole file: the key's own line.
  e = nav_error("method: nd\nsafety_radius_m: 0.3\n", &path);
  EXPECT_EQ(e, path +
                   ":2: key 'safety_radius_m': must exceed half of nd.vehicle_diameter_m + "
                   "nd.margin_m");
  e = nav_error("potential:\n  descent_step_m: 0.5\n", &path);
  EXPECT_EQ(e, path + ": key 'potential.goal_tolerance_m': must be >= descent_step_m");
  e = nav_error("nd: [1, 2\n", &path);
  EXPECT_NE(e.find(path + ":2: not valid YAML"), std::string::npos) << e;
}

TEST(ParamReader, LaserFileTextAndChoices) {
  std::string path = write_yaml("session:\n  baud: 57600\n  cluster: 3\nframe_id: urg\n");
  const config::LaserSettings s = config::load_laser_config(path);
  std::remove(path.c_str());
  EXPECT_EQ(s.session.baud, 57600u);
  EXPECT_EQ(s.session.cluster, 3u);
  EXPECT_EQ(s.frame_id, "urg");
  path = write_yaml("session:\n  baud: 9600\n");
  std::string e;
  try {
    config::load_laser_config(path);
  } catch (const config::ConfigError& ex) {
    e = ex.what();
  }
  std::remove(path.c_str());
  EXPECT_EQ(e, path +
                   ":2: key 'session.baud': must be one of 19200, 38400, 57600, 115200, 230400, "
                   "250000, 500000, 750000, got '9600'");
}

}  // namespace
}  // namespace pasillo
