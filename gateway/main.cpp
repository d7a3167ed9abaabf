// pasillo-gateway: DDS <-> the F28335 firmware over an XBee radio (API mode 2
// Transmit Requests with delivery status and retries) or a direct UART, until
// SIGINT/SIGTERM. rt/yaw_cmd and rt/laser_cmd in; rt/firmware_telemetry,
// rt/nav_telemetry and rt/link_status out; neutral set-point past the deadline.
// Exit status: 0 after a signal, 2 for a bad option, configuration or profile, 1 otherwise.
#include <memory>
#include <string>

#include "components/common/dds/component_main.hpp"
#include "components/common/dds/logging.hpp"
#include "components/common/link_key_file.hpp"
#include "gateway/gateway_config.hpp"
#include "gateway/gateway_node.hpp"

namespace {
constexpr const char* kName = "pasillo-gateway";
int usage_error(const std::string& message, bool hint) {
  return pasillo::dds::usage_error(kName, message, hint);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "DDS <-> firmware link: rt/yaw_cmd -> YawSetpoint frames (>= 10 Hz, neutral past the "
      "deadline), rt/laser_cmd; rt/firmware_telemetry, rt/nav_telemetry, rt/link_status.",
      kName};
  pasillo::gateway::GatewayConfig config;
  pasillo::dds::NodeOptions node;
  node.name = kName;
  std::string config_path;
  std::string transport;
  std::string destination;
  uint32_t baud = 0;
  std::string link_key;
  std::string signing_state;
  app.add_option("--port", config.device, "serial device of the radio or of the UART")->required();
  app.add_option("--transport", transport, "xbee (default) or uart")
      ->check(CLI::IsMember({"xbee", "uart"}));
  app.add_option("--baud", baud, "serial rate [bit/s] (default 115200)");
  app.add_option("--destination", destination,
                 "XBee: 64-bit address of the firmware's radio, hex (default 0013A20040000002)");
  app.add_option("--config", config_path,
                 "YAML file (deploy/config/gateway.yaml); options on the command line win");
  app.add_option("--link-key", link_key,
                 "sign the link with the per-vehicle key in FILE (64 hex digits, chmod 600); "
                 "overrides signing.key_file");
  app.add_option("--signing-state", signing_state,
                 "keep signing timestamps reserved ahead in FILE across restarts");
  pasillo::dds::add_dds_options(app, node);
  if (auto status = pasillo::dds::parse_options(app, argc, argv, kName)) return *status;
  if (!config_path.empty()) {
    try {
      pasillo::gateway::load_gateway_config(config_path, &config);
    } catch (const pasillo::config::ConfigError& e) {
      return usage_error(e.what(), false);
    }
  }
  if (!transport.empty()) pasillo::gateway::parse_transport(transport, &config.transport);
  if (!link_key.empty()) {
    std::string error;
    if (!pasillo::load_link_key(link_key, config.signing.key, &error)) {
      return usage_error("--link-key " + error, false);
    }
    config.signing.enabled = true;
    config.signing_key_file = link_key;
  }
  if (!signing_state.empty()) config.signing_state_file = signing_state;
  if (app.count("--baud") > 0) config.baud = baud;
  if (!destination.empty()) {
    char* end = nullptr;
    const unsigned long long value = std::strtoull(destination.c_str(), &end, 16);
    if (*end != '\0' || destination.size() > 18 || destination[0] == '-') {
      return usage_error("--destination " + destination + ": not a 64-bit hex address", true);
    }
    config.destination64 = value;
  }
  const pasillo::core::ConfigCheck check = config.validate();
  if (!check.is_ok()) {
    if (std::string(check.field) == "serial.baud") {
      return usage_error("--baud " + std::to_string(config.baud) + ": " + check.reason, true);
    }
    return usage_error(std::string("config: ") + check.field + ": " + check.reason, false);
  }

  auto log = pasillo::dds::make_logger("gateway");
  return pasillo::dds::run_until_signal(kName, log, [&] {
    return std::make_unique<pasillo::gateway::GatewayNode>(config, node, log, config_path);
  });
}
