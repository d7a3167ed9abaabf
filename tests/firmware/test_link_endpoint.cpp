// The link endpoint: frames in -> messages (0x90 and 0x10, API mode 1 and 2),
// every kind of rejection counted, frames out as Transmit Requests.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/link/crc16.hpp"
#include "fake_hal.hpp"
#include "firmware/app/link_endpoint.hpp"
#include "link_frames.hpp"

namespace pasillo {
namespace firmware {
namespace {

namespace link = core::link;
using test::frame_message;
using test::frame_rf;
using test::make_setpoint;
using test::message_bytes;

// Feeds bytes; returns the messages completed.
std::vector<link::Message> feed_all(LinkEndpoint& ep, const std::vector<uint8_t>& bytes,
                                    uint32_t now_ms = 0) {
  std::vector<link::Message> out;
  for (uint8_t b : bytes) {
    link::Message m;
    if (ep.feed(b, now_ms, &m)) out.push_back(m);
  }
  return out;
}

TEST(LinkEndpoint, AcceptsReceivePacketAndTransmitRequest) {
  LinkEndpoint ep{LinkConfig()};
  auto got = feed_all(ep, frame_message(make_setpoint(0.25f, 7), true));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].type, link::MessageType::kYawSetpoint);
  EXPECT_FLOAT_EQ(got[0].yaw_setpoint.yaw_rad, 0.25f);
  EXPECT_EQ(got[0].sequence, 7u);
  got = feed_all(ep, frame_message(make_setpoint(-0.5f), false));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FLOAT_EQ(got[0].yaw_setpoint.yaw_rad, -0.5f);
  got = feed_all(ep, frame_message(test::make_heartbeat(99), true));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].heartbeat.sender_ms, 99u);
  got = feed_all(ep, frame_message(test::make_laser_command(link::LaserAction::kStop), false));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].laser_command.action, link::LaserAction::kStop);
  EXPECT_EQ(ep.stats().messages_good, 4u);
  EXPECT_EQ(ep.stats().bad(), 0u);
}

TEST(LinkEndpoint, ApiModeOneUnescaped) {
  LinkConfig c;
  c.api_mode = link::ApiMode::kUnescaped;
  LinkEndpoint ep{c};
  auto got = feed_all(ep, frame_message(make_setpoint(0.125f), true, link::ApiMode::kUnescaped));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FLOAT_EQ(got[0].yaw_setpoint.yaw_rad, 0.125f);
}

TEST(LinkEndpoint, CorruptedFrameIsCountedAndTheNextGoodOneAccepted) {
  LinkEndpoint ep{LinkConfig()};
  std::vector<uint8_t> bad = frame_message(make_setpoint(0.3f), true);
  bad[bad.size() - 1] ^= 0x01;  // XBee checksum
  EXPECT_TRUE(feed_all(ep, bad).empty());
  EXPECT_EQ(ep.stats().frame_rejects, 1u);
  auto got = feed_all(ep, frame_message(make_setpoint(0.4f), true));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FLOAT_EQ(got[0].yaw_setpoint.yaw_rad, 0.4f);
}

TEST(LinkEndpoint, MessageCrcNanAndUnexpectedTypesAreRejected) {
  LinkEndpoint ep{LinkConfig()};
  // CRC-16 corrupted inside a frame whose XBee checksum is right.
  std::vector<uint8_t> rf = message_bytes(make_setpoint(0.3f));
  rf[rf.size() - 1] ^= 0x40;
  EXPECT_TRUE(feed_all(ep, frame_rf(rf, true)).empty());
  EXPECT_EQ(ep.stats().message_rejects[static_cast<size_t>(link::MessageReject::kCrc)], 1u);
  // A NaN yaw is refused by the codec (kValue): the bytes are patched, the CRC recomputed.
  rf = message_bytes(make_setpoint(0.0f));
  const uint8_t nan_le[4] = {0x00, 0x00, 0xC0, 0x7F};
  for (size_t i = 0; i < 4; ++i) rf[link::kMessageHeaderSize + i] = nan_le[i];
  const uint16_t crc = link::crc16(rf.data(), rf.size() - 2);
  rf[rf.size() - 2] = static_cast<uint8_t>(crc & 0xFFu);
  rf[rf.size() - 1] = static_cast<uint8_t>(crc >> 8);
  EXPECT_TRUE(feed_all(ep, frame_rf(rf, true)).empty());
  EXPECT_EQ(ep.stats().message_rejects[static_cast<size_t>(link::MessageReject::kValue)], 1u);
  // Telemetry is firmware -> ground only.
  link::Message t{};
  t.type = link::MessageType::kFirmwareTelemetry;
  t.firmware_telemetry.mode = link::FirmwareMode::kCompanion;
  t.firmware_telemetry.laser_state = link::LaserStateCode::kSending;
  EXPECT_TRUE(feed_all(ep, frame_message(t, true)).empty());
  EXPECT_EQ(ep.stats().unexpected_messages, 1u);
  EXPECT_EQ(ep.stats().bad(), 3u);
  EXPECT_EQ(ep.stats().messages_good, 0u);
}

TEST(LinkEndpoint, FramesWithoutRfDataAreIgnoredNotBad) {
  LinkEndpoint ep{LinkConfig()};
  uint8_t data[16];
  size_t n = 0;
  link::TransmitStatus st{1, 0xFFFE, 0, 0, 0};
  ASSERT_EQ(link::encode_transmit_status(st, data, sizeof(data), &n), core::Status::kOk);
  uint8_t framed[64];
  size_t fn = 0;
  ASSERT_EQ(link::encode_frame(data, n, link::ApiMode::kEscaped, framed, sizeof(framed), &fn),
            core::Status::kOk);
  EXPECT_TRUE(feed_all(ep, std::vector<uint8_t>(framed, framed + fn)).empty());
  EXPECT_EQ(ep.stats().ignored_frames, 1u);
  EXPECT_EQ(ep.stats().bad(), 0u);
}

TEST(LinkEndpoint, PartialFrameDroppedAfterTimeout) {
  LinkEndpoint ep{LinkConfig()};  // 100 ms
  std::vector<uint8_t> f = frame_message(make_setpoint(0.2f), true);
  std::vector<uint8_t> half(f.begin(), f.begin() + 6);
  EXPECT_TRUE(feed_all(ep, half, 0).empty());
  ep.poll(500);
  EXPECT_EQ(ep.stats().frame_rejects, 1u);
  auto got = feed_all(ep, f, 600);
  EXPECT_EQ(got.size(), 1u);
}

TEST(LinkEndpoint, SendsTransmitRequestsToTheGroundWithSequenceNumbers) {
  LinkConfig c;
  c.ground_address64 = 0x0013A20040ABCDEFull;
  LinkEndpoint ep{c};
  test::FakeSci sci;
  sci.write_limit = 5;  // the SCI takes 5 bytes per call: flush loops
  ASSERT_TRUE(ep.send(test::make_heartbeat(11)));
  ASSERT_TRUE(ep.send(test::make_heartbeat(12)));
  EXPECT_GT(ep.pending(), 0u);
  while (ep.pending() > 0u) ASSERT_GT(ep.flush(sci), 0u);
  uint32_t rejects = 99;
  const auto sent = test::parse_sent(sci.tx, link::ApiMode::kEscaped, &rejects);
  EXPECT_EQ(rejects, 0u);
  ASSERT_EQ(sent.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(sent[i].request.frame_id, 0u);
    EXPECT_EQ(sent[i].request.destination64, 0x0013A20040ABCDEFull);
    EXPECT_EQ(sent[i].request.destination16, link::kUnknown16);
    ASSERT_TRUE(sent[i].decoded);
    EXPECT_EQ(sent[i].message.sequence, i);
    EXPECT_EQ(sent[i].message.heartbeat.sender_ms, 11u + i);
  }
  EXPECT_EQ(ep.stats().tx_messages, 2u);
}

TEST(LinkEndpoint, FullQueueDropsAndCounts) {
  LinkEndpoint ep{LinkConfig()};
  int accepted = 0;
  for (int i = 0; i < 100; ++i) accepted += ep.send(test::make_heartbeat(1)) ? 1 : 0;
  EXPECT_GT(accepted, 5);
  EXPECT_LT(accepted, 100);
  EXPECT_EQ(ep.stats().tx_dropped, static_cast<uint32_t>(100 - accepted));
  EXPECT_LE(ep.pending(), kLinkTxQueueBytes);
}

TEST(LinkConfigValidate, NamesTheField) {
  LinkConfig c;
  EXPECT_TRUE(c.validate().is_ok());
  c.frame_timeout_ms = 1;
  EXPECT_STREQ(c.validate().field, "link.frame_timeout_ms");
  c = LinkConfig();
  c.telemetry_period_ms = 0;
  EXPECT_STREQ(c.validate().field, "link.telemetry_period_ms");
}

}  // namespace
}  // namespace firmware
}  // namespace pasillo
