// GatewayConfig: defaults, ranges and the YAML settings file.
#include "gateway/gateway_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdlib>
#include <set>

#include "components/common/dds/config.hpp"
#include "components/common/link_key_file.hpp"
#include "components/common/serial/serial_port.hpp"
#include "components/common/yaml_section.hpp"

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

using Keys = config::YamlSection;
using config::yaml_fail;

}  // namespace

namespace {

void read_gateway_config(const std::string& path, GatewayConfig* config) {
  const YAML::Node root = config::load_yaml_file(path);
  GatewayConfig c = *config;
  Keys top(root, path, "");
  std::string s;
  YAML::Node where;
  if (top.read_text("transport", &s, &where) && !parse_transport(s, &c.transport)) {
    yaml_fail(path, where, "transport", "expected xbee or uart, got '" + s + "'");
  }
  Keys serial_keys = top.child("serial");
  serial_keys.read_unsigned("baud", &c.baud, 1, 4000000);
  serial_keys.finish();
  Keys xbee = top.child("xbee");
  uint32_t api_mode = static_cast<uint32_t>(c.api_mode);
  xbee.read_unsigned("api_mode", &api_mode, 1, 2);
  c.api_mode = static_cast<core::link::ApiMode>(api_mode);
  xbee.read_unsigned("destination64", &c.destination64, 0, UINT64_MAX);
  xbee.read_unsigned("max_retries", &c.max_retries, 0, 10);
  xbee.read_unsigned("status_timeout_ms", &c.status_timeout_ms, 0, UINT32_MAX);
  xbee.finish();
  Keys timing = top.child("timing");
  timing.read_unsigned("setpoint_period_ms", &c.setpoint_period_ms, 0, UINT32_MAX);
  timing.read_unsigned("heartbeat_period_ms", &c.heartbeat_period_ms, 0, UINT32_MAX);
  timing.read_unsigned("deadline_ms", &c.deadline_ms, 0, UINT32_MAX);
  timing.read_unsigned("status_period_ms", &c.status_period_ms, 0, UINT32_MAX);
  timing.read_unsigned("frame_timeout_ms", &c.frame_timeout_ms, 0, UINT32_MAX);
  timing.finish();
  Keys signing = top.child("signing");
  if (signing.read_text("enabled", &s, &where)) {
    if (s == "true") {
      c.signing.enabled = true;
    } else if (s == "false") {
      c.signing.enabled = false;
    } else {
      yaml_fail(path, where, "signing.enabled", "expected true or false, got '" + s + "'");
    }
  }
  YAML::Node enabled_at = where;
  signing.read_unsigned("link_id", &c.signing.link_id, 0, 255);
  signing.read_unsigned("peer_link_id", &c.signing.peer_link_id, 0, 255);
  if (signing.read_text("state_file", &s, &where)) {
    c.signing_state_file = config::path_beside(path, s);
  }
  if (signing.read_text("key_file", &s, &where)) {
    const std::string key_path = config::path_beside(path, s);
    std::string error;
    if (!pasillo::load_link_key(key_path, c.signing.key, &error)) {
      yaml_fail(path, where, "signing.key_file", error);
    }
    c.signing_key_file = key_path;
  } else if (c.signing.enabled) {
    yaml_fail(path, enabled_at, "signing.key_file",
              "required when signing.enabled is true (or give --link-key FILE)");
  }
  signing.finish();
  Keys reconnect = top.child("reconnect");
  reconnect.read_unsigned("backoff_min_ms", &c.backoff_min_ms, 0, UINT32_MAX);
  reconnect.read_unsigned("backoff_max_ms", &c.backoff_max_ms, 0, UINT32_MAX);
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

}  // namespace

void load_gateway_config(const std::string& path, GatewayConfig* config) {
  try {
    read_gateway_config(path, config);
  } catch (const config::YamlError& e) {
    throw ConfigError(e.what());
  }
}

}  // namespace gateway
}  // namespace pasillo
