// Scenario loading with yaml-cpp: parameters drawn from the seed in file
// order, then every geometric value evaluated as an expression of them; the
// vehicle: and sensor: sections are read through their parameter tables
// (sim/sim_params.hpp); unknown keys are rejected and every error names file,
// line and key.
#include "sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>

#include "core/common/params.hpp"
#include "sim/sim_params.hpp"

namespace pasillo {
namespace sim {

struct ScenarioFamily::Document {
  YAML::Node root;
};

namespace {

// Walks one YAML document for one seed, building a Scenario.
class Builder {
 public:
  Builder(const std::string& path, const YAML::Node& root, uint64_t seed)
      : path_(path), root_(root), random_(seed, 1) {
    out_.path = path;
    out_.seed = seed;
  }

  Scenario build() {
    if (!root_.IsMap()) fail(root_, "(top level)", "expected a mapping of keys to values");
    std::set<std::string> known = {"family", "description", "parameters",  "walls",  "obstacles",
                                   "start",  "goal",        "centre_line", "success"};
    for (size_t i = 0; i < kSimModelParams.count; ++i) known.insert(kSimModelParams.entries[i].key);
    check_keys(root_, "", known);
    const YAML::Node family = root_["family"];
    if (!family.IsDefined() || !family.IsScalar() || family.Scalar().empty()) {
      fail(family.IsDefined() ? family : root_, "family", "expected a non-empty family name");
    }
    out_.family = family.Scalar();
    parameters(root_["parameters"]);
    walls(root_["walls"], "walls", false);
    walls(root_["obstacles"], "obstacles", true);
    start(root_["start"]);
    centre_line(root_["centre_line"]);
    success(root_["success"]);
    models();
    return out_;
  }

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& reason) const {
    std::string where = path_;
    const YAML::Mark mark = node.Mark();
    if (mark.line >= 0) where += ":" + std::to_string(mark.line + 1);
    throw ScenarioError(where + ": key '" + key + "': " + reason);
  }

  void check_keys(const YAML::Node& map, const std::string& prefix,
                  const std::set<std::string>& known) const {
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      if (known.count(key) == 0) fail(kv.first, prefix + key, "unknown key");
    }
  }

  double number(const YAML::Node& node, const std::string& key) {
    if (!node.IsDefined() || node.IsNull()) fail(node, key, "missing value");
    if (!node.IsScalar()) fail(node, key, "expected a number or an expression");
    double value = 0.0;
    std::string error;
    if (!evaluate_expression(node.Scalar(), out_.parameters, &value, &error)) {
      fail(node, key, "'" + node.Scalar() + "': " + error);
    }
    return value;
  }

  // The value of a required key of map; fails at the map's line when it is missing.
  double required(const YAML::Node& map, const char* key, const std::string& full_key) {
    const YAML::Node v = map[key];
    if (!v.IsDefined() || v.IsNull()) fail(map, full_key, "missing value");
    return number(v, full_key);
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key, size_t n) {
    if (!node.IsSequence() || node.size() != n) {
      fail(node, key, "expected a list of " + std::to_string(n) + " numbers");
    }
    std::vector<double> v;
    for (size_t i = 0; i < n; ++i)
      v.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
    return v;
  }

  Vec2 point(const YAML::Node& node, const std::string& key) {
    const std::vector<double> v = numbers(node, key, 2);
    return Vec2{v[0], v[1]};
  }

  Box box(const YAML::Node& node, const std::string& key) {
    const std::vector<double> v = numbers(node, key, 4);
    const Box b{v[0], v[1], v[2], v[3]};
    if (!(b.x_min < b.x_max && b.y_min < b.y_max)) {
      fail(node, key,
           "box [x_min, y_min, x_max, y_max] is empty for seed " + std::to_string(out_.seed));
    }
    return b;
  }

  std::vector<Box> boxes(const YAML::Node& node, const std::string& key) {
    std::vector<Box> v;
    if (!node.IsDefined()) return v;
    if (!node.IsSequence()) fail(node, key, "expected a list of boxes");
    for (size_t i = 0; i < node.size(); ++i)
      v.push_back(box(node[i], key + "[" + std::to_string(i) + "]"));
    return v;
  }

  void parameters(const YAML::Node& node) {
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsMap()) fail(node, "parameters", "expected a mapping of names to ranges");
    for (const auto& kv : node) {
      const std::string name = kv.first.Scalar();
      const std::string key = "parameters." + name;
      const YAML::Node v = kv.second;
      double value = 0.0;
      if (v.IsSequence()) {
        const std::vector<double> range = numbers(v, key, 2);
        if (range[0] > range[1]) fail(v, key, "range [lo, hi] needs lo <= hi");
        value = random_.uniform(range[0], range[1]);
      } else if (v.IsMap()) {
        check_keys(v, key + ".", {"choice"});
        const YAML::Node choice = v["choice"];
        if (!choice.IsSequence() || choice.size() == 0)
          fail(v, key, "expected {choice: [a, b, ...]}");
        const size_t pick = static_cast<size_t>(random_.below(choice.size()));
        // Draw the index first so every seed consumes the same amount of randomness.
        value = number(choice[pick], key + ".choice[" + std::to_string(pick) + "]");
      } else {
        value = number(v, key);
      }
      out_.parameters[name] = value;
    }
  }

  void walls(const YAML::Node& node, const std::string& key, bool obstacles) {
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsSequence()) fail(node, key, "expected a list");
    for (size_t i = 0; i < node.size(); ++i) {
      const YAML::Node item = node[i];
      const std::string k = key + "[" + std::to_string(i) + "]";
      if (!item.IsMap() || item.size() != 1) {
        fail(item, k,
             obstacles
                 ? "expected one of {circle: ...}, {box: ...}"
                 : "expected one of {segment: ...}, {polyline: ...}, {box: ...}, {corridor: ...}");
      }
      const auto entry = *item.begin();
      const YAML::Node kind_node = entry.first;
      const YAML::Node value = entry.second;
      const std::string kind = kind_node.Scalar();
      if (kind == "box") {
        out_.world.add_box(box(value, k + ".box"));
      } else if (kind == "circle" && obstacles) {
        const std::vector<double> v = numbers(value, k + ".circle", 3);
        if (!(v[2] > 0.0)) fail(value, k + ".circle", "radius must be > 0");
        out_.world.add_circle(Circle{Vec2{v[0], v[1]}, v[2]});
      } else if (kind == "segment" && !obstacles) {
        const std::vector<double> v = numbers(value, k + ".segment", 4);
        out_.world.add_segment(Segment{Vec2{v[0], v[1]}, Vec2{v[2], v[3]}});
      } else if (kind == "polyline" && !obstacles) {
        const std::vector<Vec2> p = polyline(value, k + ".polyline");
        for (size_t j = 1; j < p.size(); ++j) out_.world.add_segment(Segment{p[j - 1], p[j]});
      } else if (kind == "corridor" && !obstacles) {
        corridor(value, k + ".corridor");
      } else {
        fail(kind_node, k + "." + kind, "unknown shape here");
      }
    }
  }

  void start(const YAML::Node& node) {
    if (!node.IsDefined() || !node.IsMap())
      fail(node.IsDefined() ? node : root_, "start", "expected {x_m, y_m, yaw_rad}");
    check_keys(node, "start.", {"x_m", "y_m", "yaw_rad"});
    out_.start.x = required(node, "x_m", "start.x_m");
    out_.start.y = required(node, "y_m", "start.y_m");
    out_.start.yaw = node["yaw_rad"].IsDefined() ? number(node["yaw_rad"], "start.yaw_rad") : 0.0;
  }

  // A polyline of at least two [x, y] points.
  std::vector<Vec2> polyline(const YAML::Node& node, const std::string& key) {
    if (!node.IsSequence() || node.size() < 2) {
      fail(node, key, "expected a list of at least two [x, y] points");
    }
    std::vector<Vec2> v;
    for (size_t i = 0; i < node.size(); ++i) {
      v.push_back(point(node[i], key + "[" + std::to_string(i) + "]"));
    }
    return v;
  }

  // One polyline, or a list of polylines (junctions).
  void centre_line(const YAML::Node& node) {
    if (!node.IsDefined() || node.IsNull()) return;
    if (node.IsSequence() && node.size() > 0 && node[0].IsSequence() && node[0].size() > 0 &&
        node[0][0].IsSequence()) {
      for (size_t i = 0; i < node.size(); ++i) {
        out_.centre_lines.push_back(polyline(node[i], "centre_line[" + std::to_string(i) + "]"));
      }
    } else {
      out_.centre_lines.push_back(polyline(node, "centre_line"));
    }
  }

  // Two walls at +/- width/2 either side of a centre polyline (mitred corners).
  void corridor(const YAML::Node& node, const std::string& key) {
    if (!node.IsMap()) fail(node, key, "expected {centre: [[x, y], ...], width_m: w}");
    check_keys(node, key + ".", {"centre", "width_m"});
    const std::vector<Vec2> c = polyline(node["centre"], key + ".centre");
    const double half = 0.5 * required(node, "width_m", key + ".width_m");
    if (!(half > 0.0)) fail(node["width_m"], key + ".width_m", "must be > 0");
    std::vector<Vec2> dirs;
    for (size_t i = 1; i < c.size(); ++i) {
      const double dx = c[i].x - c[i - 1].x, dy = c[i].y - c[i - 1].y;
      const double len = std::hypot(dx, dy);
      if (!(len > 0.0)) fail(node["centre"], key + ".centre", "repeated point");
      dirs.push_back(Vec2{dx / len, dy / len});
    }
    for (const double side : {1.0, -1.0}) {
      std::vector<Vec2> wall;
      for (size_t i = 0; i < c.size(); ++i) {
        const Vec2 d0 = dirs[i == 0 ? 0 : i - 1];
        const Vec2 d1 = dirs[i == c.size() - 1 ? dirs.size() - 1 : i];
        Vec2 n{-(d0.y + d1.y), d0.x + d1.x};
        const double nl = std::hypot(n.x, n.y);
        const double cos_half = nl / 2.0;
        if (!(cos_half > 0.2)) fail(node["centre"], key + ".centre", "turn too sharp (> 156 deg)");
        n = Vec2{n.x / nl, n.y / nl};
        const double off = side * half / cos_half;
        wall.push_back(Vec2{c[i].x + off * n.x, c[i].y + off * n.y});
      }
      for (size_t i = 1; i < wall.size(); ++i)
        out_.world.add_segment(Segment{wall[i - 1], wall[i]});
    }
    out_.centre_lines.push_back(c);
  }

  void success(const YAML::Node& node) {
    if (!node.IsDefined() || !node.IsMap())
      fail(node.IsDefined() ? node : root_, "success", "expected a mapping");
    check_keys(node, "success.", {"kind", "time_limit_s", "blocked_max_yaw_rad", "blocked_region"});
    SuccessCriteria& s = out_.success;
    const YAML::Node kind = node["kind"];
    const std::string k = kind.IsDefined() && kind.IsScalar() ? kind.Scalar() : "";
    if (k == "reach_goal") {
      s.kind = SuccessKind::kReachGoal;
    } else if (k == "blocked") {
      s.kind = SuccessKind::kBlocked;
    } else {
      fail(kind.IsDefined() ? kind : node, "success.kind", "expected reach_goal or blocked");
    }
    s.time_limit_s = required(node, "time_limit_s", "success.time_limit_s");
    if (!(s.time_limit_s > 0.0)) fail(node["time_limit_s"], "success.time_limit_s", "must be > 0");
    if (node["blocked_max_yaw_rad"].IsDefined()) {
      s.blocked_max_yaw_rad = number(node["blocked_max_yaw_rad"], "success.blocked_max_yaw_rad");
    }
    s.goal = boxes(root_["goal"], "goal");
    s.blocked_region = boxes(node["blocked_region"], "success.blocked_region");
    if (s.kind == SuccessKind::kReachGoal && s.goal.empty()) {
      fail(node, "goal", "reach_goal needs at least one goal box");
    }
    if (s.kind == SuccessKind::kBlocked && s.blocked_region.empty()) {
      fail(node, "success.blocked_region", "blocked needs at least one region box");
    }
  }

  // One section of kSimModelParams at key: every key of its table, each value a number
  // or an expression of the parameters checked against the table's range; others rejected.
  void read_section(const YAML::Node& node, const std::string& key, const core::ParamTable& table,
                    uint8_t* base) {
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsMap()) fail(node, key, "expected a mapping");
    std::set<std::string> known;
    for (size_t i = 0; i < table.count; ++i) known.insert(table.entries[i].key);
    check_keys(node, key + ".", known);
    for (size_t i = 0; i < table.count; ++i) {
      const core::ParamEntry& e = table.entries[i];
      const YAML::Node v = node[e.key];
      const std::string k = key + "." + e.key;
      if (!v.IsDefined()) continue;
      if (e.type == core::ParamType::kGroup) {
        read_section(v, k, *e.group, base + e.offset);
        continue;
      }
      if (e.type != core::ParamType::kDouble) fail(v, k, "not read from scenario files");
      const double x = number(v, k);
      std::memcpy(base + e.offset, &x, sizeof x);
      char reason[core::kConfigReasonCapacity];
      if (!core::param_entry_ok(e, base + e.offset, reason, sizeof reason)) {
        fail(v, k, std::string(reason) + ", got '" + v.Scalar() + "'");
      }
    }
  }

  // The vehicle: and sensor: sections through kSimModelParams (absent keys keep the
  // defaults), then the tables' cross-field rules.
  void models() {
    SimModelConfig m{out_.vehicle, out_.sensor};
    uint8_t* base = reinterpret_cast<uint8_t*>(&m);
    for (size_t i = 0; i < kSimModelParams.count; ++i) {
      const core::ParamEntry& e = kSimModelParams.entries[i];
      read_section(root_[e.key], e.key, *e.group, base + e.offset);
    }
    const core::ConfigCheck check = core::params_check(kSimModelParams, &m);
    if (!check.is_ok()) fail(root_, check.field, check.reason);
    out_.vehicle = m.vehicle;
    out_.sensor = m.sensor;
  }

  std::string path_;
  const YAML::Node root_;
  Random random_;
  Scenario out_;
};

}  // namespace

double Scenario::centre_offset(Vec2 p) const {
  if (centre_lines.empty()) return std::numeric_limits<double>::quiet_NaN();
  double best = std::numeric_limits<double>::infinity();
  for (const std::vector<Vec2>& line : centre_lines)
    best = std::min(best, polyline_distance(p, line));
  return best;
}

ScenarioFamily ScenarioFamily::load(const std::string& path) {
  auto doc = std::make_shared<Document>();
  try {
    doc->root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ScenarioError(path + ": cannot read the file");
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) +
                        ": not valid YAML: " + e.msg);
  }
  ScenarioFamily family;
  family.doc_ = doc;
  family.path_ = path;
  family.name_ = family.instantiate(0).family;
  return family;
}

Scenario ScenarioFamily::instantiate(uint64_t seed) const {
  try {
    return Builder(path_, doc_->root, seed).build();
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path_ + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace sim
}  // namespace pasillo
