// Unit tests of the YAML configuration loader: deploy/config files load, and a
// missing file, bad YAML, an unknown key or a bad value give one line naming
// the file and the key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "components/common/config/config.hpp"

namespace pasillo {
namespace {

// A temporary YAML file removed at the end of the test.
class TempYaml {
 public:
  explicit TempYaml(const std::string& text) {
    path_ = "/tmp/pasillo_test_config_" + std::to_string(getpid()) + "_" +
            std::to_string(counter_++) + ".yaml";
    std::ofstream(path_) << text;
  }
  ~TempYaml() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  static int counter_;
  std::string path_;
};
int TempYaml::counter_ = 0;

std::string filter_error(const std::string& text, std::string* path) {
  TempYaml file(text);
  *path = file.path();
  try {
    config::load_filter_config(file.path());
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string navigator_error(const std::string& text, std::string* path) {
  TempYaml file(text);
  *path = file.path();
  try {
    config::load_navigator_config(file.path());
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

void expect_one_line_naming(const std::string& message, const std::string& path,
                            const std::string& key) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind(path, 0), 0u) << message;
  EXPECT_NE(message.find("key '" + key + "'"), std::string::npos) << message;
}

TEST(Config, DeployFilesLoad) {
  const std::string dir = std::string(PASILLO_SOURCE_DIR) + "/deploy/config/";
  EXPECT_EQ(config::load_filter_config(dir + "filter.yaml").half_window, 2);
  const core::NavigatorConfig nav = config::load_navigator_config(dir + "navigator.yaml");
  EXPECT_EQ(nav.method, core::Method::kNd);
  EXPECT_FLOAT_EQ(nav.nd.vehicle_diameter_m, 0.7f);
  EXPECT_TRUE(nav.validate().is_ok());
}

TEST(Config, ReadsValues) {
  TempYaml filter("median:\n  half_window: 7\n");
  EXPECT_EQ(config::load_filter_config(filter.path()).half_window, 7);
  TempYaml nav(
      "method: potential\nsafety_radius_m: 1.5\naxis: {origin: centroid, density_weighting: "
      "false}\npotential: {normalisation: none, descent_steps: 20}\nnd: {margin_m: 0.2}\n");
  const core::NavigatorConfig c = config::load_navigator_config(nav.path());
  EXPECT_EQ(c.method, core::Method::kPotential);
  EXPECT_FLOAT_EQ(c.safety_radius_m, 1.5f);
  EXPECT_EQ(c.axis.origin, core::AxisOrigin::kCentroid);
  EXPECT_FALSE(c.axis.density_weighting);
  EXPECT_EQ(c.potential.normalisation, core::DensityNormalisation::kNone);
  EXPECT_EQ(c.potential.descent_steps, 20);
  EXPECT_FLOAT_EQ(c.nd.margin_m, 0.2f);
}

TEST(Config, EmptyFileKeepsDefaults) {
  TempYaml empty("");
  EXPECT_EQ(config::load_filter_config(empty.path()).half_window, 2);
}

TEST(Config, MissingFile) {
  try {
    config::load_filter_config("/nonexistent/filter.yaml");
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/filter.yaml: cannot read the file");
  }
}

TEST(Config, BadYaml) {
  std::string path;
  const std::string m = filter_error("median: [1, 2\n", &path);
  EXPECT_EQ(m.rfind(path + ":", 0), 0u) << m;
  EXPECT_NE(m.find("not valid YAML"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(Config, UnknownKeys) {
  std::string path;
  std::string m = filter_error("median:\n  half_windw: 3\n", &path);
  expect_one_line_naming(m, path, "median.half_windw");
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
  EXPECT_EQ(m.rfind(path + ":2:", 0), 0u) << m;  // line of the key

  m = filter_error("medain:\n  half_window: 3\n", &path);
  expect_one_line_naming(m, path, "medain");

  m = navigator_error("nd:\n  margin: 0.1\n", &path);
  expect_one_line_naming(m, path, "nd.margin");
}

TEST(Config, BadValues) {
  std::string path;
  std::string m = filter_error("median:\n  half_window: three\n", &path);
  expect_one_line_naming(m, path, "median.half_window");
  EXPECT_NE(m.find("expected an integer"), std::string::npos) << m;

  m = filter_error("median:\n  half_window: -1\n", &path);
  expect_one_line_naming(m, path, "median.half_window");

  m = filter_error("median:\n  half_window: [1]\n", &path);
  expect_one_line_naming(m, path, "median.half_window");

  m = filter_error("median: 3\n", &path);
  expect_one_line_naming(m, path, "median");

  m = navigator_error("method: bug\n", &path);
  expect_one_line_naming(m, path, "method");
  EXPECT_NE(m.find("must be one of axis, potential, nd"), std::string::npos) << m;

  m = navigator_error("nd:\n  margin_m: .nan\n", &path);
  expect_one_line_naming(m, path, "nd.margin_m");

  m = navigator_error("axis:\n  density_weighting: maybe\n", &path);
  expect_one_line_naming(m, path, "axis.density_weighting");
}

TEST(Config, ValidateRejectsOutOfRange) {
  std::string path;
  std::string m = filter_error("median:\n  half_window: 16\n", &path);
  expect_one_line_naming(m, path, "median.half_window");
  EXPECT_NE(m.find("must be in 0..15 readings"), std::string::npos) << m;

  m = navigator_error("safety_radius_m: 0\n", &path);
  expect_one_line_naming(m, path, "safety_radius_m");

  m = navigator_error("nd:\n  vehicle_diameter_m: 9\n", &path);
  expect_one_line_naming(m, path, "nd.vehicle_diameter_m");
}

}  // namespace
}  // namespace pasillo

namespace pasillo {
namespace {

std::string laser_error(const std::string& text) {
  TempYaml file(text);
  try {
    config::load_laser_config(file.path());
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, LaserSettings) {
  const config::LaserSettings deployed =
      config::load_laser_config(std::string(PASILLO_SOURCE_DIR) + "/deploy/config/laser.yaml");
  EXPECT_EQ(deployed.session.baud, 115200u);
  EXPECT_EQ(deployed.session.start_step, 44);
  EXPECT_EQ(deployed.session.end_step, 725);
  TempYaml file("session:\n  baud: 500000\n  three_char: true\n  cluster: 3\nframe_id: urg\n");
  const config::LaserSettings s = config::load_laser_config(file.path());
  EXPECT_EQ(s.session.baud, 500000u);
  EXPECT_TRUE(s.session.three_char);
  EXPECT_EQ(s.session.cluster, 3);
  EXPECT_EQ(s.frame_id, "urg");
  EXPECT_NE(laser_error("session:\n  baud: 12345\n").find("key 'session.baud'"), std::string::npos);
  EXPECT_NE(laser_error("session:\n  end_step: 900\n").find("key 'session.end_step'"),
            std::string::npos);
  EXPECT_NE(
      laser_error("session:\n  start_step: 500\n  end_step: 100\n").find("session.start_step"),
      std::string::npos);
  EXPECT_NE(laser_error("session:\n  bogus: 1\n").find("session.bogus"), std::string::npos);
  EXPECT_NE(laser_error("serial:\n  baud: 115200\n").find("serial"), std::string::npos);
  EXPECT_NE(laser_error("frame_id: ''\n").find("frame_id"), std::string::npos);
}

// The mount (rt/tf_static): defaults base_link and zeros, read from mount:, ranges and
// the parent-is-not-the-child rule named by key.
TEST(Config, LaserMount) {
  const config::LaserSettings defaults;
  EXPECT_EQ(defaults.parent_frame_id, "base_link");
  EXPECT_EQ(defaults.mount.x_m, 0.0);
  EXPECT_EQ(defaults.mount.yaw_rad, 0.0);
  TempYaml file(
      "frame_id: laser_front\nmount:\n  parent_frame_id: body\n  x_m: 0.12\n  y_m: -0.03\n"
      "  z_m: 0.08\n  roll_rad: 0.01\n  pitch_rad: -0.02\n  yaw_rad: 3.1\n");
  const config::LaserSettings s = config::load_laser_config(file.path());
  EXPECT_EQ(s.frame_id, "laser_front");
  EXPECT_EQ(s.parent_frame_id, "body");
  EXPECT_EQ(s.mount.x_m, 0.12);
  EXPECT_EQ(s.mount.y_m, -0.03);
  EXPECT_EQ(s.mount.z_m, 0.08);
  EXPECT_EQ(s.mount.roll_rad, 0.01);
  EXPECT_EQ(s.mount.pitch_rad, -0.02);
  EXPECT_EQ(s.mount.yaw_rad, 3.1);
  EXPECT_NE(laser_error("mount:\n  x_m: 11\n").find("key 'mount.x_m'"), std::string::npos);
  EXPECT_NE(laser_error("mount:\n  yaw_rad: 4\n").find("key 'mount.yaw_rad'"), std::string::npos);
  EXPECT_NE(laser_error("mount:\n  parent_frame_id: ''\n").find("mount.parent_frame_id"),
            std::string::npos);
  const std::string same = laser_error("mount:\n  parent_frame_id: laser\n");
  EXPECT_NE(same.find("must differ from mount.parent_frame_id"), std::string::npos) << same;
  EXPECT_NE(laser_error("mount:\n  bogus: 1\n").find("mount.bogus"), std::string::npos);
}

}  // namespace
}  // namespace pasillo
