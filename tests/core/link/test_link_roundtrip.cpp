// All five messages, both API modes, both carrier frames: encode_message ->
// TransmitRequest/ReceivePacket -> encode_frame -> FrameParser byte by byte
// -> rf_payload -> decode_message gives back the same fields.
#include <gtest/gtest.h>

#include <vector>

#include "samples.hpp"

using namespace link_test;

namespace {

std::vector<uint8_t> carrier(const std::vector<uint8_t>& rf, bool transmit) {
  std::vector<uint8_t> data(plink::kMaxFrameData);
  size_t n = 0;
  Status s;
  if (transmit) {
    plink::TransmitRequest tx{};
    tx.frame_id = 0x7E;
    tx.destination64 = 0x7E7D11137E7D1113ull;
    tx.destination16 = 0x7D11;
    tx.broadcast_radius = 0x13;
    tx.options = 0x7D;
    tx.rf_data = rf.data();
    tx.rf_length = rf.size();
    s = plink::encode_transmit_request(tx, data.data(), data.size(), &n);
  } else {
    plink::ReceivePacket rx{};
    rx.source64 = 0x00137E7D11A20040ull;
    rx.source16 = 0x137E;
    rx.options = 0x11;
    rx.rf_data = rf.data();
    rx.rf_length = rf.size();
    s = plink::encode_receive_packet(rx, data.data(), data.size(), &n);
  }
  EXPECT_EQ(s, Status::kOk);
  data.resize(n);
  return data;
}

TEST(LinkRoundTrip, AllMessagesBothModesBothCarriers) {
  size_t checked = 0;
  size_t escapes = 0;
  for (plink::ApiMode mode : {plink::ApiMode::kUnescaped, plink::ApiMode::kEscaped}) {
    for (bool transmit : {true, false}) {
      for (bool nasty : {false, true}) {
        plink::FrameParser parser(mode);
        for (const plink::Message& sent : sample_messages(nasty)) {
          const auto rf = encode(sent);
          const auto data = carrier(rf, transmit);
          const auto wire = frame(data, mode);
          ASSERT_FALSE(wire.empty());
          for (size_t i = 1; i < wire.size(); ++i) {
            if (mode == plink::ApiMode::kEscaped) {
              ASSERT_NE(wire[i], plink::kStartDelimiter);
              ASSERT_NE(wire[i], plink::kXon);
              ASSERT_NE(wire[i], plink::kXoff);
              if (wire[i] == plink::kEscape) ++escapes;
            }
          }
          const auto frames = feed_all(&parser, wire);
          ASSERT_EQ(frames.size(), 1u);
          const uint8_t* payload = nullptr;
          size_t payload_n = 0;
          ASSERT_EQ(plink::rf_payload(frames[0].data(), frames[0].size(), &payload, &payload_n),
                    Status::kOk);
          ASSERT_EQ(std::vector<uint8_t>(payload, payload + payload_n), rf);
          plink::Message got{};
          plink::MessageReject why{};
          ASSERT_EQ(plink::decode_message(payload, payload_n, &got, &why), Status::kOk);
          expect_same(sent, got);
          ++checked;
        }
        EXPECT_EQ(parser.stats().total_rejected(), 0u);
        EXPECT_EQ(parser.stats().good, sample_messages(false).size());
      }
    }
  }
  EXPECT_EQ(checked, 8u * sample_messages(false).size());  // 6 types
  EXPECT_GT(escapes, 100u);  // the nasty values really exercised escaping
}

}  // namespace
