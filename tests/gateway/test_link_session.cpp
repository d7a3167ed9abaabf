// The gateway's link logic without DDS or a device, on a fake clock: frames it
// writes are parsed back with core::link::FrameParser; the far side's frames
// (messages, Transmit Status) are built with the core encoders. Covers the
// delivery tracker (frame ids, retries, give-up, timeouts, superseded), the
// UART transport (frame id 0), inbound telemetry / NavSummary / heartbeats,
// rejected frames and messages counted, and the disconnected state.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/link/xbee_api.hpp"
#include "gateway/delivery_tracker.hpp"
#include "gateway/link_session.hpp"

namespace pasillo {
namespace gateway {
namespace {

namespace link = core::link;

struct Frame {
  uint8_t api_id;
  uint8_t frame_id;
  uint64_t destination64;
  link::Message message;
};

// Parses what the session wrote.
std::vector<Frame> parse(const std::vector<uint8_t>& bytes, link::ApiMode mode) {
  link::FrameParser parser(mode);
  std::vector<Frame> out;
  for (uint8_t b : bytes) {
    if (!parser.feed(b, 0)) continue;
    link::TransmitRequest req{};
    EXPECT_EQ(link::decode_transmit_request(parser.data(), parser.size(), &req), core::Status::kOk);
    Frame f{};
    f.api_id = parser.data()[0];
    f.frame_id = req.frame_id;
    f.destination64 = req.destination64;
    link::MessageReject why;
    EXPECT_EQ(link::decode_message(req.rf_data, req.rf_length, &f.message, &why),
              core::Status::kOk);
    out.push_back(f);
  }
  EXPECT_EQ(parser.stats().total_rejected(), 0u);
  return out;
}

std::vector<uint8_t> framed(const uint8_t* data, size_t n, link::ApiMode mode) {
  uint8_t out[link::kMaxEncodedFrame];
  size_t out_n = 0;
  EXPECT_EQ(link::encode_frame(data, n, mode, out, sizeof(out), &out_n), core::Status::kOk);
  return std::vector<uint8_t>(out, out + out_n);
}

std::vector<uint8_t> status_frame(uint8_t frame_id, uint8_t delivery) {
  link::TransmitStatus ts{frame_id, 0, 0, delivery, 0};
  uint8_t data[16];
  size_t n = 0;
  EXPECT_EQ(link::encode_transmit_status(ts, data, sizeof(data), &n), core::Status::kOk);
  return framed(data, n, link::ApiMode::kEscaped);
}

// A message from the firmware as a radio delivers it (0x90) or a UART peer sends it (0x10).
std::vector<uint8_t> inbound(link::Message msg, bool receive_packet) {
  uint8_t rf[link::kMaxRfPayload];
  size_t rf_n = 0;
  EXPECT_EQ(link::encode_message(msg, rf, sizeof(rf), &rf_n), core::Status::kOk);
  uint8_t data[link::kMaxFrameData];
  size_t n = 0;
  if (receive_packet) {
    link::ReceivePacket rx{0x0013A20040000002ull, 0x0002, 0x01, rf, rf_n};
    EXPECT_EQ(link::encode_receive_packet(rx, data, sizeof(data), &n), core::Status::kOk);
  } else {
    link::TransmitRequest tx{0, link::kBroadcast64, link::kUnknown16, 0, 0, rf, rf_n};
    EXPECT_EQ(link::encode_transmit_request(tx, data, sizeof(data), &n), core::Status::kOk);
  }
  return framed(data, n, link::ApiMode::kEscaped);
}

core::link::YawSetpoint yaw(float v) {
  core::link::YawSetpoint sp{};
  sp.yaw_rad = v;
  sp.stamp_ms = 99;
  sp.situation = 0;
  sp.method = 2;
  return sp;
}

class Session : public ::testing::Test {
 protected:
  void make(Transport transport) {
    config_.transport = transport;
    config_.device = "/dev/fake";
    handlers_.on_telemetry = [this](const link::FirmwareTelemetry& t, uint16_t seq) {
      telemetry_.push_back(t);
      sequences_.push_back(seq);
    };
    handlers_.on_nav_summary = [this](const link::NavSummary& s, uint16_t) {
      summaries_.push_back(s);
    };
    session_ = std::make_unique<LinkSession>(
        config_, 1,
        [this](const uint8_t* d, size_t n) {
          if (!line_ok_) return false;
          wire_.insert(wire_.end(), d, d + n);
          return true;
        },
        handlers_);
    session_->set_connected(true);
  }
  std::vector<Frame> take() {
    auto frames = parse(wire_, config_.api_mode);
    wire_.clear();
    return frames;
  }
  void feed(const std::vector<uint8_t>& bytes, uint32_t now) {
    session_->on_bytes(bytes.data(), bytes.size(), now);
  }

  GatewayConfig config_;
  LinkHandlers handlers_;
  std::unique_ptr<LinkSession> session_;
  std::vector<uint8_t> wire_;
  bool line_ok_ = true;
  std::vector<link::FirmwareTelemetry> telemetry_;
  std::vector<uint16_t> sequences_;
  std::vector<link::NavSummary> summaries_;
};

TEST_F(Session, UartFramesHaveFrameIdZeroAndCarryTheSetpoint) {
  make(Transport::kUart);
  session_->tick(1, 0);
  auto frames = take();
  ASSERT_EQ(frames.size(), 2u);  // neutral set-point + first heartbeat
  EXPECT_EQ(frames[0].message.type, link::MessageType::kYawSetpoint);
  EXPECT_EQ(frames[0].message.yaw_setpoint.yaw_rad, 0.0f);
  EXPECT_EQ(frames[1].message.type, link::MessageType::kHeartbeat);
  session_->on_yaw_command(yaw(0.375f), 10);
  session_->tick(10, 0);
  frames = take();
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].api_id, 0x10);
  EXPECT_EQ(frames[0].frame_id, 0u);
  EXPECT_EQ(frames[0].destination64, config_.destination64);
  EXPECT_FLOAT_EQ(frames[0].message.yaw_setpoint.yaw_rad, 0.375f);
  EXPECT_EQ(frames[0].message.yaw_setpoint.stamp_ms, 99u);
  // Sequence numbers count up per message.
  EXPECT_EQ(frames[0].message.sequence, 2u);
  EXPECT_EQ(session_->counters().setpoints_sent, 2u);
  EXPECT_EQ(session_->counters().neutral_sent, 1u);
}

TEST_F(Session, XbeeRetriesAFailedDeliveryThenGivesUp) {
  config_.max_retries = 2;
  make(Transport::kXbee);
  session_->on_yaw_command(yaw(0.5f), 1);
  session_->tick(1, 0);
  auto frames = take();
  ASSERT_EQ(frames.size(), 2u);
  const uint8_t first_id = frames[0].frame_id;
  EXPECT_NE(first_id, 0u);
  EXPECT_NE(frames[1].frame_id, first_id);
  feed(status_frame(frames[1].frame_id, 0x00), 5);  // heartbeat delivered
  feed(status_frame(first_id, 0x21), 5);            // set-point lost: retry at once
  frames = take();
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_NE(frames[0].frame_id, first_id);
  EXPECT_FLOAT_EQ(frames[0].message.yaw_setpoint.yaw_rad, 0.5f);
  EXPECT_EQ(frames[0].message.sequence, 0u) << "a retry re-sends the same message";
  EXPECT_EQ(frames[0].message.yaw_setpoint.age_ms, 4u) << "older by the time since it was sent";
  feed(status_frame(frames[0].frame_id, 0x21), 6);
  frames = take();
  ASSERT_EQ(frames.size(), 1u);
  feed(status_frame(frames[0].frame_id, 0x21), 7);  // third failure: given up
  EXPECT_TRUE(take().empty());
  EXPECT_EQ(session_->delivery().retries, 2u);
  EXPECT_EQ(session_->delivery().given_up, 1u);
  EXPECT_EQ(session_->delivery().delivered, 1u);
  EXPECT_EQ(session_->counters().frames_sent, 4u);
}

TEST_F(Session, XbeeRetriesWhenNoStatusArrives) {
  config_.status_timeout_ms = 50;
  make(Transport::kXbee);
  session_->on_yaw_command(yaw(0.1f), 1);
  session_->tick(1, 0);
  ASSERT_EQ(take().size(), 2u);
  session_->tick(40, 0);
  EXPECT_TRUE(take().empty());
  session_->tick(51, 0);
  const auto frames = take();
  EXPECT_EQ(frames.size(), 2u);  // both re-sent
  EXPECT_EQ(session_->delivery().timeouts, 2u);
  EXPECT_EQ(session_->delivery().retries, 2u);
}

TEST_F(Session, StaleSetpointIsNotRetriedOnceANewerOneWasSent) {
  make(Transport::kXbee);
  session_->on_yaw_command(yaw(0.1f), 1);
  session_->tick(1, 0);
  const auto first = take();
  session_->on_yaw_command(yaw(0.2f), 20);
  session_->tick(20, 0);
  const auto second = take();
  ASSERT_EQ(second.size(), 1u);
  feed(status_frame(first[0].frame_id, 0x21), 25);
  EXPECT_TRUE(take().empty());
  EXPECT_EQ(session_->delivery().superseded, 1u);
}

TEST(DeliveryTracker, FrameIdsCycleThroughOneTo255SkippingThoseInFlight) {
  DeliveryTracker t(1, 100);
  const uint8_t msg[3] = {1, 2, 3};
  std::vector<int> seen(256, 0);
  for (int i = 0; i < 600; ++i) {
    const uint8_t id = t.next_frame_id();
    ASSERT_NE(id, 0u);
    ++seen[id];
    Resend r;
    t.track(id, link::MessageType::kLaserCommand, msg, 3, 1, 0);
    if (i != 7) t.on_status(id, 0, &r);  // id 8 stays in flight
  }
  EXPECT_EQ(seen[0], 0);
  EXPECT_EQ(seen[8], 1) << "an id in flight is not reused";
  EXPECT_GE(seen[200], 2);
  Resend r;
  EXPECT_EQ(t.on_status(8, 0, &r), DeliveryOutcome::kDelivered);
  EXPECT_EQ(t.on_status(8, 0, &r), DeliveryOutcome::kUnknownFrame);
}

TEST_F(Session, InboundTelemetrySummaryAndHeartbeatReplies) {
  make(Transport::kXbee);
  session_->tick(100, 0);  // heartbeat sender_ms = 100
  take();
  link::Message t{};
  t.type = link::MessageType::kFirmwareTelemetry;
  t.sequence = 7;
  t.firmware_telemetry.mode = link::FirmwareMode::kStandalone;
  t.firmware_telemetry.laser_state = link::LaserStateCode::kSending;
  t.firmware_telemetry.flags = link::kTelemetryFailsafe;
  t.firmware_telemetry.pulse_us = 1520;
  t.firmware_telemetry.setpoint_age_ms = 40;
  t.firmware_telemetry.watchdog_trips = 3;
  t.firmware_telemetry.frames_good = 1000;
  t.firmware_telemetry.frames_bad = 2;
  t.firmware_telemetry.uptime_ms = 123456;
  feed(inbound(t, true), 110);
  t.sequence = 10;  // two lost
  feed(inbound(t, false), 120);
  ASSERT_EQ(telemetry_.size(), 2u);
  EXPECT_EQ(telemetry_[0].pulse_us, 1520u);
  EXPECT_EQ(telemetry_[0].uptime_ms, 123456u);
  EXPECT_EQ(sequences_[1], 10u);
  EXPECT_EQ(session_->counters().sequence_gaps, 2u);

  link::Message s{};
  s.type = link::MessageType::kNavSummary;
  s.nav_summary.axis_rad = 0.1f;
  s.nav_summary.yaw_rad = -0.2f;
  s.nav_summary.confidence = 0.9f;
  s.nav_summary.compute_us = 28000;
  s.nav_summary.situation = 2;
  s.sequence = 11;
  feed(inbound(s, true), 130);
  ASSERT_EQ(summaries_.size(), 1u);
  EXPECT_FLOAT_EQ(summaries_[0].yaw_rad, -0.2f);
  EXPECT_EQ(summaries_[0].compute_us, 28000u);

  link::Message h{};
  h.type = link::MessageType::kHeartbeat;
  h.heartbeat.sender_ms = 5000;
  h.heartbeat.echo_ms = 100;
  h.sequence = 12;
  feed(inbound(h, true), 137);
  t.sequence = 13;  // the firmware numbers every message: the summary and heartbeat are no gap
  feed(inbound(t, true), 138);
  EXPECT_EQ(session_->counters().sequence_gaps, 2u);
  EXPECT_EQ(session_->round_trip().samples(), 1u);
  EXPECT_DOUBLE_EQ(session_->round_trip().last_ms(), 37.0);
  // The next heartbeat echoes the firmware's clock.
  session_->tick(300, 0);
  bool found = false;
  for (const Frame& f : take()) {
    if (f.message.type == link::MessageType::kHeartbeat) {
      EXPECT_EQ(f.message.heartbeat.echo_ms, 5000u);
      EXPECT_EQ(f.message.heartbeat.sender_ms, 300u);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(Session, CorruptFramesAndMessagesAreCountedAndTheNextGoodOneAccepted) {
  make(Transport::kUart);
  link::Message t{};
  t.type = link::MessageType::kFirmwareTelemetry;
  t.firmware_telemetry.pulse_us = 1500;
  std::vector<uint8_t> bad = inbound(t, false);
  bad[bad.size() - 1] ^= 0x55u;  // XBee checksum
  feed(bad, 10);
  EXPECT_EQ(session_->frame_stats().rejected[static_cast<size_t>(link::FrameReject::kChecksum)],
            1u);
  // A good frame with a broken CRC-16 inside: the frame passes, the message does not.
  uint8_t rf[link::kMaxRfPayload];
  size_t rf_n = 0;
  ASSERT_EQ(link::encode_message(t, rf, sizeof(rf), &rf_n), core::Status::kOk);
  rf[rf_n - 1] ^= 0x01u;
  link::TransmitRequest tx{0, link::kBroadcast64, link::kUnknown16, 0, 0, rf, rf_n};
  uint8_t data[link::kMaxFrameData];
  size_t n = 0;
  ASSERT_EQ(link::encode_transmit_request(tx, data, sizeof(data), &n), core::Status::kOk);
  feed(framed(data, n, link::ApiMode::kEscaped), 11);
  EXPECT_EQ(session_->counters().messages_rejected[static_cast<size_t>(link::MessageReject::kCrc)],
            1u);
  EXPECT_TRUE(telemetry_.empty());
  feed(inbound(t, false), 12);
  ASSERT_EQ(telemetry_.size(), 1u);
  EXPECT_EQ(telemetry_[0].pulse_us, 1500u);
  EXPECT_EQ(session_->counters().messages_good, 1u);
}

TEST_F(Session, NothingIsSentWhileDisconnectedButTheDeadlineRuns) {
  make(Transport::kUart);
  session_->on_yaw_command(yaw(0.3f), 1);
  session_->set_connected(false);
  session_->tick(1, 0);
  session_->tick(400, 0);
  EXPECT_TRUE(wire_.empty());
  EXPECT_TRUE(session_->scheduler().alarm());
  EXPECT_FALSE(session_->send_laser_command(link::LaserAction::kStart, 400));
  session_->set_connected(true);
  session_->tick(401, 0);
  const auto frames = take();
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames[0].message.type, link::MessageType::kYawSetpoint);
  EXPECT_EQ(frames[0].message.yaw_setpoint.yaw_rad, 0.0f) << "neutral after the deadline";
}

TEST_F(Session, LaserCommandsAreSent) {
  make(Transport::kUart);
  ASSERT_TRUE(session_->send_laser_command(link::LaserAction::kStop, 5));
  const auto frames = take();
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].message.type, link::MessageType::kLaserCommand);
  EXPECT_EQ(frames[0].message.laser_command.action, link::LaserAction::kStop);
  EXPECT_EQ(session_->counters().laser_commands_sent, 1u);
}

TEST_F(Session, ApiModeOneFramesAreNotEscaped) {
  config_.api_mode = link::ApiMode::kUnescaped;
  make(Transport::kUart);
  session_->on_yaw_command(yaw(0.1f), 1);
  session_->tick(1, 0);
  const auto frames = take();  // parsed in mode 1
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_FLOAT_EQ(frames[0].message.yaw_setpoint.yaw_rad, 0.1f);
}

TEST_F(Session, AWriteFailureIsCounted) {
  make(Transport::kUart);
  line_ok_ = false;
  session_->tick(1, 0);
  EXPECT_EQ(session_->counters().write_errors, 2u);
  EXPECT_EQ(session_->counters().setpoints_sent, 0u);
}

}  // namespace
}  // namespace gateway
}  // namespace pasillo
