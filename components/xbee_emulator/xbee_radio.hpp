// One virtual XBee radio in API mode (1 or 2) as its host sees it over the
// serial line: Transmit Request 0x10 becomes an RF packet to the air (the
// channel decides its fate) answered with Transmit Status 0x8B; RF packets
// from the air come out as Receive Packet 0x90; local AT commands 0x08 (AP,
// SH, SL, MY, ID, CH) are answered with 0x88. No I/O: bytes in, bytes out.
#ifndef PASILLO_COMPONENTS_XBEE_EMULATOR_XBEE_RADIO_HPP
#define PASILLO_COMPONENTS_XBEE_EMULATOR_XBEE_RADIO_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/link/xbee_frame.hpp"

namespace pasillo {
namespace xbee {

/// Transmit Status delivery codes this emulator reports (XBee ZigBee API codes).
constexpr uint8_t kDeliverySuccess = 0x00u;     ///< delivered (and acknowledged, if unicast)
constexpr uint8_t kDeliveryNetworkAck = 0x21u;  ///< lost on the air: no network ACK
constexpr uint8_t kDeliveryNotFound = 0x24u;    ///< no radio with that 64-bit address
constexpr uint8_t kDeliveryTooLarge = 0x74u;    ///< RF data above the payload limit
/// Largest RF payload a Transmit Request may carry [bytes].
constexpr size_t kMaxRfData = 84u;

/// Settings of one radio (AT parameters).
struct RadioConfig {
  uint64_t address64 = 0x0013A20040000001ull;                    ///< SH:SL, the serial number
  uint16_t address16 = 0x0001u;                                  ///< MY
  uint16_t pan_id = 0x3332u;                                     ///< ID
  uint8_t channel = 0x0Cu;                                       ///< CH, 0x0B..0x1A
  core::link::ApiMode api_mode = core::link::ApiMode::kEscaped;  ///< AP
  bool promiscuous = false;  ///< hears every packet on its PAN and channel (a sniffer, the rogue)
};

/// An RF packet handed to the air.
struct RfPacket {
  uint64_t source64;
  uint16_t source16;
  uint64_t destination64;
  uint16_t pan_id;
  uint8_t channel;
  std::vector<uint8_t> data;
};

/// Counters since construction [frames].
struct RadioStats {
  uint32_t frames_good = 0;         ///< host frames with a good checksum
  uint32_t frames_bad = 0;          ///< host frames and bytes rejected by the parser
  uint32_t frames_unsupported = 0;  ///< good frames of an API id the emulator ignores
  uint32_t frames_malformed = 0;    ///< good frames whose fields do not decode
  uint32_t tx_requests = 0;         ///< Transmit Requests from the host
  uint32_t tx_delivered = 0;        ///< of which delivered
  uint32_t tx_failed = 0;           ///< of which reported failed (lost, not found, too large)
  uint32_t rx_delivered = 0;        ///< Receive Packets given to the host
  uint32_t at_commands = 0;         ///< AT commands answered
};

class XbeeRadio {
 public:
  /// Sends an RF packet over the air; returns the delivery status code (kDelivery*).
  using Air = std::function<uint8_t(const RfPacket& packet)>;

  /// A radio with `config`; `air` carries its transmissions.
  XbeeRadio(const RadioConfig& config, Air air);

  /// Bytes from the host at `now_ms` [ms].
  void on_host_bytes(const uint8_t* data, size_t n, uint32_t now_ms);
  /// An RF packet heard on the air: given to the host as a Receive Packet when it is for
  /// this radio (its address or broadcast, or any address when promiscuous; same PAN and
  /// channel); true if it was.
  bool on_air(const RfPacket& packet);
  /// Moves the bytes waiting for the host into *out (appended).
  void take_host_output(std::vector<uint8_t>* out);

  const RadioConfig& config() const { return config_; }
  const RadioStats& stats() const { return stats_; }

 private:
  void on_frame(const uint8_t* frame, size_t n);
  void on_transmit_request(const uint8_t* frame, size_t n);
  void on_at_command(const uint8_t* frame, size_t n);
  void send_frame(const uint8_t* frame_data, size_t n);

  RadioConfig config_;
  Air air_;
  std::unique_ptr<core::link::FrameParser> parser_;
  uint32_t parser_rejects_base_ = 0;
  RadioStats stats_;
  std::vector<uint8_t> host_out_;
};

}  // namespace xbee
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_XBEE_EMULATOR_XBEE_RADIO_HPP
