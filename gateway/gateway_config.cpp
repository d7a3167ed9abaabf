// GatewayConfig: its parameter table (ranges, docs; gateway.yaml's layout) and the
// YAML settings file read through it.
#include "gateway/gateway_config.hpp"

#include <stddef.h>
#include <yaml-cpp/yaml.h>

#include "components/common/config/config.hpp"
#include "components/common/config/param_reader.hpp"
#include "components/common/link_key_file.hpp"

namespace pasillo {
namespace gateway {

namespace {

using core::ParamEntry;

const core::ParamChoice kTransportChoices[] = {{"xbee", static_cast<uint32_t>(Transport::kXbee)},
                                               {"uart", static_cast<uint32_t>(Transport::kUart)}};
const core::ParamChoice kApiModeChoices[] = {
    {"1", static_cast<uint32_t>(core::link::ApiMode::kUnescaped)},
    {"2", static_cast<uint32_t>(core::link::ApiMode::kEscaped)}};

const ParamEntry kSerialEntries[] = {
    core::param_enum(PASILLO_PARAM_SLOT(GatewayConfig, baud), config::kSerialBaudChoices, "bit/s",
                     "serial rate of the radio or UART (--baud wins)"),
};
const core::ParamTable kSerialParams = {"GatewayConfig serial", kSerialEntries, 1u, nullptr};

const ParamEntry kXbeeEntries[] = {
    core::param_enum(PASILLO_PARAM_SLOT(GatewayConfig, api_mode), kApiModeChoices, "",
                     "AP of the radio: 1 (no escaping) or 2 (escaped)"),
    core::param(PASILLO_PARAM_SLOT(GatewayConfig, destination64), "", core::unranged(),
                "64-bit address of the firmware's radio (0xFFFF: broadcast; --destination wins)",
                "", core::kParamHex),
    core::param(PASILLO_PARAM_SLOT(GatewayConfig, max_retries), "", core::counts(0u, 10u),
                "re-sends after a failed or missing Transmit Status"),
    core::param(PASILLO_PARAM_SLOT(GatewayConfig, status_timeout_ms), "ms",
                core::counts(10u, 5000u), "wait for a Transmit Status"),
};
const core::ParamTable kXbeeParams = {"GatewayConfig xbee", kXbeeEntries,
                                      sizeof kXbeeEntries / sizeof kXbeeEntries[0], nullptr};

const ParamEntry kTimingEntries[] = {
    core::param(PASILLO_PARAM_SLOT(GatewayConfig, setpoint_period_ms), "ms",
                core::counts(10u, 100u), "re-send of the last set-point (at least 10 Hz)"),
    core::param(PASILLO_PARAM_SLOT(GatewayConfig, heartbeat_period_ms), "ms",
                core::counts(20u, 10000u), "heartbeat period (each echo gives a round-trip time)"),
    core::param(PASILLO_PARAM_SLOT(GatewayConfig, deadline_ms), "ms", core::counts(50u, 10000u),
                "no valid rt/yaw_cmd for this long: neutral set-point and an alarm"),
    core::param(PASILLO_PARAM_SLOT(GatewayConfig, max_command_age_ms), "ms",
                core::counts(0u, 10000u),
                "a command whose scan will be older than this when it reaches the firmware (its "
                "stamp's age on the gateway's clock plus half the measured round trip) steers "
                "nothing: sent as neutral (0: off; the laser's host clock, or one synchronised)"),
    core::param(PASILLO_PARAM_SLOT(GatewayConfig, status_period_ms), "ms",
                core::counts(20u, 10000u), "rt/link_status period"),
    core::param(PASILLO_PARAM_SLOT(GatewayConfig, frame_timeout_ms), "ms", core::counts(5u, 10000u),
                "a partial frame older than this is dropped"),
};
const core::ParamTable kTimingParams = {"GatewayConfig timing", kTimingEntries,
                                        sizeof kTimingEntries / sizeof kTimingEntries[0], nullptr};

const ParamEntry kReconnectEntries[] = {
    core::param(PASILLO_PARAM_SLOT(GatewayConfig, backoff_min_ms), "ms", core::counts(10u, 60000u),
                "first delay before re-opening a lost device"),
    core::param(PASILLO_PARAM_SLOT(GatewayConfig, backoff_max_ms), "ms", core::counts(10u, 60000u),
                "longest delay (doubles each failed attempt), >= min"),
};
const core::ParamTable kReconnectParams = {"GatewayConfig reconnect", kReconnectEntries, 2u,
                                           nullptr};

const ParamEntry kSigningEntries[] = {
    core::param_include(0u, core::link::kSigningParams, "the keys of both ends"),
    core::param_text("state_file", "timestamps reserved ahead across restarts (--signing-state)",
                     "optional"),
};
const core::ParamTable kGatewaySigningParams = {"GatewayConfig signing", kSigningEntries,
                                                sizeof kSigningEntries / sizeof kSigningEntries[0],
                                                nullptr};

core::ConfigCheck gateway_rules(const void* object) {
  const GatewayConfig& c = *static_cast<const GatewayConfig*>(object);
  if (c.backoff_max_ms < c.backoff_min_ms) {
    return core::ConfigCheck::fail("reconnect.backoff_max_ms",
                                   "must be >= reconnect.backoff_min_ms");
  }
  return c.signing.validate();
}

const ParamEntry kGatewayEntries[] = {
    core::param_enum(PASILLO_PARAM_SLOT(GatewayConfig, transport), kTransportChoices, "",
                     "xbee: a local XBee radio (Transmit Status, retries); uart: a direct line"),
    core::param_group("serial", 0u, kSerialParams, "the serial line"),
    core::param_group("xbee", 0u, kXbeeParams, "XBee addressing and retries"),
    core::param_group("timing", 0u, kTimingParams, "set-point, heartbeat and deadline timing"),
    core::param_group("reconnect", 0u, kReconnectParams, "reconnect back-off"),
    core::param_group("signing", offsetof(GatewayConfig, signing), kGatewaySigningParams,
                      "link signing (docs/LINK.md): core::link::kSigningParams + state_file"),
    core::param_group("diagnostics", offsetof(GatewayConfig, diagnostics),
                      diagnostics::kGatewayDiagnosticsParams,
                      "rt/diagnostics thresholds (docs/DIAGNOSTICS.md)"),
};

}  // namespace

const core::ParamTable kGatewayParams = {"GatewayConfig", kGatewayEntries,
                                         sizeof kGatewayEntries / sizeof kGatewayEntries[0],
                                         gateway_rules};

const char* transport_name(Transport transport) {
  const core::ParamEntry* e = core::param_find(kGatewayParams, "transport", nullptr);
  const char* name = core::param_choice_name(*e, static_cast<uint32_t>(transport));
  return name != nullptr ? name : "unknown";
}

bool parse_transport(const std::string& text, Transport* out) {
  const core::ParamEntry* e = core::param_find(kGatewayParams, "transport", nullptr);
  for (uint8_t i = 0; i < e->choice_count; ++i) {
    if (text == e->choices[i].name) {
      *out = static_cast<Transport>(e->choices[i].value);
      return true;
    }
  }
  return false;
}

core::ConfigCheck GatewayConfig::validate() const {
  return core::params_check(kGatewayParams, this);
}

void load_gateway_config(const std::string& path, GatewayConfig* config) {
  GatewayConfig c = *config;
  std::string key_file;
  YAML::Node key_node;
  const YAML::Node root = config::read_params_file(
      path, kGatewayParams, &c,
      [&](const std::string& key, const std::string& text, const YAML::Node& node) {
        if (key == "signing.state_file") {
          c.signing_state_file = config::path_beside(path, text);
        } else {
          key_file = config::path_beside(path, text);
          key_node = node;
        }
      });
  if (!key_file.empty()) {
    std::string error;
    if (!pasillo::load_link_key(key_file, c.signing.key, &error)) {
      config::yaml_fail(path, key_node, "signing.key_file", error);
    }
    c.signing_key_file = key_file;
  } else if (c.signing.enabled) {
    config::yaml_fail(path, config::node_at(root, "signing.enabled"), "signing.key_file",
                      "required when signing.enabled is true (or give --link-key FILE)");
  }
  config::check_params(path, root, kGatewayParams, &c, [](const std::string& field) {
    return field == "signing.key" ? std::string("signing.key_file") : field;
  });
  *config = c;
}

}  // namespace gateway
}  // namespace pasillo
