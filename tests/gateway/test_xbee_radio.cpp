// One virtual XBee radio (components/xbee_emulator) in process: a Transmit
// Request goes to the air and is answered with a Transmit Status carrying the
// channel's verdict; a packet heard on the air comes out as a Receive Packet
// with the sender's addresses; AT commands are answered; AP switches escaping.
#include <gtest/gtest.h>

#include <vector>

#include "components/xbee_emulator/xbee_radio.hpp"
#include "core/link/xbee_api.hpp"

namespace pasillo {
namespace xbee {
namespace {

namespace link = core::link;

std::vector<uint8_t> frame(const uint8_t* data, size_t n, link::ApiMode mode) {
  uint8_t out[link::kMaxEncodedFrame];
  size_t out_n = 0;
  EXPECT_EQ(link::encode_frame(data, n, mode, out, sizeof(out), &out_n), core::Status::kOk);
  return std::vector<uint8_t>(out, out + out_n);
}

std::vector<uint8_t> tx_request(uint8_t id, uint64_t dest, const std::vector<uint8_t>& rf,
                                link::ApiMode mode = link::ApiMode::kEscaped) {
  link::TransmitRequest req{id, dest, link::kUnknown16, 0, 0, rf.data(), rf.size()};
  uint8_t data[200];
  size_t n = 0;
  EXPECT_EQ(link::encode_transmit_request(req, data, sizeof(data), &n), core::Status::kOk);
  return frame(data, n, mode);
}

std::vector<uint8_t> at_command(uint8_t id, const char* cmd, const std::vector<uint8_t>& param,
                                link::ApiMode mode = link::ApiMode::kEscaped) {
  link::AtCommand at{id, {cmd[0], cmd[1]}, param.data(), param.size()};
  uint8_t data[32];
  size_t n = 0;
  EXPECT_EQ(link::encode_at_command(at, data, sizeof(data), &n), core::Status::kOk);
  return frame(data, n, mode);
}

// The frames in bytes, as frame-data vectors.
std::vector<std::vector<uint8_t>> frames(const std::vector<uint8_t>& bytes,
                                         link::ApiMode mode = link::ApiMode::kEscaped) {
  link::FrameParser p(mode);
  std::vector<std::vector<uint8_t>> out;
  for (uint8_t b : bytes) {
    if (p.feed(b, 0)) out.emplace_back(p.data(), p.data() + p.size());
  }
  return out;
}

struct Pair {
  RadioConfig a_config;
  RadioConfig b_config;
  uint8_t verdict_override = 0xFF;
  std::unique_ptr<XbeeRadio> a;
  std::unique_ptr<XbeeRadio> b;
  Pair() {
    b_config.address64 = 0x0013A20040000002ull;
    b_config.address16 = 2;
    a = std::make_unique<XbeeRadio>(a_config, [this](const RfPacket& p) {
      if (verdict_override != 0xFF) return verdict_override;
      return b->on_air(p) ? kDeliverySuccess : kDeliveryNotFound;
    });
    b = std::make_unique<XbeeRadio>(b_config, [](const RfPacket&) { return kDeliverySuccess; });
  }
  std::vector<uint8_t> out(XbeeRadio& r) {
    std::vector<uint8_t> v;
    r.take_host_output(&v);
    return v;
  }
};

TEST(XbeeRadio, TransmitRequestIsDeliveredAsReceivePacketWithStatus) {
  Pair p;
  const std::vector<uint8_t> rf = {0x7E, 0x7D, 0x11, 0x13, 1, 2, 3};  // bytes that need escaping
  const auto bytes = tx_request(42, 0x0013A20040000002ull, rf);
  p.a->on_host_bytes(bytes.data(), bytes.size(), 0);
  const auto at_a = frames(p.out(*p.a));
  ASSERT_EQ(at_a.size(), 1u);
  link::TransmitStatus ts{};
  ASSERT_EQ(link::decode_transmit_status(at_a[0].data(), at_a[0].size(), &ts), core::Status::kOk);
  EXPECT_EQ(ts.frame_id, 42u);
  EXPECT_EQ(ts.delivery_status, 0u);
  const auto at_b = frames(p.out(*p.b));
  ASSERT_EQ(at_b.size(), 1u);
  link::ReceivePacket rx{};
  ASSERT_EQ(link::decode_receive_packet(at_b[0].data(), at_b[0].size(), &rx), core::Status::kOk);
  EXPECT_EQ(rx.source64, 0x0013A20040000001ull);
  EXPECT_EQ(rx.source16, 0x0001u);
  EXPECT_EQ(std::vector<uint8_t>(rx.rf_data, rx.rf_data + rx.rf_length), rf);
  EXPECT_EQ(p.a->stats().tx_delivered, 1u);
  EXPECT_EQ(p.b->stats().rx_delivered, 1u);
}

TEST(XbeeRadio, LostPacketReportsFailureAndFrameIdZeroGetsNoStatus) {
  Pair p;
  p.verdict_override = kDeliveryNetworkAck;
  auto bytes = tx_request(7, 0x0013A20040000002ull, {1, 2});
  p.a->on_host_bytes(bytes.data(), bytes.size(), 0);
  const auto st = frames(p.out(*p.a));
  ASSERT_EQ(st.size(), 1u);
  link::TransmitStatus ts{};
  ASSERT_EQ(link::decode_transmit_status(st[0].data(), st[0].size(), &ts), core::Status::kOk);
  EXPECT_EQ(ts.delivery_status, 0x21u);
  bytes = tx_request(0, 0x0013A20040000002ull, {1, 2});
  p.a->on_host_bytes(bytes.data(), bytes.size(), 0);
  EXPECT_TRUE(p.out(*p.a).empty());
  EXPECT_EQ(p.a->stats().tx_failed, 2u);
}

TEST(XbeeRadio, OversizedPayloadIsRefused) {
  Pair p;
  const auto bytes = tx_request(3, 0x0013A20040000002ull, std::vector<uint8_t>(85, 0x55));
  p.a->on_host_bytes(bytes.data(), bytes.size(), 0);
  const auto st = frames(p.out(*p.a));
  ASSERT_EQ(st.size(), 1u);
  EXPECT_EQ(st[0][5], kDeliveryTooLarge);  // 8B id, frame id, 16-bit dest, retries, status
  EXPECT_TRUE(p.out(*p.b).empty());
}

TEST(XbeeRadio, AtCommandsAreAnswered) {
  Pair p;
  struct Case {
    const char* cmd;
    std::vector<uint8_t> param;
    uint8_t status;
    std::vector<uint8_t> data;
  } cases[] = {
      {"SH", {}, 0, {0x00, 0x13, 0xA2, 0x00}},
      {"SL", {}, 0, {0x40, 0x00, 0x00, 0x01}},
      {"MY", {}, 0, {0x00, 0x01}},
      {"ID", {}, 0, {0x33, 0x32}},
      {"CH", {}, 0, {0x0C}},
      {"AP", {}, 0, {0x02}},
      {"CH", {0x0F}, 0, {}},
      {"CH", {}, 0, {0x0F}},
      {"CH", {0x30}, 3, {}},
      {"SH", {1, 2, 3, 4}, 1, {}},
      {"ZZ", {}, 2, {}},
  };
  for (const Case& c : cases) {
    const auto bytes = at_command(9, c.cmd, c.param);
    p.a->on_host_bytes(bytes.data(), bytes.size(), 0);
    const auto resp = frames(p.out(*p.a));
    ASSERT_EQ(resp.size(), 1u) << c.cmd;
    link::AtResponse r{};
    ASSERT_EQ(link::decode_at_response(resp[0].data(), resp[0].size(), &r), core::Status::kOk);
    EXPECT_EQ(r.frame_id, 9u);
    EXPECT_EQ(r.command[0], c.cmd[0]);
    EXPECT_EQ(r.status, c.status) << c.cmd;
    EXPECT_EQ(std::vector<uint8_t>(r.data, r.data + r.data_length), c.data) << c.cmd;
  }
}

TEST(XbeeRadio, DifferentChannelIsNotHeard) {
  Pair p;
  const auto ch = at_command(1, "CH", {0x11});
  p.b->on_host_bytes(ch.data(), ch.size(), 0);
  p.out(*p.b);
  const auto bytes = tx_request(5, 0x0013A20040000002ull, {1});
  p.a->on_host_bytes(bytes.data(), bytes.size(), 0);
  EXPECT_TRUE(p.out(*p.b).empty());
  EXPECT_EQ(p.a->stats().tx_failed, 1u);
}

TEST(XbeeRadio, ApOneSwitchesToUnescapedFramesAfterTheAnswer) {
  Pair p;
  const auto ap = at_command(1, "AP", {0x01});
  p.a->on_host_bytes(ap.data(), ap.size(), 0);
  ASSERT_EQ(frames(p.out(*p.a)).size(), 1u);  // answered in mode 2
  // 0x11 inside the payload: in mode 1 it travels as is.
  const auto bytes = tx_request(2, 0x0013A20040000002ull, {0x11, 0x7D}, link::ApiMode::kUnescaped);
  p.a->on_host_bytes(bytes.data(), bytes.size(), 0);
  const auto st = frames(p.out(*p.a), link::ApiMode::kUnescaped);
  ASSERT_EQ(st.size(), 1u);
  EXPECT_EQ(st[0][0], 0x8Bu);
  EXPECT_EQ(p.b->stats().rx_delivered, 1u);
}

TEST(XbeeRadio, BadFramesAreCounted) {
  Pair p;
  auto bytes = tx_request(4, 0x0013A20040000002ull, {1, 2, 3});
  bytes.back() ^= 0xFFu;
  p.a->on_host_bytes(bytes.data(), bytes.size(), 0);
  const std::vector<uint8_t> junk = {0x01, 0x02, 0x03};
  p.a->on_host_bytes(junk.data(), junk.size(), 0);
  EXPECT_GE(p.a->stats().frames_bad, 2u);
  EXPECT_EQ(p.a->stats().tx_requests, 0u);
  EXPECT_TRUE(p.out(*p.b).empty());
}

}  // namespace
}  // namespace xbee
}  // namespace pasillo
