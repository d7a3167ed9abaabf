// Test helpers: application messages wrapped in XBee frames as the ground
// sends them (0x90 from a radio, 0x10 from a direct-UART gateway), and the
// decoding of what the firmware sent.
#ifndef PASILLO_TESTS_FIRMWARE_LINK_FRAMES_HPP
#define PASILLO_TESTS_FIRMWARE_LINK_FRAMES_HPP

#include <cstdint>
#include <vector>

#include "core/link/messages.hpp"
#include "core/link/xbee_api.hpp"
#include "core/link/xbee_frame.hpp"

namespace pasillo {
namespace firmware {
namespace test {

inline core::link::Message make_setpoint(float yaw_rad, uint16_t sequence = 0) {
  core::link::Message m;
  m.type = core::link::MessageType::kYawSetpoint;
  m.flags = 0;
  m.sequence = sequence;
  m.yaw_setpoint.yaw_rad = yaw_rad;
  m.yaw_setpoint.yaw_rate_limit_rad_s = 3.0f;
  m.yaw_setpoint.stamp_ms = 1234;
  m.yaw_setpoint.situation = 0;
  m.yaw_setpoint.method = 2;
  m.yaw_setpoint.age_ms = 0;  // a new command
  return m;
}

inline core::link::Message make_heartbeat(uint32_t sender_ms) {
  core::link::Message m;
  m.type = core::link::MessageType::kHeartbeat;
  m.flags = 0;
  m.sequence = 0;
  m.heartbeat.sender_ms = sender_ms;
  m.heartbeat.echo_ms = 0;
  return m;
}

inline core::link::Message make_laser_command(core::link::LaserAction action) {
  core::link::Message m;
  m.type = core::link::MessageType::kLaserCommand;
  m.flags = 0;
  m.sequence = 0;
  m.laser_command.action = action;
  return m;
}

/// The message's bytes (RF payload).
inline std::vector<uint8_t> message_bytes(const core::link::Message& m) {
  uint8_t buf[core::link::kMaxRfPayload];
  size_t n = 0;
  core::link::encode_message(m, buf, sizeof(buf), &n);
  return std::vector<uint8_t>(buf, buf + n);
}

/// A framed RF payload: as 0x90 Receive Packet (radio) or 0x10 Transmit Request.
inline std::vector<uint8_t> frame_rf(const std::vector<uint8_t>& rf, bool receive_packet,
                                     core::link::ApiMode mode = core::link::ApiMode::kEscaped) {
  uint8_t data[core::link::kMaxFrameData];
  size_t n = 0;
  if (receive_packet) {
    core::link::ReceivePacket p{0x0013A20040A1B2C3ull, 0x1234, 0x01, rf.data(), rf.size()};
    core::link::encode_receive_packet(p, data, sizeof(data), &n);
  } else {
    core::link::TransmitRequest r{
        0, core::link::kBroadcast64, core::link::kUnknown16, 0, 0, rf.data(), rf.size()};
    core::link::encode_transmit_request(r, data, sizeof(data), &n);
  }
  uint8_t out[core::link::kMaxEncodedFrame];
  size_t written = 0;
  core::link::encode_frame(data, n, mode, out, sizeof(out), &written);
  return std::vector<uint8_t>(out, out + written);
}

inline std::vector<uint8_t> frame_message(
    const core::link::Message& m, bool receive_packet = true,
    core::link::ApiMode mode = core::link::ApiMode::kEscaped) {
  return frame_rf(message_bytes(m), receive_packet, mode);
}

/// A decoded frame the firmware sent.
struct SentFrame {
  core::link::TransmitRequest request;
  bool decoded;
  core::link::Message message;
};

/// Parses everything the firmware wrote: each frame must be a Transmit Request.
inline std::vector<SentFrame> parse_sent(const std::vector<uint8_t>& bytes,
                                         core::link::ApiMode mode = core::link::ApiMode::kEscaped,
                                         uint32_t* rejects = nullptr) {
  std::vector<SentFrame> out;
  core::link::FrameParser parser(mode);
  for (uint8_t b : bytes) {
    if (!parser.feed(b, 0)) continue;
    SentFrame f{};
    if (core::link::decode_transmit_request(parser.data(), parser.size(), &f.request) !=
        core::Status::kOk) {
      continue;
    }
    core::link::MessageReject why;
    f.decoded = core::link::decode_message(f.request.rf_data, f.request.rf_length, &f.message,
                                           &why) == core::Status::kOk;
    f.request.rf_data = nullptr;  // points into the parser
    out.push_back(f);
  }
  if (rejects != nullptr) *rejects = parser.stats().total_rejected();
  return out;
}

}  // namespace test
}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_TESTS_FIRMWARE_LINK_FRAMES_HPP
