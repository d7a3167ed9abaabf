// YAML loading with yaml-cpp: a Section reads known keys and rejects the rest.
#include "components/common/dds/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>

namespace pasillo {
namespace dds {

namespace {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1);
}

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& key,
                       const std::string& reason) {
  throw ConfigError(where(file, node) + ": key '" + key + "': " + reason);
}

// One YAML mapping: typed reads of known keys; finish() rejects any other key.
class Section {
 public:
  Section(const YAML::Node& node, const std::string& file, const std::string& prefix)
      : node_(node), file_(file), prefix_(prefix) {
    if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
      fail(file_, node_, prefix_.empty() ? "(top level)" : prefix_.substr(0, prefix_.size() - 1),
           "expected a mapping of keys to values");
    }
  }

  bool present() const { return node_.IsDefined() && node_.IsMap(); }

  Section child(const char* key) {
    known_.insert(key);
    const YAML::Node& map = node_;
    return Section(present() ? map[key] : YAML::Node(YAML::NodeType::Undefined), file_,
                   prefix_ + key + ".");
  }

  void read(const char* key, float* out, float lo, float hi) {
    YAML::Node v = scalar(key);
    if (!v.IsDefined()) return;
    double value = 0.0;
    try {
      value = v.as<double>();
    } catch (const YAML::Exception&) {
      fail(file_, v, prefix_ + key, "expected a number, got '" + v.Scalar() + "'");
    }
    if (!std::isfinite(value) || value < lo || value > hi) {
      fail(file_, v, prefix_ + key,
           "expected a finite number in [" + fmt(lo) + ", " + fmt(hi) + "], got '" + v.Scalar() +
               "'");
    }
    *out = static_cast<float>(value);
  }

  void read(const char* key, uint16_t* out) {
    YAML::Node v = scalar(key);
    if (!v.IsDefined()) return;
    long long value = 0;
    try {
      value = v.as<long long>();
    } catch (const YAML::Exception&) {
      fail(file_, v, prefix_ + key, "expected an integer, got '" + v.Scalar() + "'");
    }
    if (value < 0 || value > std::numeric_limits<uint16_t>::max()) {
      fail(file_, v, prefix_ + key, "expected an integer in 0..65535, got '" + v.Scalar() + "'");
    }
    *out = static_cast<uint16_t>(value);
  }

  void read(const char* key, bool* out) {
    YAML::Node v = scalar(key);
    if (!v.IsDefined()) return;
    try {
      *out = v.as<bool>();
    } catch (const YAML::Exception&) {
      fail(file_, v, prefix_ + key, "expected true or false, got '" + v.Scalar() + "'");
    }
  }

  // Reads a string and hands it to parse(text, out) -> bool; expected lists the choices.
  template <class T, class Parse>
  void read_choice(const char* key, T* out, Parse parse, const char* expected) {
    YAML::Node v = scalar(key);
    if (!v.IsDefined()) return;
    if (!parse(v.Scalar(), out)) {
      fail(file_, v, prefix_ + key,
           std::string("expected ") + expected + ", got '" + v.Scalar() + "'");
    }
  }

  void finish() const {
    if (!present()) return;
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (known_.count(key) == 0) fail(file_, kv.first, prefix_ + key, "unknown key");
    }
  }

 private:
  static std::string fmt(float x) {
    std::string s = std::to_string(x);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }

  // The value of key, or an undefined node when absent; fails unless it is a scalar.
  YAML::Node scalar(const char* key) {
    known_.insert(key);
    if (!present()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& map = node_;
    YAML::Node v = map[key];
    if (!v.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    if (!v.IsScalar()) fail(file_, v, prefix_ + key, "expected a single value");
    return v;
  }

  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> known_;
};

YAML::Node load_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot read the file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

void check(const std::string& file, const std::string& prefix, const core::ConfigCheck& result) {
  if (!result.is_ok()) {
    throw ConfigError(file + ": key '" + prefix + result.field + "': " + result.reason);
  }
}

constexpr float kMax = std::numeric_limits<float>::max();

}  // namespace

core::MedianFilterConfig load_filter_config(const std::string& path) {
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

LaserSettings load_laser_config(const std::string& path) {
  const YAML::Node root = load_file(path);
  LaserSettings settings;
  Section top(root, path, "");
  Section serial = top.child("serial");
  serial.read_choice(
      "baud", &settings.baud,
      [](const std::string& text, uint32_t* baud) {
        static const uint32_t kRates[] = {19200,  38400,  57600,  115200,
                                          230400, 250000, 500000, 750000};
        for (uint32_t rate : kRates) {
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
  scan.read("start_step", &settings.start_step);
  scan.read("end_step", &settings.end_step);
  scan.read("cluster", &settings.cluster);
  scan.read("three_char", &settings.three_char);
  scan.finish();
  top.read_choice(
      "frame_id", &settings.frame_id,
      [](const std::string& text, std::string* out) {
        *out = text;
        return !text.empty();
      },
      "a non-empty frame id");
  top.finish();
  if (settings.end_step > 768) {
    throw ConfigError(path + ": key 'scan.end_step': must be at most 768");
  }
  if (settings.end_step < settings.start_step) {
    throw ConfigError(path + ": key 'scan.end_step': must not be below scan.start_step");
  }
  if (settings.cluster > 99) throw ConfigError(path + ": key 'scan.cluster': must be at most 99");
  return settings;
}

core::NavigatorConfig load_navigator_config(const std::string& path) {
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

}  // namespace dds
}  // namespace pasillo
