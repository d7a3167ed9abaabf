// The XBee API frame types pasillo uses, encoded into and decoded from frame
// data (API identifier first, multi-byte fields big-endian as on the radio).
#ifndef PASILLO_CORE_LINK_XBEE_API_HPP
#define PASILLO_CORE_LINK_XBEE_API_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/status.hpp"

namespace pasillo {
namespace core {
namespace link {

/// API identifiers (first byte of the frame data).
enum class ApiId : uint8_t {
  kAtCommand = 0x08u,        ///< local AT command
  kTransmitRequest = 0x10u,  ///< transmit RF data to a 64/16-bit destination
  kAtResponse = 0x88u,       ///< local AT command response
  kTransmitStatus = 0x8Bu,   ///< delivery report of a Transmit Request
  kReceivePacket = 0x90u,    ///< RF data received
};

/// 64-bit broadcast address and "16-bit address unknown".
constexpr uint64_t kBroadcast64 = 0x000000000000FFFFull;
constexpr uint16_t kUnknown16 = 0xFFFEu;

/// Transmit Request 0x10: frame id (0 = no status wanted), destination, RF data.
struct TransmitRequest {
  uint8_t frame_id;
  uint64_t destination64;  ///< 64-bit destination (kBroadcast64 for broadcast)
  uint16_t destination16;  ///< 16-bit destination (kUnknown16 when unknown)
  uint8_t broadcast_radius;
  uint8_t options;
  const uint8_t* rf_data;  ///< payload, not owned
  size_t rf_length;        ///< [bytes]
};

/// Receive Packet 0x90: source addresses, options, RF data (points into the frame).
struct ReceivePacket {
  uint64_t source64;
  uint16_t source16;
  uint8_t options;
  const uint8_t* rf_data;
  size_t rf_length;  ///< [bytes]
};

/// Transmit Status 0x8B.
struct TransmitStatus {
  uint8_t frame_id;
  uint16_t destination16;
  uint8_t retries;          ///< transmit retry count reported by the radio
  uint8_t delivery_status;  ///< 0x00 = success
  uint8_t discovery_status;
};

/// AT command 0x08 (two-letter command, optional parameter).
struct AtCommand {
  uint8_t frame_id;
  char command[2];
  const uint8_t* parameter;
  size_t parameter_length;  ///< [bytes]
};

/// AT command response 0x88.
struct AtResponse {
  uint8_t frame_id;
  char command[2];
  uint8_t status;  ///< 0 OK, 1 error, 2 invalid command, 3 invalid parameter
  const uint8_t* data;
  size_t data_length;  ///< [bytes]
};

// Encoders write frame data (not yet framed: see encode_frame) into `out`.
Status encode_transmit_request(const TransmitRequest& msg, uint8_t* out, size_t capacity,
                               size_t* written);
Status encode_receive_packet(const ReceivePacket& msg, uint8_t* out, size_t capacity,
                             size_t* written);
Status encode_transmit_status(const TransmitStatus& msg, uint8_t* out, size_t capacity,
                              size_t* written);
Status encode_at_command(const AtCommand& msg, uint8_t* out, size_t capacity, size_t* written);
Status encode_at_response(const AtResponse& msg, uint8_t* out, size_t capacity, size_t* written);

// Decoders read frame data (API identifier first); kMalformed on a wrong
// identifier or length. Pointers in the result refer into `frame_data`.
Status decode_transmit_request(const uint8_t* frame_data, size_t n, TransmitRequest* out);
Status decode_receive_packet(const uint8_t* frame_data, size_t n, ReceivePacket* out);
Status decode_transmit_status(const uint8_t* frame_data, size_t n, TransmitStatus* out);
Status decode_at_command(const uint8_t* frame_data, size_t n, AtCommand* out);
Status decode_at_response(const uint8_t* frame_data, size_t n, AtResponse* out);

/// RF data carried by a Transmit Request or a Receive Packet (the two frames
/// that carry application messages); kMalformed for any other frame.
Status rf_payload(const uint8_t* frame_data, size_t n, const uint8_t** rf_data, size_t* rf_length);

}  // namespace link
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_LINK_XBEE_API_HPP
