// GatewayConfig: defaults, ranges and the YAML settings file.
#include "gateway/gateway_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdlib>
#include <set>

#include "components/common/dds/config.hpp"
#include "components/common/link_key_file.hpp"
#include "components/common/serial/serial_port.hpp"

namespace pasillo {
namespace gateway {

const char* transport_name(Transport transport) {
  return transport == Transport::kXbee ? "xbee" : "uart";
}

bool parse_transport(const std::string& text, Transport* out) {
  if (text == "xbee") {
    *out = Transport::kXbee;
  } else if (text == "uart") {
    *out = Transport::kUart;
  } else {
    return false;
  }
  return true;
}

core::ConfigCheck GatewayConfig::validate() const {
  using core::ConfigCheck;
  if (!serial::is_supported_baud(baud)) {
    return ConfigCheck::fail("baud",
                             "must be one of 19200, 38400, 57600, 115200, 230400, 250000, 500000, "
                             "750000");
  }
  if (max_retries > 10) return ConfigCheck::fail("max_retries", "must be in 0..10");
  if (status_timeout_ms < 10 || status_timeout_ms > 5000) {
    return ConfigCheck::fail("status_timeout_ms", "must be in 10..5000");
  }
  if (setpoint_period_ms < 10 || setpoint_period_ms > 100) {
    return ConfigCheck::fail("setpoint_period_ms", "must be in 10..100 (at least 10 Hz)");
  }
  if (heartbeat_period_ms < 20 || heartbeat_period_ms > 10000) {
    return ConfigCheck::fail("heartbeat_period_ms", "must be in 20..10000");
  }
  if (deadline_ms < 50 || deadline_ms > 10000) {
    return ConfigCheck::fail("deadline_ms", "must be in 50..10000");
  }
  if (status_period_ms < 20 || status_period_ms > 10000) {
    return ConfigCheck::fail("status_period_ms", "must be in 20..10000");
  }
  if (frame_timeout_ms < 5 || frame_timeout_ms > 10000) {
    return ConfigCheck::fail("frame_timeout_ms", "must be in 5..10000");
  }
  if (backoff_min_ms < 10 || backoff_min_ms > 60000) {
    return ConfigCheck::fail("backoff_min_ms", "must be in 10..60000");
  }
  if (backoff_max_ms < backoff_min_ms || backoff_max_ms > 60000) {
    return ConfigCheck::fail("backoff_max_ms", "must be in backoff_min_ms..60000");
  }
  return signing.validate();
}

namespace {

using dds::ConfigError;

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& key,
                       const std::string& reason) {
  const YAML::Mark mark = node.Mark();
  const std::string where = mark.line < 0 ? file : file + ":" + std::to_string(mark.line + 1);
  throw ConfigError(where + ": key '" + key + "': " + reason);
}

// One mapping of the file: reads known keys, finish() rejects the others.
class Keys {
 public:
  Keys(const YAML::Node& node, const std::string& file, const std::string& prefix)
      : node_(node), file_(file), prefix_(prefix) {
    if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
      fail(file_, node_, prefix_.empty() ? "(top level)" : prefix_.substr(0, prefix_.size() - 1),
           "expected a mapping of keys to values");
    }
  }
  Keys child(const char* key) {
    known_.insert(key);
    return Keys(present() ? node_[key] : YAML::Node(YAML::NodeType::Undefined), file_,
                prefix_ + key + ".");
  }
  // The scalar text of key, false when absent.
  bool text(const char* key, std::string* out, YAML::Node* where) {
    known_.insert(key);
    if (!present()) return false;
    const YAML::Node v = node_[key];
    if (!v.IsDefined()) return false;
    if (!v.IsScalar()) fail(file_, v, prefix_ + key, "expected a single value");
    *out = v.Scalar();
    *where = v;
    return true;
  }
  // An unsigned integer in lo..hi (decimal, or hex with 0x).
  template <class T>
  void number(const char* key, T* out, uint64_t lo, uint64_t hi) {
    std::string s;
    YAML::Node v;
    if (!text(key, &s, &v)) return;
    errno = 0;
    char* end = nullptr;
    const unsigned long long value = std::strtoull(s.c_str(), &end, 0);
    if (s.empty() || s[0] == '-' || errno != 0 || *end != '\0' || value < lo || value > hi) {
      fail(file_, v, prefix_ + key,
           "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got '" +
               s + "'");
    }
    *out = static_cast<T>(value);
  }
  void finish() const {
    if (!present()) return;
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (known_.count(key) == 0) fail(file_, kv.first, prefix_ + key, "unknown key");
    }
  }

 private:
  bool present() const { return node_.IsDefined() && node_.IsMap(); }
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> known_;
};

}  // namespace

void load_gateway_config(const std::string& path, GatewayConfig* config) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot read the file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  GatewayConfig c = *config;
  Keys top(root, path, "");
  std::string s;
  YAML::Node where;
  if (top.text("transport", &s, &where) && !parse_transport(s, &c.transport)) {
    fail(path, where, "transport", "expected xbee or uart, got '" + s + "'");
  }
  Keys serial_keys = top.child("serial");
  serial_keys.number("baud", &c.baud, 1, 4000000);
  serial_keys.finish();
  Keys xbee = top.child("xbee");
  uint32_t api_mode = static_cast<uint32_t>(c.api_mode);
  xbee.number("api_mode", &api_mode, 1, 2);
  c.api_mode = static_cast<core::link::ApiMode>(api_mode);
  xbee.number("destination64", &c.destination64, 0, UINT64_MAX);
  xbee.number("max_retries", &c.max_retries, 0, 10);
  xbee.number("status_timeout_ms", &c.status_timeout_ms, 0, UINT32_MAX);
  xbee.finish();
  Keys timing = top.child("timing");
  timing.number("setpoint_period_ms", &c.setpoint_period_ms, 0, UINT32_MAX);
  timing.number("heartbeat_period_ms", &c.heartbeat_period_ms, 0, UINT32_MAX);
  timing.number("deadline_ms", &c.deadline_ms, 0, UINT32_MAX);
  timing.number("status_period_ms", &c.status_period_ms, 0, UINT32_MAX);
  timing.number("frame_timeout_ms", &c.frame_timeout_ms, 0, UINT32_MAX);
  timing.finish();
  Keys signing = top.child("signing");
  if (signing.text("enabled", &s, &where)) {
    if (s == "true") {
      c.signing.enabled = true;
    } else if (s == "false") {
      c.signing.enabled = false;
    } else {
      fail(path, where, "signing.enabled", "expected true or false, got '" + s + "'");
    }
  }
  YAML::Node enabled_at = where;
  signing.number("link_id", &c.signing.link_id, 0, 255);
  signing.number("peer_link_id", &c.signing.peer_link_id, 0, 255);
  const std::string dir =
      path.find('/') == std::string::npos ? std::string() : path.substr(0, path.rfind('/') + 1);
  if (signing.text("state_file", &s, &where)) {
    c.signing_state_file = (s.empty() || s[0] == '/') ? s : dir + s;
  }
  if (signing.text("key_file", &s, &where)) {
    const std::string key_path = (s.empty() || s[0] == '/') ? s : dir + s;
    std::string error;
    if (!pasillo::load_link_key(key_path, c.signing.key, &error)) {
      fail(path, where, "signing.key_file", error);
    }
    c.signing_key_file = key_path;
  } else if (c.signing.enabled) {
    fail(path, enabled_at, "signing.key_file",
         "required when signing.enabled is true (or give --link-key FILE)");
  }
  signing.finish();
  Keys reconnect = top.child("reconnect");
  reconnect.number("backoff_min_ms", &c.backoff_min_ms, 0, UINT32_MAX);
  reconnect.number("backoff_max_ms", &c.backoff_max_ms, 0, UINT32_MAX);
  reconnect.finish();
  top.finish();
  const core::ConfigCheck check = c.validate();
  if (!check.is_ok()) {
    static const struct {
      const char* field;
      const char* key;
    } kKeys[] = {{"baud", "serial.baud"},
                 {"max_retries", "xbee.max_retries"},
                 {"status_timeout_ms", "xbee.status_timeout_ms"},
                 {"backoff_min_ms", "reconnect.backoff_min_ms"},
                 {"backoff_max_ms", "reconnect.backoff_max_ms"},
                 {"signing.key", "signing.key_file"},
                 {"signing.peer_link_id", "signing.peer_link_id"}};
    std::string key = std::string("timing.") + check.field;
    for (const auto& k : kKeys) {
      if (std::string(k.field) == check.field) key = k.key;
    }
    throw ConfigError(path + ": key '" + key + "': " + check.reason);
  }
  *config = c;
}

}  // namespace gateway
}  // namespace pasillo
