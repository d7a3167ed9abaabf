// YAML loading of the component configs with the shared strict reader
// (components/common/yaml_section.hpp).
#include "components/common/dds/config.hpp"

#include "components/common/yaml_section.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>

namespace pasillo {
namespace dds {

namespace {

using Section = config::YamlSection;

YAML::Node load_file(const std::string& path) {
  return config::load_yaml_file(path);
}

// Runs a loader, turning the YAML reader's errors into ConfigError.
template <class Load>
auto translated(Load load) -> decltype(load()) {
  try {
    return load();
  } catch (const config::YamlError& e) {
    throw ConfigError(e.what());
  }
}

void check(const std::string& file, const std::string& prefix, const core::ConfigCheck& result) {
  if (!result.is_ok()) {
    throw ConfigError(file + ": key '" + prefix + result.field + "': " + result.reason);
  }
}

constexpr float kMax = std::numeric_limits<float>::max();

}  // namespace

static core::MedianFilterConfig read_filter_config(const std::string& path) {
  const YAML::Node root = load_file(path);
  core::MedianFilterConfig config;
  Section top(root, path, "");
  Section median = top.child("median");
  median.read("half_window", &config.half_window);
  median.finish();
  top.finish();
  check(path, "median.", config.validate());
  return config;
}

static LaserSettings read_laser_config(const std::string& path) {
  const YAML::Node root = load_file(path);
  LaserSettings settings;
  Section top(root, path, "");
  Section serial = top.child("serial");
  serial.read_choice(
      "baud", &settings.scip.baud,
      [](const std::string& text, uint32_t* baud) {
        for (uint32_t rate : core::scip::kUrgRates) {
          if (text == std::to_string(rate)) {
            *baud = rate;
            return true;
          }
        }
        return false;
      },
      "one of 19200, 38400, 57600, 115200, 230400, 250000, 500000, 750000");
  serial.finish();
  Section scan = top.child("scan");
  scan.read("start_step", &settings.scip.start_step);
  scan.read("end_step", &settings.scip.end_step);
  scan.read_int("cluster", &settings.scip.cluster, 0, 99);
  scan.read("three_char", &settings.scip.three_char);
  scan.finish();
  top.read_choice(
      "frame_id", &settings.frame_id,
      [](const std::string& text, std::string* out) {
        *out = text;
        return !text.empty();
      },
      "a non-empty frame id");
  top.finish();
  if (settings.scip.end_step > 768) {
    throw ConfigError(path + ": key 'scan.end_step': must be at most 768");
  }
  if (settings.scip.end_step < settings.scip.start_step) {
    throw ConfigError(path + ": key 'scan.end_step': must not be below scan.start_step");
  }
  check(path, "scan.", settings.scip.validate());
  return settings;
}

static core::NavigatorConfig read_navigator_config(const std::string& path) {
  const YAML::Node root = load_file(path);
  core::NavigatorConfig c;
  Section top(root, path, "");
  top.read_choice(
      "method", &c.method,
      [](const std::string& s, core::Method* m) { return core::parse_method(s.c_str(), m); },
      "axis, potential or nd");
  top.read("safety_radius_m", &c.safety_radius_m, -kMax, kMax);

  Section axis = top.child("axis");
  axis.read("min_range_m", &c.axis.min_range_m, -kMax, kMax);
  axis.read("max_range_m", &c.axis.max_range_m, -kMax, kMax);
  axis.read("density_weighting", &c.axis.density_weighting);
  axis.read_choice(
      "origin", &c.axis.origin,
      [](const std::string& s, core::AxisOrigin* o) {
        if (s == "sensor")
          *o = core::AxisOrigin::kSensor;
        else if (s == "centroid")
          *o = core::AxisOrigin::kCentroid;
        else
          return false;
        return true;
      },
      "sensor or centroid");
  axis.read("min_points", &c.axis.min_points);
  axis.finish();

  Section pot = top.child("potential");
  pot.read("amplitude", &c.potential.amplitude, -kMax, kMax);
  pot.read("sigma_x_m", &c.potential.sigma_x_m, -kMax, kMax);
  pot.read("sigma_y_m", &c.potential.sigma_y_m, -kMax, kMax);
  pot.read("cutoff_sigmas", &c.potential.cutoff_sigmas, -kMax, kMax);
  pot.read_choice(
      "normalisation", &c.potential.normalisation,
      [](const std::string& s, core::DensityNormalisation* n) {
        if (s == "none")
          *n = core::DensityNormalisation::kNone;
        else if (s == "arc_length")
          *n = core::DensityNormalisation::kArcLength;
        else
          return false;
        return true;
      },
      "none or arc_length");
  pot.read("max_range_m", &c.potential.max_range_m, -kMax, kMax);
  pot.read("goal_distance_m", &c.potential.goal_distance_m, -kMax, kMax);
  pot.read("attractive_gain", &c.potential.attractive_gain, -kMax, kMax);
  pot.read("conic_radius_m", &c.potential.conic_radius_m, -kMax, kMax);
  pot.read("min_gradient", &c.potential.min_gradient, -kMax, kMax);
  pot.read("descent_steps", &c.potential.descent_steps);
  pot.read("descent_step_m", &c.potential.descent_step_m, -kMax, kMax);
  pot.read("goal_tolerance_m", &c.potential.goal_tolerance_m, -kMax, kMax);
  pot.finish();

  Section nd = top.child("nd");
  nd.read("vehicle_diameter_m", &c.nd.vehicle_diameter_m, -kMax, kMax);
  nd.read("margin_m", &c.nd.margin_m, -kMax, kMax);
  nd.read("width_gain_rad_per_m", &c.nd.width_gain_rad_per_m, -kMax, kMax);
  nd.read("width_cap_m", &c.nd.width_cap_m, -kMax, kMax);
  nd.read("hysteresis_margin_rad", &c.nd.hysteresis_margin_rad, -kMax, kMax);
  nd.read("hysteresis_match_rad", &c.nd.hysteresis_match_rad, -kMax, kMax);
  nd.read("security_distance_m", &c.nd.security_distance_m, -kMax, kMax);
  nd.finish();

  Section yaw = top.child("yaw");
  yaw.read("max_yaw_rad", &c.yaw.max_yaw_rad, -kMax, kMax);
  yaw.read("max_rate_rad_s", &c.yaw.max_rate_rad_s, -kMax, kMax);
  yaw.finish();

  top.finish();
  check(path, "", c.validate());
  return c;
}

core::MedianFilterConfig load_filter_config(const std::string& path) {
  return translated([&] { return read_filter_config(path); });
}

LaserSettings load_laser_config(const std::string& path) {
  return translated([&] { return read_laser_config(path); });
}

core::NavigatorConfig load_navigator_config(const std::string& path) {
  return translated([&] { return read_navigator_config(path); });
}

}  // namespace dds
}  // namespace pasillo
