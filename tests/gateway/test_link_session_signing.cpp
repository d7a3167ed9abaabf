// The gateway's link with signing on, on a fake clock: every frame it writes
// is signed and accepted by the firmware's LinkSigner; a retry is re-signed
// with a fresh timestamp (so the firmware does not take it for a replay);
// inbound unsigned, wrongly signed and replayed messages are counted by reason
// and never reach the DDS side. And the signing state file: reservation ahead,
// resumed after a restart, corrupt files refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <vector>

#include "core/link/message_signing.hpp"
#include "core/link/xbee_api.hpp"
#include "gateway/link_session.hpp"
#include "gateway/signing_state_file.hpp"

namespace pasillo {
namespace gateway {
namespace {

namespace link = core::link;

link::SigningConfig signing(uint8_t link_id, uint8_t peer, uint8_t seed = 9) {
  link::SigningConfig c;
  c.enabled = true;
  for (size_t i = 0; i < link::kLinkKeySize; ++i) c.key[i] = static_cast<uint8_t>(seed + 3 * i);
  c.link_id = link_id;
  c.peer_link_id = peer;
  return c;
}

struct SentRf {
  uint8_t frame_id;
  std::vector<uint8_t> rf;
};

std::vector<uint8_t> framed_receive_packet(const std::vector<uint8_t>& rf) {
  link::ReceivePacket rx{0x0013A20040000002ull, 0x0002, 0x01, rf.data(), rf.size()};
  uint8_t data[link::kMaxFrameData];
  size_t n = 0;
  EXPECT_EQ(link::encode_receive_packet(rx, data, sizeof(data), &n), core::Status::kOk);
  uint8_t out[link::kMaxEncodedFrame];
  size_t out_n = 0;
  EXPECT_EQ(link::encode_frame(data, n, link::ApiMode::kEscaped, out, sizeof(out), &out_n),
            core::Status::kOk);
  return std::vector<uint8_t>(out, out + out_n);
}

std::vector<uint8_t> telemetry_rf(link::LinkSigner* signer, uint16_t sequence) {
  link::Message m{};
  m.type = link::MessageType::kFirmwareTelemetry;
  m.sequence = sequence;
  m.firmware_telemetry.pulse_us = 1500;
  uint8_t plain[link::kMaxRfPayload];
  size_t n = 0;
  EXPECT_EQ(link::encode_message(m, plain, sizeof(plain), &n), core::Status::kOk);
  if (signer == nullptr) return std::vector<uint8_t>(plain, plain + n);
  uint8_t out[link::kMaxRfPayload];
  size_t out_n = 0;
  EXPECT_EQ(signer->sign(plain, n, 0, out, sizeof(out), &out_n), core::Status::kOk);
  return std::vector<uint8_t>(out, out + out_n);
}

class GatewaySignedSession : public ::testing::Test {
 protected:
  void make(Transport transport) {
    config_.transport = transport;
    config_.device = "/dev/fake";
    config_.signing = signing(0, 1);
    LinkHandlers handlers;
    handlers.on_telemetry = [this](const link::FirmwareTelemetry&, uint16_t) { ++telemetry_; };
    session_ = std::make_unique<LinkSession>(
        config_, 1,
        [this](const uint8_t* d, size_t n) {
          wire_.insert(wire_.end(), d, d + n);
          return true;
        },
        handlers);
    session_->set_signing_clock([this] { return clock_; });
    session_->set_connected(true);
  }
  std::vector<SentRf> take() {
    link::FrameParser parser(link::ApiMode::kEscaped);
    std::vector<SentRf> out;
    for (uint8_t b : wire_) {
      if (!parser.feed(b, 0)) continue;
      link::TransmitRequest req{};
      EXPECT_EQ(link::decode_transmit_request(parser.data(), parser.size(), &req),
                core::Status::kOk);
      out.push_back(
          SentRf{req.frame_id, std::vector<uint8_t>(req.rf_data, req.rf_data + req.rf_length)});
    }
    wire_.clear();
    return out;
  }
  uint32_t rejects(link::MessageReject r) const {
    return session_->counters().messages_rejected[static_cast<size_t>(r)];
  }

  GatewayConfig config_;
  std::unique_ptr<LinkSession> session_;
  std::vector<uint8_t> wire_;
  uint64_t clock_ = 400000000u;  // [10 us] since 2015
  int telemetry_ = 0;
  link::LinkSigner firmware_{signing(1, 0)};
};

TEST_F(GatewaySignedSession, EverythingSentIsSignedWithTheWallClockAndAccepted) {
  make(Transport::kUart);
  session_->tick(1, 0);
  clock_ += 1000;
  session_->on_yaw_command(link::YawSetpoint{0.25f, 1.0f, 5, 0, 2, 0}, 10);
  session_->tick(10, 0);
  const auto sent = take();
  ASSERT_GE(sent.size(), 3u);  // neutral, heartbeat, set-point
  uint64_t previous = 0;
  for (const auto& s : sent) {
    link::SignatureFields f{};
    ASSERT_TRUE(link::read_signature(s.rf.data(), s.rf.size(), &f));
    EXPECT_EQ(f.link_id, 0u);
    EXPECT_GE(f.timestamp, 400000000u);
    EXPECT_GT(f.timestamp, previous);
    previous = f.timestamp;
    link::MessageReject why = link::MessageReject::kTooShort;
    EXPECT_TRUE(firmware_.accept(s.rf.data(), s.rf.size(), &why)) << link::message_reject_name(why);
  }
  EXPECT_GE(previous, 400001000u);
}

TEST_F(GatewaySignedSession, RetriesAreReSignedWithAFreshTimestamp) {
  config_.max_retries = 1;
  config_.status_timeout_ms = 50;
  make(Transport::kXbee);
  session_->on_yaw_command(link::YawSetpoint{0.5f, 1.0f, 5, 0, 2, 0}, 1);
  session_->tick(1, 0);
  auto first = take();
  ASSERT_FALSE(first.empty());
  // The set-point is delivered, but its status is lost: the retry must still pass as fresh.
  link::MessageReject why = link::MessageReject::kTooShort;
  for (const auto& s : first) ASSERT_TRUE(firmware_.accept(s.rf.data(), s.rf.size(), &why));
  session_->tick(52, 0);
  auto retry = take();
  ASSERT_FALSE(retry.empty());
  size_t accepted = 0;
  for (const auto& s : retry) {
    if (firmware_.accept(s.rf.data(), s.rf.size(), &why)) ++accepted;
  }
  EXPECT_EQ(accepted, retry.size());
  EXPECT_EQ(session_->delivery().retries, retry.size());
}

TEST_F(GatewaySignedSession, InboundNeedsTheFirmwaresSignature) {
  make(Transport::kXbee);
  link::LinkSigner wrong_key(signing(1, 0, 10));
  link::LinkSigner gateway_id(signing(0, 1));  // reflected: our own link id
  const auto genuine = telemetry_rf(&firmware_, 1);
  auto feed = [&](const std::vector<uint8_t>& rf) {
    const auto bytes = framed_receive_packet(rf);
    session_->on_bytes(bytes.data(), bytes.size(), 100);
  };
  feed(genuine);
  EXPECT_EQ(telemetry_, 1);
  feed(telemetry_rf(nullptr, 2));
  feed(telemetry_rf(&wrong_key, 3));
  feed(telemetry_rf(&gateway_id, 4));
  feed(genuine);
  EXPECT_EQ(telemetry_, 1);
  EXPECT_EQ(rejects(link::MessageReject::kUnsigned), 1u);
  EXPECT_EQ(rejects(link::MessageReject::kBadTag), 1u);
  EXPECT_EQ(rejects(link::MessageReject::kUnknownLink), 1u);
  EXPECT_EQ(rejects(link::MessageReject::kReplay), 1u);
  EXPECT_EQ(session_->counters().messages_bad(), 4u);  // rt/link_status messages_bad
  EXPECT_EQ(session_->last_message_reject(), link::MessageReject::kReplay);
  feed(telemetry_rf(&firmware_, 5));
  EXPECT_EQ(telemetry_, 2);
}

std::string temp_state(const std::string& name) {
  const std::string path =
      ::testing::TempDir() + "signing-state-" + std::to_string(getpid()) + "-" + name;
  std::remove(path.c_str());
  return path;
}

TEST(GatewaySigningStateFile, ReservesAheadAndResumesAfterARestart) {
  const std::string path = temp_state("a");
  uint64_t resume = 99;
  std::string error;
  {
    SigningStateFile state(path, 1000);
    ASSERT_TRUE(state.open(5000, &resume, &error)) << error;
    EXPECT_EQ(resume, 0u);
    EXPECT_EQ(state.reserved(), 6000u);
    EXPECT_TRUE(state.keep(5400, &error));  // more than half left: no write
    EXPECT_EQ(state.reserved(), 6000u);
    EXPECT_TRUE(state.keep(5600, &error));
    EXPECT_EQ(state.reserved(), 6600u);
  }
  // Restarted with the clock stepped back: resumes after the reservation.
  SigningStateFile again(path, 1000);
  ASSERT_TRUE(again.open(10, &resume, &error)) << error;
  EXPECT_EQ(resume, 6600u);
  EXPECT_EQ(again.reserved(), 7600u);
  link::LinkSigner signer(signing(0, 1));
  signer.resume_after(resume);
  uint8_t plain[link::kMaxRfPayload];
  size_t n = 0;
  link::Message hb{};
  hb.type = link::MessageType::kHeartbeat;
  ASSERT_EQ(link::encode_message(hb, plain, sizeof(plain), &n), core::Status::kOk);
  uint8_t out[link::kMaxRfPayload];
  size_t out_n = 0;
  ASSERT_EQ(signer.sign(plain, n, 10, out, sizeof(out), &out_n), core::Status::kOk);
  EXPECT_EQ(signer.last_sent(), 6601u);
  std::remove(path.c_str());
}

TEST(GatewaySigningStateFile, CorruptOrUnwritableFilesAreOneLineErrors) {
  const std::string path = temp_state("b");
  std::ofstream(path) << "soon\n";
  SigningStateFile state(path);
  uint64_t resume = 0;
  std::string error;
  EXPECT_FALSE(state.open(1, &resume, &error));
  EXPECT_EQ(error, path + ": not a signing state file (expected one decimal timestamp)");
  std::remove(path.c_str());
  SigningStateFile nowhere("/nonexistent/dir/state");
  EXPECT_FALSE(nowhere.open(1, &resume, &error));
  EXPECT_NE(error.find("/nonexistent/dir/state.tmp: cannot write the signing state"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace gateway
}  // namespace pasillo
