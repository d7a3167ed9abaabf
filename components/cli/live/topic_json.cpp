// JSON conversion of the topic types: each struct lists its fields once (Fields<T>), and
// two visitors walk that list, one writing JSON, one reading it with checks.
#include "components/cli/live/topic_json.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace pasillo {
namespace cli {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

// Fields<T>::visit(m, v) calls v(name, field) for every IDL field of T, in IDL order; M is
// T (the reader fills it) or const T (the writer reads it).
template <class T>
struct Fields;

template <>
struct Fields<builtin_interfaces::msg::Time> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("sec", m.sec());
    v("nanosec", m.nanosec());
  }
};

template <>
struct Fields<std_msgs::msg::Header> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("stamp", m.stamp());
    v("frame_id", m.frame_id());
  }
};

template <>
struct Fields<sensor_msgs::msg::LaserScan> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("header", m.header());
    v("angle_min", m.angle_min());
    v("angle_max", m.angle_max());
    v("angle_increment", m.angle_increment());
    v("time_increment", m.time_increment());
    v("scan_time", m.scan_time());
    v("range_min", m.range_min());
    v("range_max", m.range_max());
    v("ranges", m.ranges());
    v("intensities", m.intensities());
  }
};

template <>
struct Fields<pasillo::msg::YawCommand> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("stamp", m.stamp());
    v("yaw_rad", m.yaw_rad());
    v("yaw_rate_limit_rad_s", m.yaw_rate_limit_rad_s());
    v("method", m.method());
    v("situation", m.situation());
    v("source", m.source());
    v("sequence_number", m.sequence_number());
  }
};

template <>
struct Fields<pasillo::msg::Point2> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("x_m", m.x_m());
    v("y_m", m.y_m());
  }
};

template <>
struct Fields<pasillo::msg::NavGap> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("end_lo", m.end_lo());
    v("end_hi", m.end_hi());
    v("width_m", m.width_m());
    v("direction_rad", m.direction_rad());
    v("candidate", m.candidate());
  }
};

template <>
struct Fields<pasillo::msg::PotentialGrid> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("rows", m.rows());
    v("cols", m.cols());
    v("x_min_m", m.x_min_m());
    v("y_min_m", m.y_min_m());
    v("cell_m", m.cell_m());
    v("values", m.values());
  }
};

template <>
struct Fields<pasillo::msg::NavTelemetry> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("stamp", m.stamp());
    v("source", m.source());
    v("method", m.method());
    v("situation", m.situation());
    v("axis_valid", m.axis_valid());
    v("axis_angle_rad", m.axis_angle_rad());
    v("axis_confidence", m.axis_confidence());
    v("nearest_m", m.nearest_m());
    v("gaps", m.gaps());
    v("chosen_gap", m.chosen_gap());
    v("chosen_point", m.chosen_point());
    v("target_yaw_rad", m.target_yaw_rad());
    v("yaw_rad", m.yaw_rad());
    v("compute_us", m.compute_us());
    v("grid", m.grid());
    v("sequence_number", m.sequence_number());
    v("obstacles", m.obstacles());
  }
};

template <>
struct Fields<pasillo::msg::NavigatorSelect> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("target", m.target());
    v("method", m.method());
    v("active", m.active());
    v("strength", m.strength());
  }
};

template <>
struct Fields<pasillo::msg::LaserCommand> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("stamp", m.stamp());
    v("command", m.command());
  }
};

template <>
struct Fields<pasillo::msg::LaserState> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("stamp", m.stamp());
    v("state", m.state());
    v("frames_good", m.frames_good());
    v("frames_bad", m.frames_bad());
    v("open_failures", m.open_failures());
    v("device", m.device());
    v("error", m.error());
  }
};

template <>
struct Fields<pasillo::msg::FirmwareTelemetry> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("stamp", m.stamp());
    v("mode", m.mode());
    v("laser_state", m.laser_state());
    v("flags", m.flags());
    v("failsafe", m.failsafe());
    v("pulse_us", m.pulse_us());
    v("setpoint_age_ms", m.setpoint_age_ms());
    v("watchdog_trips", m.watchdog_trips());
    v("frames_good", m.frames_good());
    v("frames_bad", m.frames_bad());
    v("uptime_ms", m.uptime_ms());
    v("link_sequence", m.link_sequence());
    v("received", m.received());
    v("sequence_gaps", m.sequence_gaps());
  }
};

template <>
struct Fields<pasillo::msg::LinkStatus> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("stamp", m.stamp());
    v("transport", m.transport());
    v("device", m.device());
    v("connected", m.connected());
    v("reconnects", m.reconnects());
    v("frames_sent", m.frames_sent());
    v("frames_good", m.frames_good());
    v("frames_bad", m.frames_bad());
    v("frames_rejected_checksum", m.frames_rejected_checksum());
    v("frames_rejected_length", m.frames_rejected_length());
    v("frames_rejected_interrupted", m.frames_rejected_interrupted());
    v("frames_rejected_timeout", m.frames_rejected_timeout());
    v("frames_rejected_bad_escape", m.frames_rejected_bad_escape());
    v("frames_rejected_garbage", m.frames_rejected_garbage());
    v("frames_ignored", m.frames_ignored());
    v("messages_good", m.messages_good());
    v("messages_bad", m.messages_bad());
    v("messages_rejected_too_short", m.messages_rejected_too_short());
    v("messages_rejected_version", m.messages_rejected_version());
    v("messages_rejected_crc", m.messages_rejected_crc());
    v("messages_rejected_type", m.messages_rejected_type());
    v("messages_rejected_length", m.messages_rejected_length());
    v("messages_rejected_value", m.messages_rejected_value());
    v("messages_rejected_unsigned", m.messages_rejected_unsigned());
    v("messages_rejected_unknown_link", m.messages_rejected_unknown_link());
    v("messages_rejected_bad_tag", m.messages_rejected_bad_tag());
    v("messages_rejected_replay", m.messages_rejected_replay());
    v("setpoints_sent", m.setpoints_sent());
    v("neutral_sent", m.neutral_sent());
    v("heartbeats_sent", m.heartbeats_sent());
    v("laser_commands_sent", m.laser_commands_sent());
    v("commands_received", m.commands_received());
    v("commands_rejected", m.commands_rejected());
    v("commands_stale", m.commands_stale());
    v("laser_commands_rejected", m.laser_commands_rejected());
    v("retries", m.retries());
    v("tx_failures", m.tx_failures());
    v("tx_status_timeouts", m.tx_status_timeouts());
    v("tx_delivered", m.tx_delivered());
    v("rtt_last_ms", m.rtt_last_ms());
    v("rtt_mean_ms", m.rtt_mean_ms());
    v("rtt_samples", m.rtt_samples());
    v("yaw_owner_source", m.yaw_owner_source());
    v("yaw_owner_strength", m.yaw_owner_strength());
    v("deadline_alarm", m.deadline_alarm());
    v("deadline_alarms", m.deadline_alarms());
    v("deadline_missed_dds", m.deadline_missed_dds());
    v("last_command_age_ms", m.last_command_age_ms());
  }
};

template <>
struct Fields<pasillo::msg::SimState> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("stamp", m.stamp());
    v("sim_time_s", m.sim_time_s());
    v("scenario", m.scenario());
    v("seed", m.seed());
    v("x_m", m.x_m());
    v("y_m", m.y_m());
    v("yaw_rad", m.yaw_rad());
    v("yaw_rate_rad_s", m.yaw_rate_rad_s());
    v("speed_m_s", m.speed_m_s());
    v("pulse_us", m.pulse_us());
    v("clearance_m", m.clearance_m());
    v("min_clearance_m", m.min_clearance_m());
    v("collision", m.collision());
    v("progress", m.progress());
    v("goal_reached", m.goal_reached());
    v("finished", m.finished());
  }
};

template <>
struct Fields<pasillo::msg::SimSegment> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("a", m.a());
    v("b", m.b());
  }
};

template <>
struct Fields<pasillo::msg::SimCircle> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("centre", m.centre());
    v("radius_m", m.radius_m());
  }
};

template <>
struct Fields<pasillo::msg::SimWorld> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("scenario", m.scenario());
    v("seed", m.seed());
    v("walls", m.walls());
    v("circles", m.circles());
    v("goal", m.goal());
    v("centre_line", m.centre_line());
    v("footprint_radius_m", m.footprint_radius_m());
  }
};

template <>
struct Fields<diagnostic_msgs::msg::KeyValue> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("key", m.key());
    v("value", m.value());
  }
};

template <>
struct Fields<diagnostic_msgs::msg::DiagnosticStatus> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("level", m.level());
    v("name", m.name());
    v("message", m.message());
    v("hardware_id", m.hardware_id());
    v("values", m.values());
  }
};

template <>
struct Fields<diagnostic_msgs::msg::DiagnosticArray> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("header", m.header());
    v("status", m.status());
  }
};

template <>
struct Fields<pasillo::msg::ParamRequest> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("request_id", m.request_id());
    v("client", m.client());
    v("node", m.node());
    v("op", m.op());
    v("keys", m.keys());
    v("values", m.values());
    v("save", m.save());
  }
};

template <>
struct Fields<pasillo::msg::ParamDescription> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("key", m.key());
    v("type", m.type());
    v("unit", m.unit());
    v("range", m.range());
    v("default_value", m.default_value());
    v("value", m.value());
    v("doc", m.doc());
    v("read_only", m.read_only());
  }
};

template <>
struct Fields<pasillo::msg::ParamReply> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("request_id", m.request_id());
    v("client", m.client());
    v("node", m.node());
    v("accepted", m.accepted());
    v("reason", m.reason());
    v("params", m.params());
  }
};

template <>
struct Fields<pasillo::msg::ParamChange> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("key", m.key());
    v("old_value", m.old_value());
    v("new_value", m.new_value());
  }
};

template <>
struct Fields<pasillo::msg::ParamEvent> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("stamp", m.stamp());
    v("node", m.node());
    v("who", m.who());
    v("request_id", m.request_id());
    v("changes", m.changes());
  }
};

template <>
struct Fields<geometry_msgs::msg::Vector3> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("x", m.x());
    v("y", m.y());
    v("z", m.z());
  }
};

template <>
struct Fields<geometry_msgs::msg::Quaternion> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("x", m.x());
    v("y", m.y());
    v("z", m.z());
    v("w", m.w());
  }
};

template <>
struct Fields<geometry_msgs::msg::Transform> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("translation", m.translation());
    v("rotation", m.rotation());
  }
};

template <>
struct Fields<geometry_msgs::msg::TransformStamped> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("header", m.header());
    v("child_frame_id", m.child_frame_id());
    v("transform", m.transform());
  }
};

template <>
struct Fields<tf2_msgs::msg::TFMessage> {
  template <class M, class V>
  static void visit(M& m, V& v) {
    v("transforms", m.transforms());
  }
};

template <class T>
struct IsVector : std::false_type {};
template <class E>
struct IsVector<std::vector<E>> : std::true_type {};

// The double whose shortest decimal form is the float's, so that 0.1f prints as 0.1.
double float_as_double(float value) {
  char buf[32];
  const std::to_chars_result end = std::to_chars(buf, buf + sizeof(buf), value);
  double out = static_cast<double>(value);
  std::from_chars(buf, end.ptr, out);
  return out;
}

template <class T>
ordered_json write_value(const T& value, NonFinite non_finite);

// Writes every field of a struct into a JSON object.
class ToJson {
 public:
  ToJson(ordered_json* object, NonFinite non_finite) : object_(object), non_finite_(non_finite) {}
  template <class T>
  void operator()(const char* name, const T& field) {
    (*object_)[name] = write_value(field, non_finite_);
  }

 private:
  ordered_json* object_;
  NonFinite non_finite_;
};

template <class T>
ordered_json write_value(const T& value, NonFinite non_finite) {
  if constexpr (std::is_same_v<T, bool>) {
    return ordered_json(value);
  } else if constexpr (std::is_floating_point_v<T>) {
    if (std::isfinite(value)) {
      if constexpr (std::is_same_v<T, float>) return ordered_json(float_as_double(value));
      return ordered_json(static_cast<double>(value));
    }
    if (non_finite == NonFinite::kNull) return ordered_json(nullptr);
    if (std::isnan(value)) return ordered_json("nan");
    return ordered_json(value > 0 ? "inf" : "-inf");
  } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
    return ordered_json(static_cast<int64_t>(value));
  } else if constexpr (std::is_integral_v<T>) {
    return ordered_json(static_cast<uint64_t>(value));
  } else if constexpr (std::is_same_v<T, std::string>) {
    return ordered_json(value);
  } else if constexpr (IsVector<T>::value) {
    ordered_json array = ordered_json::array();
    for (const auto& element : value) array.push_back(write_value(element, non_finite));
    return array;
  } else {
    ordered_json object = ordered_json::object();
    ToJson visitor(&object, non_finite);
    Fields<T>::visit(value, visitor);
    return object;
  }
}

[[noreturn]] void fail(const std::string& path, const std::string& what, const json& got) {
  std::string shown = got.dump();
  if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
  throw JsonFieldError("field '" + path + "': " + what + ", got " + got.type_name() + " " + shown);
}

std::string join(const std::string& path, const std::string& name) {
  return path.empty() ? name : path + "." + name;
}

template <class T>
void read_value(const json& j, const std::string& path, T* out);

// Reads the fields of a struct from a JSON object: present fields are set, missing ones
// kept, unknown ones rejected.
class FromJson {
 public:
  FromJson(const json& object, std::string path) : object_(object), path_(std::move(path)) {}
  template <class T>
  void operator()(const char* name, T& field) {
    known_.emplace_back(name);
    const auto it = object_.find(name);
    if (it != object_.end()) read_value(*it, join(path_, name), &field);
  }
  void reject_unknown() const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      bool found = false;
      for (const std::string& k : known_) found = found || k == it.key();
      if (found) continue;
      std::string list;
      for (const std::string& k : known_) list += (list.empty() ? "" : ", ") + k;
      throw JsonFieldError("unknown field '" + join(path_, it.key()) + "' (fields here: " + list +
                           ")");
    }
  }

 private:
  const json& object_;
  std::string path_;
  std::vector<std::string> known_;
};

template <class T>
void read_integer(const json& j, const std::string& path, T* out) {
  const std::string range = "an integer in " + std::to_string(std::numeric_limits<T>::min()) +
                            ".." + std::to_string(std::numeric_limits<T>::max());
  if (j.is_number_unsigned()) {
    const uint64_t v = j.get<uint64_t>();
    if (v > static_cast<uint64_t>(std::numeric_limits<T>::max()))
      fail(path, "expected " + range, j);
    *out = static_cast<T>(v);
  } else if (j.is_number_integer()) {
    const int64_t v = j.get<int64_t>();
    if (v < static_cast<int64_t>(std::numeric_limits<T>::min()) ||
        (v > 0 &&
         static_cast<uint64_t>(v) > static_cast<uint64_t>(std::numeric_limits<T>::max()))) {
      fail(path, "expected " + range, j);
    }
    *out = static_cast<T>(v);
  } else {
    fail(path, "expected " + range, j);
  }
}

template <class T>
void read_float(const json& j, const std::string& path, T* out) {
  constexpr const char* kExpected = "expected a number, null (NaN), \"nan\", \"inf\" or \"-inf\"";
  if (j.is_null()) {
    *out = std::numeric_limits<T>::quiet_NaN();
  } else if (j.is_number()) {
    const double v = j.get<double>();
    if (std::fabs(v) > static_cast<double>(std::numeric_limits<T>::max())) {
      fail(path, std::is_same_v<T, float> ? "out of range of a 32-bit float" : "out of range", j);
    }
    *out = static_cast<T>(v);
  } else if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s == "nan") {
      *out = std::numeric_limits<T>::quiet_NaN();
    } else if (s == "inf" || s == "+inf") {
      *out = std::numeric_limits<T>::infinity();
    } else if (s == "-inf") {
      *out = -std::numeric_limits<T>::infinity();
    } else {
      fail(path, kExpected, j);
    }
  } else {
    fail(path, kExpected, j);
  }
}

template <class T>
void read_value(const json& j, const std::string& path, T* out) {
  if constexpr (std::is_same_v<T, bool>) {
    if (!j.is_boolean()) fail(path, "expected true or false", j);
    *out = j.get<bool>();
  } else if constexpr (std::is_floating_point_v<T>) {
    read_float(j, path, out);
  } else if constexpr (std::is_integral_v<T>) {
    read_integer(j, path, out);
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!j.is_string()) fail(path, "expected a string", j);
    *out = j.get<std::string>();
  } else if constexpr (IsVector<T>::value) {
    if (!j.is_array()) fail(path, "expected an array", j);
    out->assign(j.size(), typename T::value_type{});
    for (std::size_t i = 0; i < j.size(); ++i) {
      read_value(j[i], path + "[" + std::to_string(i) + "]", &(*out)[i]);
    }
  } else {
    if (!j.is_object()) {
      if (path.empty()) {
        throw JsonFieldError(std::string("the message must be a JSON object, got ") +
                             j.type_name());
      }
      fail(path, "expected an object", j);
    }
    FromJson visitor(j, path);
    Fields<T>::visit(*out, visitor);
    visitor.reject_unknown();
  }
}

}  // namespace

json parse_json_text(const std::string& text) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e400
    throw JsonFieldError(e.what());
  }
}

ordered_json to_json(const sensor_msgs::msg::LaserScan& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const pasillo::msg::YawCommand& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const pasillo::msg::NavTelemetry& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const pasillo::msg::NavigatorSelect& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const pasillo::msg::LaserCommand& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const pasillo::msg::LaserState& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}

ordered_json to_json(const pasillo::msg::FirmwareTelemetry& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const pasillo::msg::LinkStatus& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const pasillo::msg::SimState& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const pasillo::msg::SimWorld& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const diagnostic_msgs::msg::DiagnosticArray& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const tf2_msgs::msg::TFMessage& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const pasillo::msg::ParamRequest& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const pasillo::msg::ParamReply& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}
ordered_json to_json(const pasillo::msg::ParamEvent& msg, NonFinite non_finite) {
  return write_value(msg, non_finite);
}

void from_json(const json& value, sensor_msgs::msg::LaserScan* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::YawCommand* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::NavTelemetry* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::NavigatorSelect* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::LaserCommand* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::LaserState* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::FirmwareTelemetry* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::LinkStatus* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::SimState* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::SimWorld* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, diagnostic_msgs::msg::DiagnosticArray* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, tf2_msgs::msg::TFMessage* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::ParamRequest* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::ParamReply* msg) {
  read_value(value, "", msg);
}
void from_json(const json& value, pasillo::msg::ParamEvent* msg) {
  read_value(value, "", msg);
}

}  // namespace cli
}  // namespace pasillo
