// Settings of pasillo-gateway: transport, serial line, XBee addressing and
// retries, the set-point / heartbeat / deadline timing and the reconnect
// back-off, with defaults, units and a validate() naming the offending field.
#ifndef PASILLO_GATEWAY_GATEWAY_CONFIG_HPP
#define PASILLO_GATEWAY_GATEWAY_CONFIG_HPP

#include <cstdint>
#include <string>

#include "components/common/diagnostics/diagnostics_params.hpp"
#include "core/common/params.hpp"
#include "core/common/status.hpp"
#include "core/link/message_signing.hpp"
#include "core/link/xbee_frame.hpp"

namespace pasillo {
namespace gateway {

/// How the frames reach the firmware.
enum class Transport : uint8_t {
  kXbee,  ///< through a local XBee radio: Transmit Request with frame ids, Transmit Status, retries
  kUart,  ///< a direct UART to the firmware: the same frames, frame id 0, no status
};
/// "xbee" or "uart" (the choices of kGatewayParams' transport).
const char* transport_name(Transport transport);
/// Parses "xbee" or "uart"; false leaves *out unchanged.
bool parse_transport(const std::string& text, Transport* out);

/// Ranges and docs: kGatewayParams (the layout of deploy/config/gateway.yaml).
struct GatewayConfig {
  Transport transport = Transport::kXbee;                        ///< xbee or uart
  std::string device;                                            ///< serial device (required)
  uint32_t baud = 115200;                                        ///< serial rate [bit/s]
  core::link::ApiMode api_mode = core::link::ApiMode::kEscaped;  ///< AP of the radio (1 or 2)
  uint64_t destination64 = 0x0013A20040000002ull;  ///< the firmware radio's 64-bit address
  uint8_t max_retries = 2;             ///< XBee: re-sends after a failed or missing status
  uint32_t status_timeout_ms = 200;    ///< XBee: wait for a Transmit Status [ms]
  uint32_t setpoint_period_ms = 100;   ///< re-send of the last set-point (>= 10 Hz) [ms]
  uint32_t heartbeat_period_ms = 200;  ///< heartbeat period [ms]
  uint32_t deadline_ms = 300;          ///< no valid command for this long: neutral [ms]
  uint32_t max_command_age_ms = 300;   ///< a command's scan older than this: neutral, 0 off [ms]
  uint32_t status_period_ms = 200;     ///< rt/link_status period [ms]
  uint32_t frame_timeout_ms = 100;     ///< inter-byte timeout of a partial frame [ms]
  uint32_t backoff_min_ms = 200;       ///< first reconnect delay [ms]
  uint32_t backoff_max_ms = 5000;      ///< longest reconnect delay [ms], >= backoff_min_ms
  /// Link signing: off by default; link_id 0 (the gateway), peer_link_id 1 (the firmware).
  core::link::SigningConfig signing;
  std::string signing_key_file;    ///< where signing.key came from (signing.key_file / --link-key)
  std::string signing_state_file;  ///< optional: timestamps reserved ahead, kept across restarts
  diagnostics::GatewayDiagnosticsConfig diagnostics;  ///< rt/diagnostics thresholds

  /// ok, or the first key ("serial.baud", "timing.deadline_ms", ...) out of its range:
  /// kGatewayParams' check.
  core::ConfigCheck validate() const;
};

/// The description of GatewayConfig, as gateway.yaml lays it out (gateway_config.cpp).
extern const core::ParamTable kGatewayParams;

/// Reads a gateway settings file (deploy/config/gateway.yaml) over `config` (keys absent keep
/// their values; signing.key_file is read, relative to the file's directory); throws
/// config::ConfigError "<file>[:<line>]: key '<key>': <reason>".
void load_gateway_config(const std::string& path, GatewayConfig* config);

}  // namespace gateway
}  // namespace pasillo

#endif  // PASILLO_GATEWAY_GATEWAY_CONFIG_HPP
