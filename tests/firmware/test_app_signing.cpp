// The app with link signing on, over a fake HAL: only authentic, fresh
// set-points, heartbeats and laser commands from the ground's link id act;
// unsigned, wrongly signed, flipped, replayed and foreign-link messages are
// counted by reason (and in FirmwareTelemetry.frames_bad) and never move the
// pulse or keep the failsafe away; everything the firmware sends is signed.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/link/crc16.hpp"
#include "core/link/message_signing.hpp"
#include "fake_hal.hpp"
#include "firmware/app/app.hpp"
#include "link_frames.hpp"

namespace pasillo {
namespace firmware {
namespace {

namespace link = core::link;
using test::frame_rf;
using test::make_setpoint;
using test::message_bytes;

link::SigningConfig signing(uint8_t seed, uint8_t link_id, uint8_t peer) {
  link::SigningConfig c;
  c.enabled = true;
  for (size_t i = 0; i < link::kLinkKeySize; ++i) c.key[i] = static_cast<uint8_t>(seed * 7 + i);
  c.link_id = link_id;
  c.peer_link_id = peer;
  return c;
}

std::vector<uint8_t> sign(link::LinkSigner& s, const link::Message& m, uint64_t clock) {
  const std::vector<uint8_t> plain = message_bytes(m);
  uint8_t out[link::kMaxRfPayload];
  size_t n = 0;
  EXPECT_EQ(s.sign(plain.data(), plain.size(), clock, out, sizeof(out), &n), core::Status::kOk);
  return std::vector<uint8_t>(out, out + n);
}

size_t rejects(const App& app, link::MessageReject r) {
  return app.link_stats().message_rejects[static_cast<size_t>(r)];
}

class FirmwareSignedApp : public ::testing::Test {
 protected:
  void SetUp() override {
    config_.signing = signing(1, 1, 0);
    hal_ = board_.hal();
    app_.reset(new App(config_, hal_));
    ASSERT_TRUE(app_->start().is_ok());
  }
  void inject_rf(const std::vector<uint8_t>& rf) {
    board_.link.inject(frame_rf(rf, true));
    board_.clock.advance_ms(10);
    app_->step();
  }
  /// A genuine signed message; the ground clock advances 10 ms (1000 units) each time.
  std::vector<uint8_t> genuine(const link::Message& m) {
    ground_clock_ += 1000u;
    return sign(ground_, m, ground_clock_);
  }
  uint16_t pulse_of(float yaw_rad) const { return yaw_to_pulse_us(config_.pwm, yaw_rad); }
  /// The RF payloads of every frame the firmware sent.
  std::vector<std::vector<uint8_t>> sent_rf() {
    std::vector<std::vector<uint8_t>> out;
    link::FrameParser parser(link::ApiMode::kEscaped);
    for (uint8_t b : board_.link.take_tx()) {
      if (!parser.feed(b, 0)) continue;
      link::TransmitRequest r{};
      if (link::decode_transmit_request(parser.data(), parser.size(), &r) != core::Status::kOk) {
        continue;
      }
      out.emplace_back(r.rf_data, r.rf_data + r.rf_length);
    }
    return out;
  }

  test::FakeBoard board_;
  hal::Hal hal_{};
  FirmwareConfig config_;
  std::unique_ptr<App> app_;
  link::LinkSigner ground_{signing(1, 0, 1)};
  uint64_t ground_clock_ = 5000000u;
};

TEST_F(FirmwareSignedApp, GenuineSetpointsDriveThePulse) {
  inject_rf(genuine(make_setpoint(0.4f)));
  const uint16_t driven = app_->status().pulse_us;
  EXPECT_EQ(driven, pulse_of(0.4f));
  EXPECT_NE(driven, config_.pwm.neutral_us);
  EXPECT_EQ(app_->link_stats().messages_good, 1u);
  EXPECT_EQ(app_->link_stats().bad(), 0u);
}

TEST_F(FirmwareSignedApp, RogueMessagesNeverMoveThePulseAndAreCountedByReason) {
  inject_rf(genuine(make_setpoint(0.4f)));
  const std::vector<uint8_t> captured = genuine(make_setpoint(0.2f));
  inject_rf(captured);
  ASSERT_EQ(app_->status().pulse_us, pulse_of(0.2f));
  inject_rf(genuine(make_setpoint(0.4f)));
  ASSERT_EQ(app_->status().pulse_us, pulse_of(0.4f));

  link::LinkSigner wrong_key(signing(2, 0, 1));
  link::LinkSigner wrong_link(signing(1, 5, 1));
  inject_rf(message_bytes(make_setpoint(-0.8f)));                             // unsigned
  inject_rf(sign(wrong_key, make_setpoint(-0.8f), ground_clock_ + 99999u));   // wrong key
  inject_rf(sign(wrong_link, make_setpoint(-0.8f), ground_clock_ + 99999u));  // other link id
  std::vector<uint8_t> flipped = genuine(make_setpoint(-0.8f));
  flipped[flipped.size() - 3] ^= 0x01u;  // last tag byte
  const uint16_t crc = core::link::crc16(flipped.data(), flipped.size() - 2);
  flipped[flipped.size() - 2] = static_cast<uint8_t>(crc & 0xFFu);
  flipped[flipped.size() - 1] = static_cast<uint8_t>(crc >> 8);
  inject_rf(flipped);
  inject_rf(captured);  // replay of a genuine 0.2 rad set-point
  EXPECT_EQ(app_->status().pulse_us, pulse_of(0.4f));
  EXPECT_EQ(rejects(*app_, link::MessageReject::kUnsigned), 1u);
  EXPECT_EQ(rejects(*app_, link::MessageReject::kBadTag), 2u);
  EXPECT_EQ(rejects(*app_, link::MessageReject::kUnknownLink), 1u);
  EXPECT_EQ(rejects(*app_, link::MessageReject::kReplay), 1u);
  EXPECT_EQ(app_->link_stats().bad(), 5u);
  EXPECT_EQ(app_->link_stats().messages_good, 3u);

  // FirmwareTelemetry carries them in frames_bad.
  board_.link.take_tx();
  board_.clock.advance_ms(config_.link.telemetry_period_ms);
  app_->step();
  link::LinkSigner ground_rx(signing(1, 0, 1));
  bool seen = false;
  for (const auto& rf : sent_rf()) {
    link::Message m{};
    link::MessageReject why = link::MessageReject::kTooShort;
    ASSERT_EQ(link::decode_message(rf.data(), rf.size(), &m, &why), core::Status::kOk);
    if (m.type != link::MessageType::kFirmwareTelemetry) continue;
    EXPECT_EQ(m.firmware_telemetry.frames_bad, 5u);
    seen = true;
  }
  EXPECT_TRUE(seen);
}

TEST_F(FirmwareSignedApp, UnsignedHeartbeatsAndLaserCommandsAreIgnored) {
  inject_rf(message_bytes(test::make_heartbeat(42)));
  inject_rf(message_bytes(test::make_laser_command(link::LaserAction::kStop)));
  EXPECT_EQ(app_->status().laser_state, link::LaserStateCode::kSending);
  for (const auto& rf : sent_rf()) {
    link::Message m{};
    link::MessageReject why = link::MessageReject::kTooShort;
    ASSERT_EQ(link::decode_message(rf.data(), rf.size(), &m, &why), core::Status::kOk);
    EXPECT_NE(m.type, link::MessageType::kHeartbeat);  // no reply to a forged heartbeat
  }
  EXPECT_EQ(rejects(*app_, link::MessageReject::kUnsigned), 2u);
  inject_rf(genuine(test::make_laser_command(link::LaserAction::kStop)));
  EXPECT_EQ(app_->status().laser_state, link::LaserStateCode::kStopped);
}

TEST_F(FirmwareSignedApp, RogueSetpointsDoNotHoldOffTheFailsafe) {
  inject_rf(genuine(make_setpoint(0.4f)));
  ASSERT_EQ(app_->status().pulse_us, pulse_of(0.4f));
  // Only forged set-points for twice the timeout: the output falls back to neutral.
  for (uint32_t t = 0; t < 2 * config_.failsafe.timeout_ms; t += 10) {
    inject_rf(message_bytes(make_setpoint(0.4f)));
  }
  EXPECT_EQ(app_->status().pulse_us, config_.pwm.neutral_us);
  EXPECT_NE(app_->status().flags & link::kTelemetryFailsafe, 0u);
  inject_rf(genuine(make_setpoint(-0.2f)));
  EXPECT_EQ(app_->status().pulse_us, pulse_of(-0.2f));
}

TEST_F(FirmwareSignedApp, EverythingSentIsSignedAndFollowsTheGroundTimeline) {
  inject_rf(genuine(test::make_heartbeat(42)));
  board_.clock.advance_ms(config_.link.telemetry_period_ms);
  app_->step();
  link::LinkSigner ground_rx(signing(1, 0, 1));
  size_t accepted = 0;
  uint64_t previous = 0;
  for (const auto& rf : sent_rf()) {
    link::SignatureFields f{};
    ASSERT_TRUE(link::read_signature(rf.data(), rf.size(), &f));
    EXPECT_EQ(f.link_id, 1u);
    EXPECT_GT(f.timestamp, ground_clock_);  // continues after the last ground timestamp
    EXPECT_GT(f.timestamp, previous);
    previous = f.timestamp;
    link::MessageReject why = link::MessageReject::kTooShort;
    EXPECT_TRUE(ground_rx.accept(rf.data(), rf.size(), &why)) << link::message_reject_name(why);
    ++accepted;
  }
  EXPECT_GE(accepted, 2u);  // the heartbeat reply and a telemetry
}

TEST(FirmwareSignedAppConfig, SigningNeedsAKeyAndDistinctLinkIds) {
  test::FakeBoard board;
  FirmwareConfig config;
  config.signing.enabled = true;
  App app(config, board.hal());
  const core::ConfigCheck check = app.start();
  ASSERT_FALSE(check.is_ok());
  EXPECT_STREQ(check.field, "signing.key");
  config.signing = signing(3, 1, 1);
  App app2(config, board.hal());
  const core::ConfigCheck check2 = app2.start();
  ASSERT_FALSE(check2.is_ok());
  EXPECT_STREQ(check2.field, "signing.peer_link_id");
}

}  // namespace
}  // namespace firmware
}  // namespace pasillo
