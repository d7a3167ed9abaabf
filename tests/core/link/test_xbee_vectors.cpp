// Every frame of /work/shared/data/xbee/vectors.txt (captured from other XBee
// libraries' tests) parses in its API mode, checks its checksum, re-encodes
// byte for byte, and the five types we decode re-encode field by field.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "link_test_util.hpp"

using namespace link_test;

namespace {

struct Vector {
  std::string description;
  plink::ApiMode mode;
  std::vector<uint8_t> bytes;
};

std::vector<Vector> load_vectors() {
  const char* dir = std::getenv("PASILLO_SHARED_DIR");
  const std::string path =
      std::string(dir != nullptr ? dir : PASILLO_SHARED_DIR) + "/data/xbee/vectors.txt";
  std::ifstream in(path);
  std::vector<Vector> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, '|')) fields.push_back(f);
    if (fields.size() != 4u) continue;
    out.push_back(Vector{fields[2],
                         fields[1] == "2" ? plink::ApiMode::kEscaped : plink::ApiMode::kUnescaped,
                         from_hex(fields[3])});
  }
  return out;
}

/// Decodes `data` by its API identifier, re-encodes it and returns the bytes
/// (empty when the type is not one of ours; sets *decoded).
std::vector<uint8_t> redecode(const std::vector<uint8_t>& data, bool* decoded) {
  std::vector<uint8_t> out(256);
  size_t n = 0;
  Status s = Status::kMalformed;
  *decoded = true;
  switch (data[0]) {
    case 0x10: {
      plink::TransmitRequest m{};
      EXPECT_EQ(plink::decode_transmit_request(data.data(), data.size(), &m), Status::kOk);
      s = plink::encode_transmit_request(m, out.data(), out.size(), &n);
      break;
    }
    case 0x90: {
      plink::ReceivePacket m{};
      EXPECT_EQ(plink::decode_receive_packet(data.data(), data.size(), &m), Status::kOk);
      s = plink::encode_receive_packet(m, out.data(), out.size(), &n);
      break;
    }
    case 0x8B: {
      plink::TransmitStatus m{};
      EXPECT_EQ(plink::decode_transmit_status(data.data(), data.size(), &m), Status::kOk);
      s = plink::encode_transmit_status(m, out.data(), out.size(), &n);
      break;
    }
    case 0x08: {
      plink::AtCommand m{};
      EXPECT_EQ(plink::decode_at_command(data.data(), data.size(), &m), Status::kOk);
      s = plink::encode_at_command(m, out.data(), out.size(), &n);
      break;
    }
    case 0x88: {
      plink::AtResponse m{};
      EXPECT_EQ(plink::decode_at_response(data.data(), data.size(), &m), Status::kOk);
      s = plink::encode_at_response(m, out.data(), out.size(), &n);
      break;
    }
    default: *decoded = false; return {};
  }
  EXPECT_EQ(s, Status::kOk);
  out.resize(n);
  return out;
}

TEST(XbeeVectors, AllParseChecksumAndReencode) {
  const std::vector<Vector> vectors = load_vectors();
  ASSERT_GE(vectors.size(), 22u) << "vectors.txt not found or short";
  size_t decoded_count = 0;
  for (const Vector& v : vectors) {
    SCOPED_TRACE(v.description);
    plink::FrameParser parser(v.mode);
    const auto frames = feed_all(&parser, v.bytes);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(parser.stats().good, 1u);
    EXPECT_EQ(parser.stats().total_rejected(), 0u);
    EXPECT_EQ(parser.stats().discarded_bytes, 0u);
    EXPECT_EQ(parser.stats().good_bytes, v.bytes.size());
    const std::vector<uint8_t>& data = frames[0];
    // Length field (unescaped) agrees; the checksum byte is the last unescaped byte.
    uint8_t last = v.bytes.back();
    if (v.bytes.size() >= 2u && v.bytes[v.bytes.size() - 2] == plink::kEscape)
      last ^= plink::kEscapeXor;
    EXPECT_EQ(plink::xbee_checksum(data.data(), data.size()), last);
    EXPECT_EQ(to_hex(frame(data, v.mode)), to_hex(v.bytes));
    bool decoded = false;
    const std::vector<uint8_t> again = redecode(data, &decoded);
    if (decoded) {
      ++decoded_count;
      EXPECT_EQ(to_hex(again), to_hex(data));
    }
  }
  // 0x08 x4, 0x10, 0x88 x3, 0x8B x4, 0x90.
  EXPECT_EQ(decoded_count, 13u);
}

TEST(XbeeVectors, FieldsOfKnownFrames) {
  // 0x10 ZigBee TX 'TxData0A' and 0x90 ZigBee RX 'RxData' from jankolkmeier/xbee-api.
  const auto tx = from_hex("10 01 00 13 A2 00 40 0A 01 27 FF FE 00 00 54 78 44 61 74 61 30 41");
  plink::TransmitRequest t{};
  ASSERT_EQ(plink::decode_transmit_request(tx.data(), tx.size(), &t), Status::kOk);
  EXPECT_EQ(t.frame_id, 0x01u);
  EXPECT_EQ(t.destination64, 0x0013A200400A0127ull);
  EXPECT_EQ(t.destination16, 0xFFFEu);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(t.rf_data), t.rf_length), "TxData0A");
  const auto rx = from_hex("90 00 13 A2 00 40 52 2B AA 7D 84 01 52 78 44 61 74 61");
  plink::ReceivePacket r{};
  ASSERT_EQ(plink::decode_receive_packet(rx.data(), rx.size(), &r), Status::kOk);
  EXPECT_EQ(r.source64, 0x0013A20040522BAAull);
  EXPECT_EQ(r.source16, 0x7D84u);
  EXPECT_EQ(r.options, 0x01u);
  const uint8_t* rf = nullptr;
  size_t rf_n = 0;
  ASSERT_EQ(plink::rf_payload(rx.data(), rx.size(), &rf, &rf_n), Status::kOk);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(rf), rf_n), "RxData");
  const auto st = from_hex("8B 01 7D 84 00 00 01");
  plink::TransmitStatus s{};
  ASSERT_EQ(plink::decode_transmit_status(st.data(), st.size(), &s), Status::kOk);
  EXPECT_EQ(s.destination16, 0x7D84u);
  EXPECT_EQ(s.discovery_status, 0x01u);
  EXPECT_EQ(plink::rf_payload(st.data(), st.size(), &rf, &rf_n), Status::kMalformed);
  const auto at = from_hex("88 01 4E 44 00 FF FE 00 13 A2");
  plink::AtResponse a{};
  ASSERT_EQ(plink::decode_at_response(at.data(), at.size(), &a), Status::kOk);
  EXPECT_EQ(a.command[0], 'N');
  EXPECT_EQ(a.command[1], 'D');
  EXPECT_EQ(a.data_length, 5u);
  // Wrong identifier or too short.
  EXPECT_EQ(plink::decode_transmit_status(at.data(), at.size(), &s), Status::kMalformed);
  EXPECT_EQ(plink::decode_transmit_request(tx.data(), 13, &t), Status::kMalformed);
  EXPECT_EQ(plink::decode_transmit_status(st.data(), 6, &s), Status::kMalformed);
}

TEST(XbeeVectors, SevenEInPayloadNeedsModeOne) {
  // In API mode 2 a raw 0x7E can never be data: the same bytes are rejected.
  const auto bytes =
      from_hex("7E 00 14 92 00 13 A2 00 41 5B 7E D6 FF FE C2 01 00 00 0C 03 FF 03 FF F8");
  plink::FrameParser p2(plink::ApiMode::kEscaped);
  EXPECT_TRUE(feed_all(&p2, bytes).empty());
  EXPECT_EQ(p2.stats().rejected[static_cast<size_t>(plink::FrameReject::kInterrupted)], 1u);
  plink::FrameParser p1(plink::ApiMode::kUnescaped);
  EXPECT_EQ(feed_all(&p1, bytes).size(), 1u);
}

}  // namespace
