// Application messages: byte layout (golden bytes), size limits, every
// rejection reason, and the worked example of docs/LINK.md.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "core/link/crc16.hpp"
#include "samples.hpp"

using namespace link_test;

namespace {

using plink::MessageReject;

/// header + payload with a correct CRC appended (as a peer would send it).
std::vector<uint8_t> with_crc(std::vector<uint8_t> body) {
  const uint16_t crc = plink::crc16(body.data(), body.size());
  body.push_back(static_cast<uint8_t>(crc & 0xFFu));
  body.push_back(static_cast<uint8_t>(crc >> 8));
  return body;
}

MessageReject reject_of(const std::vector<uint8_t>& bytes, Status expected = Status::kMalformed) {
  plink::Message m{};
  MessageReject why = MessageReject::kTooShort;
  EXPECT_EQ(plink::decode_message(bytes.data(), bytes.size(), &m, &why), expected);
  return why;
}

TEST(Messages, GoldenLayoutLittleEndian) {
  const auto msgs = sample_messages(false);
  // YawSetpoint: seq 0x0102, 0.25f = 0x3E800000, 1.5f = 0x3FC00000, 123456 = 0x0001E240,
  // age 40 ms.
  const auto y = encode(msgs[0]);
  ASSERT_EQ(y.size(), 24u);
  EXPECT_EQ(to_hex(y.data(), 22),
            "02 00 01 02 01 10 00 00 80 3E 00 00 C0 3F 40 E2 01 00 02 02 28 00");
  const uint16_t crc = plink::crc16(y.data(), 22);
  EXPECT_EQ(crc, 0xE644u);  // CRC-16/CCITT-FALSE computed apart (Python, bit by bit)
  EXPECT_EQ(y[22], crc & 0xFFu);
  EXPECT_EQ(y[23], crc >> 8);
  // Heartbeat: 5000 = 0x1388, 4990 = 0x137E.
  EXPECT_EQ(to_hex(encode(msgs[1]).data(), 14), "02 00 02 03 01 08 88 13 00 00 7E 13 00 00");
  EXPECT_EQ(to_hex(encode(msgs[2]).data(), 7), "02 00 03 07 00 01 02");
  // Telemetry: mode 1, state 2, flags 3, 1500 = 0x05DC, 65535, 3, 100000 = 0x186A0, 12, 3600000 =
  // 0x36EE80.
  EXPECT_EQ(to_hex(encode(msgs[3]).data(), 27),
            "02 00 04 08 00 15 01 02 03 DC 05 FF FF 03 00 A0 86 01 00 0C 00 00 00 80 EE 36 00");
  // NavSummary: -0.5f = 0xBF000000, 0.1f = 0x3DCCCCCD, 1.0f = 0x3F800000, 850 = 0x0352,
  // situation 5, method 1 (potential).
  EXPECT_EQ(to_hex(encode(msgs[4]).data(), 22),
            "02 00 05 09 00 10 00 00 00 BF CD CC CC 3D 00 00 80 3F 52 03 05 01");
}

TEST(Messages, EveryTypeFitsTheRfPayload) {
  const size_t expected_sizes[] = {24u, 16u, 9u, 29u, 24u, 69u};
  size_t i = 0;
  for (const auto& m : sample_messages(true)) {
    const auto bytes = encode(m);
    EXPECT_EQ(bytes.size(), expected_sizes[i++]);
    EXPECT_LE(bytes.size(), plink::kMaxRfPayload);
    plink::Message back{};
    MessageReject why{};
    ASSERT_EQ(plink::decode_message(bytes.data(), bytes.size(), &back, &why), Status::kOk);
    expect_same(m, back);
  }
}

TEST(Messages, NavObstaclesGoldenLayoutAndLengthRule) {
  plink::Message m = make(plink::MessageType::kNavObstacles, 0x0304);
  m.nav_obstacles.count = 2;
  m.nav_obstacles.point[0] = plink::ObstaclePoint{250, -1};    // 0x00FA, 0xFFFF
  m.nav_obstacles.point[1] = plink::ObstaclePoint{-300, 128};  // 0xFED4, 0x0080
  const auto bytes = encode(m);
  ASSERT_EQ(bytes.size(), 6u + 9u + 2u);  // 1 + 2 * 4 payload bytes
  EXPECT_EQ(to_hex(bytes.data(), 15), "02 00 06 04 03 09 02 FA 00 FF FF D4 FE 80 00");
  plink::Message back{};
  MessageReject why{};
  ASSERT_EQ(plink::decode_message(bytes.data(), bytes.size(), &back, &why), Status::kOk);
  expect_same(m, back);
  // No points is a valid scan with nothing inside R.
  m.nav_obstacles.count = 0;
  EXPECT_EQ(encode(m).size(), 9u);
  // A count that disagrees with the length, or above 15, is rejected.
  EXPECT_EQ(reject_of(with_crc({plink::kProtocolVersion, 0, 6, 0, 0, 5, 2, 1, 2, 3, 4})),
            MessageReject::kLength);
  std::vector<uint8_t> big = {plink::kProtocolVersion, 0, 6, 0, 0, 65, 16};
  big.resize(6 + 65, 0);
  EXPECT_EQ(reject_of(with_crc(big)), MessageReject::kLength);
  m.nav_obstacles.count = 16;
  uint8_t out[plink::kMaxRfPayload];
  size_t n = 0;
  EXPECT_EQ(plink::encode_message(m, out, sizeof(out), &n), Status::kInvalidArgument);
}

TEST(Messages, EncoderRejectsBadValuesAndSmallBuffers) {
  auto m = sample_messages(false)[0];
  uint8_t out[plink::kMaxRfPayload];
  size_t n = 7;
  EXPECT_EQ(plink::encode_message(m, out, 21, &n), Status::kBufferTooSmall);
  EXPECT_EQ(n, 0u);
  m.yaw_setpoint.yaw_rad = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(plink::encode_message(m, out, sizeof(out), &n), Status::kInvalidArgument);
  m = sample_messages(false)[4];
  m.nav_summary.confidence = 1.5f;
  EXPECT_EQ(plink::encode_message(m, out, sizeof(out), &n), Status::kInvalidArgument);
}

TEST(Messages, EveryRejectionReason) {
  const auto good = encode(sample_messages(false)[0]);
  std::vector<uint8_t> body(good.begin(), good.end() - 2);

  EXPECT_EQ(reject_of(std::vector<uint8_t>(good.begin(), good.begin() + 7)),
            MessageReject::kTooShort);
  auto v = body;
  v[0] = 1;  // the layout before YawSetpoint.age_ms
  EXPECT_EQ(reject_of(with_crc(v)), MessageReject::kVersion);
  auto c = good;
  c[10] ^= 0x01;
  EXPECT_EQ(reject_of(c, Status::kChecksum), MessageReject::kCrc);
  c = good;
  c.push_back(0);  // one byte more than the length byte says
  EXPECT_EQ(reject_of(c), MessageReject::kLength);
  v = body;
  v[2] = 9;
  EXPECT_EQ(reject_of(with_crc(v)), MessageReject::kUnknownType);
  v = body;
  v[2] = 0;
  EXPECT_EQ(reject_of(with_crc(v)), MessageReject::kUnknownType);
  v = body;
  v.pop_back();
  v[5] = 15;  // consistent length byte, but a YawSetpoint payload is 16 bytes
  EXPECT_EQ(reject_of(with_crc(v)), MessageReject::kLength);

  // Values: NaN and inf floats, enum codes out of range, unknown flag bits.
  struct Case {
    size_t message;
    size_t offset;  // into the whole message
    std::vector<uint8_t> bytes;
  };
  const std::vector<Case> cases = {
      {0, 6, {0x00, 0x00, 0xC0, 0x7F}},   // yaw NaN
      {0, 10, {0x00, 0x00, 0x80, 0x7F}},  // rate +inf
      {0, 18, {6}},                       // situation
      {0, 19, {3}},                       // method
      {2, 6, {3}},                        // laser action
      {3, 6, {2}},                        // firmware mode
      {3, 7, {3}},                        // laser state
      {3, 8, {0x04}},                     // unknown telemetry flag
      {4, 6, {0x00, 0x00, 0x80, 0xFF}},   // axis -inf
      {4, 14, {0x00, 0x00, 0xC0, 0x3F}},  // confidence 1.5
      {4, 14, {0x00, 0x00, 0x80, 0xBF}},  // confidence -1
      {4, 20, {6}},                       // situation
  };
  const auto msgs = sample_messages(false);
  for (const Case& k : cases) {
    SCOPED_TRACE(k.offset);
    auto bytes = encode(msgs[k.message]);
    bytes.resize(bytes.size() - 2);
    for (size_t i = 0; i < k.bytes.size(); ++i) bytes[k.offset + i] = k.bytes[i];
    EXPECT_EQ(reject_of(with_crc(bytes)), MessageReject::kValue);
  }
  EXPECT_STREQ(plink::message_reject_name(MessageReject::kCrc), "crc");
  std::vector<std::string> names;
  for (size_t i = 0; i < plink::kMessageRejectCount; ++i) {
    names.emplace_back(plink::message_reject_name(static_cast<MessageReject>(i)));
  }
  EXPECT_EQ(names,
            (std::vector<std::string>{"too_short", "version", "crc", "unknown_type", "length",
                                      "value", "unsigned", "unknown_link", "bad_tag", "replay"}));
}

TEST(Messages, FlagsPassThroughAndBitZeroMeansSigned) {
  auto m = sample_messages(false)[1];
  m.flags = 0x02;  // other bits: carried, not interpreted
  const auto bytes = encode(m);
  EXPECT_EQ(bytes[1], 0x02u);
  plink::Message back{};
  MessageReject why{};
  ASSERT_EQ(plink::decode_message(bytes.data(), bytes.size(), &back, &why), Status::kOk);
  EXPECT_EQ(back.flags, 0x02u);
  // bit 0 is the signed layout: only core/link/message_signing.hpp writes it.
  m.flags = plink::kMessageFlagSigned;
  uint8_t out[plink::kMaxRfPayload];
  size_t n = 1;
  EXPECT_EQ(plink::encode_message(m, out, sizeof(out), &n), Status::kInvalidArgument);
  EXPECT_EQ(n, 0u);
  // An unsigned layout with bit 0 set is 15 bytes short of a signed one.
  auto forged = bytes;
  forged[1] = 0x01;
  const uint16_t crc = plink::crc16(forged.data(), forged.size() - 2);
  forged[forged.size() - 2] = static_cast<uint8_t>(crc & 0xFFu);
  forged[forged.size() - 1] = static_cast<uint8_t>(crc >> 8);
  EXPECT_EQ(reject_of(forged), MessageReject::kLength);
}

// The worked example of docs/LINK.md: one YawSetpoint in a 0x10 frame, API mode 2.
TEST(Messages, WorkedExampleOfLinkDoc) {
  plink::Message m = make(plink::MessageType::kYawSetpoint, 0x007E);
  m.yaw_setpoint.yaw_rad = 0.5f;
  m.yaw_setpoint.yaw_rate_limit_rad_s = 1.0f;
  m.yaw_setpoint.stamp_ms = 123456u;
  m.yaw_setpoint.situation = 2;  // gap
  m.yaw_setpoint.method = 2;     // nd
  m.yaw_setpoint.age_ms = 100u;  // a re-send, 100 ms after the gateway took the command
  const auto rf = encode(m);
  plink::TransmitRequest tx{};
  tx.frame_id = 0x01;
  tx.destination64 = 0x0013A20040522BAAull;
  tx.destination16 = plink::kUnknown16;
  tx.broadcast_radius = 0;
  tx.options = 0;
  tx.rf_data = rf.data();
  tx.rf_length = rf.size();
  std::vector<uint8_t> data(64);
  size_t n = 0;
  ASSERT_EQ(plink::encode_transmit_request(tx, data.data(), data.size(), &n), Status::kOk);
  data.resize(n);
  const auto wire = frame(data, plink::ApiMode::kEscaped);
  // And back: the parser gives the frame data, the message decodes to the same fields.
  plink::FrameParser p(plink::ApiMode::kEscaped);
  const auto frames = feed_all(&p, wire);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0], data);
  plink::Message back{};
  plink::MessageReject why{};
  ASSERT_EQ(plink::decode_message(frames[0].data() + 14, frames[0].size() - 14, &back, &why),
            Status::kOk);
  expect_same(m, back);
  EXPECT_EQ(to_hex(rf), "02 00 01 7E 00 10 00 00 00 3F 00 00 80 3F 40 E2 01 00 02 02 64 00 61 77");
  EXPECT_EQ(
      to_hex(data),
      "10 01 00 13 A2 00 40 52 2B AA FF FE 00 00 02 00 01 7E 00 10 00 00 00 3F 00 00 80 3F 40 E2 "
      "01 00 02 02 64 00 61 77");
  EXPECT_EQ(to_hex(wire),
            "7E 00 26 10 01 00 7D 33 A2 00 40 52 2B AA FF FE 00 00 02 00 01 7D 5E 00 10 00 00 00 "
            "3F 00 00 80 3F 40 E2 01 00 02 02 64 00 61 77 E3");
}

}  // namespace
