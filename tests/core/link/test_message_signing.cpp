// Signed messages: the byte layout (golden bytes, tag checked against
// OpenSSL's HMAC), sizes, and LinkSigner's rules: unsigned, wrong link id,
// wrong key or any flipped bit, replayed or older timestamps are refused;
// timestamps strictly increase; the worked example of docs/LINK.md "Signing".
#include <gtest/gtest.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>

#include <vector>

#include "core/link/crc16.hpp"
#include "core/link/message_signing.hpp"
#include "samples.hpp"

using namespace link_test;

namespace {

using plink::MessageReject;

plink::SigningConfig config_with_key(uint8_t first, uint8_t link_id, uint8_t peer) {
  plink::SigningConfig c;
  c.enabled = true;
  for (size_t i = 0; i < plink::kLinkKeySize; ++i) c.key[i] = static_cast<uint8_t>(first + i);
  c.link_id = link_id;
  c.peer_link_id = peer;
  return c;
}

std::vector<uint8_t> signed_bytes(plink::LinkSigner& signer, const plink::Message& m,
                                  uint64_t clock) {
  const std::vector<uint8_t> plain = encode(m);
  uint8_t out[plink::kMaxRfPayload];
  size_t n = 0;
  EXPECT_EQ(signer.sign(plain.data(), plain.size(), clock, out, sizeof(out), &n), Status::kOk);
  return std::vector<uint8_t>(out, out + n);
}

void fix_crc(std::vector<uint8_t>* b) {
  const size_t body = b->size() - 2;
  const uint16_t crc = plink::crc16(b->data(), body);
  (*b)[body] = static_cast<uint8_t>(crc & 0xFFu);
  (*b)[body + 1] = static_cast<uint8_t>(crc >> 8);
}

MessageReject reject(plink::LinkSigner& rx, const std::vector<uint8_t>& b) {
  MessageReject why = MessageReject::kTooShort;
  EXPECT_FALSE(rx.accept(b.data(), b.size(), &why));
  return why;
}

TEST(LinkSigning, GoldenLayoutAndTagIsTruncatedHmac) {
  // Key 00 01 .. 1F, link id 0, timestamp 0x0123456789AB: the docs/LINK.md example.
  plink::LinkSigner gateway(config_with_key(0x00, 0, 1));
  const plink::Message y = sample_messages(false)[0];
  const std::vector<uint8_t> s = signed_bytes(gateway, y, 0x0123456789ABull);
  ASSERT_EQ(s.size(), 24u + plink::kSignatureSize);
  EXPECT_EQ(to_hex(s.data(), 22),
            "02 01 01 02 01 10 00 00 80 3E 00 00 C0 3F 40 E2 01 00 02 02 28 00");
  EXPECT_EQ(to_hex(s.data() + 22, 7), "00 AB 89 67 45 23 01");
  uint8_t key[32];
  for (int i = 0; i < 32; ++i) key[i] = static_cast<uint8_t>(i);
  uint8_t ref[EVP_MAX_MD_SIZE];
  unsigned int ref_n = 0;
  HMAC(EVP_sha256(), key, 32, s.data(), 29, ref, &ref_n);
  EXPECT_EQ(to_hex(s.data() + 29, 8), to_hex(ref, 8));
  EXPECT_EQ(to_hex(s.data() + 29, 8), "10 7F 85 7F C6 EF 2C C1");
  // The whole message, as docs/LINK.md "Signing" shows it (also checked with Python's hmac).
  EXPECT_EQ(to_hex(s.data(), s.size()),
            "02 01 01 02 01 10 00 00 80 3E 00 00 C0 3F 40 E2 01 00 02 02 28 00 00 AB 89 67 45 23 "
            "01 10 7F 85 7F C6 EF 2C C1 F7 C6");
  const uint16_t crc = plink::crc16(s.data(), 37);
  EXPECT_EQ(s[37], crc & 0xFFu);
  EXPECT_EQ(s[38], crc >> 8);
  // decode_message reads it as the same message, flags bit 0 set.
  plink::Message back{};
  MessageReject why = MessageReject::kTooShort;
  ASSERT_EQ(plink::decode_message(s.data(), s.size(), &back, &why), Status::kOk);
  EXPECT_EQ(back.flags, plink::kMessageFlagSigned);
  plink::Message expected = y;
  expected.flags = plink::kMessageFlagSigned;
  expect_same(expected, back);
  plink::SignatureFields f{};
  ASSERT_TRUE(plink::read_signature(s.data(), s.size(), &f));
  EXPECT_EQ(f.link_id, 0u);
  EXPECT_EQ(f.timestamp, 0x0123456789ABull);
}

TEST(LinkSigning, EveryTypeFitsTheRfPayloadSigned) {
  plink::LinkSigner signer(config_with_key(0x40, 0, 1));
  for (const auto& m : sample_messages(true)) {
    const std::vector<uint8_t> s = signed_bytes(signer, m, 0);
    EXPECT_LE(s.size(), plink::kMaxRfPayload);
    EXPECT_EQ(s.size(), encode(m).size() + plink::kSignatureSize);
  }
}

TEST(LinkSigning, AcceptsGenuineAndRefusesUnsignedWrongLinkWrongKeyAndReplays) {
  plink::LinkSigner gateway(config_with_key(0x10, 0, 1));
  plink::LinkSigner firmware(config_with_key(0x10, 1, 0));
  plink::LinkSigner rogue(config_with_key(0x11, 0, 1));      // wrong key
  plink::LinkSigner reflector(config_with_key(0x10, 1, 0));  // our own link id
  const plink::Message y = sample_messages(false)[0];
  const std::vector<uint8_t> first = signed_bytes(gateway, y, 1000);
  MessageReject why = MessageReject::kTooShort;
  EXPECT_TRUE(firmware.accept(first.data(), first.size(), &why));
  EXPECT_EQ(firmware.last_accepted(), 1000u);

  EXPECT_EQ(reject(firmware, encode(y)), MessageReject::kUnsigned);
  EXPECT_EQ(reject(firmware, signed_bytes(rogue, y, 5000)), MessageReject::kBadTag);
  EXPECT_EQ(reject(firmware, signed_bytes(reflector, y, 5000)), MessageReject::kUnknownLink);
  EXPECT_EQ(reject(firmware, first), MessageReject::kReplay);

  const std::vector<uint8_t> second = signed_bytes(gateway, y, 2000);
  const std::vector<uint8_t> third = signed_bytes(gateway, y, 3000);
  EXPECT_TRUE(firmware.accept(third.data(), third.size(), &why));
  EXPECT_EQ(reject(firmware, second), MessageReject::kReplay);  // older than the last accepted
  EXPECT_EQ(firmware.last_accepted(), 3000u);
}

TEST(LinkSigning, EveryFlippedBitOfTheSignedBytesOrTagIsABadTag) {
  plink::LinkSigner gateway(config_with_key(0x20, 0, 1));
  plink::LinkSigner firmware(config_with_key(0x20, 1, 0));
  const std::vector<uint8_t> good = signed_bytes(gateway, sample_messages(false)[1], 77);
  const size_t link_id_at = 6u + good[5];
  for (size_t byte = 0; byte + 2 < good.size(); ++byte) {
    if (byte == 1 || byte == 5 || byte == link_id_at)
      continue;  // flags, length, link id: own checks
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<uint8_t> b = good;
      b[byte] = static_cast<uint8_t>(b[byte] ^ (1u << bit));
      fix_crc(&b);  // an attacker can always fix the CRC
      EXPECT_EQ(reject(firmware, b), MessageReject::kBadTag) << "byte " << byte << " bit " << bit;
    }
  }
  MessageReject why = MessageReject::kTooShort;
  EXPECT_TRUE(firmware.accept(good.data(), good.size(), &why));  // nothing above raised the bar
}

TEST(LinkSigning, TimestampsStrictlyIncreaseAndFollowTheAcceptedOnes) {
  plink::LinkSigner firmware(config_with_key(0x30, 1, 0));
  plink::LinkSigner gateway(config_with_key(0x30, 0, 1));
  const plink::Message hb = sample_messages(false)[1];
  uint64_t last = 0;
  for (int i = 0; i < 5; ++i) {  // no clock: 1, 2, 3, ...
    signed_bytes(firmware, hb, 0);
    EXPECT_EQ(firmware.last_sent(), last + 1);
    last = firmware.last_sent();
  }
  const std::vector<uint8_t> g = signed_bytes(gateway, hb, 900000);
  MessageReject why = MessageReject::kTooShort;
  ASSERT_TRUE(firmware.accept(g.data(), g.size(), &why));
  signed_bytes(firmware, hb, 0);
  EXPECT_EQ(firmware.last_sent(), 900001u);  // follows the gateway's clock
  signed_bytes(gateway, hb, 10);             // clock behind: still increases
  EXPECT_EQ(gateway.last_sent(), 900001u);
  gateway.resume_after(5000000);
  signed_bytes(gateway, hb, 10);
  EXPECT_EQ(gateway.last_sent(), 5000001u);
  gateway.resume_after(plink::kMaxSignatureTimestamp);
  const std::vector<uint8_t> plain = encode(hb);
  uint8_t out[plink::kMaxRfPayload];
  size_t n = 1;
  EXPECT_EQ(gateway.sign(plain.data(), plain.size(), 0, out, sizeof(out), &n),
            Status::kInvalidArgument);
  EXPECT_EQ(n, 0u);
}

TEST(LinkSigning, SignRefusesSignedOrMalformedInputAndSmallBuffers) {
  plink::LinkSigner gateway(config_with_key(0x30, 0, 1));
  const std::vector<uint8_t> plain = encode(sample_messages(false)[0]);
  const std::vector<uint8_t> s = signed_bytes(gateway, sample_messages(false)[0], 0);
  uint8_t out[plink::kMaxRfPayload];
  size_t n = 0;
  EXPECT_EQ(gateway.sign(s.data(), s.size(), 0, out, sizeof(out), &n), Status::kInvalidArgument);
  EXPECT_EQ(gateway.sign(plain.data(), plain.size() - 1, 0, out, sizeof(out), &n),
            Status::kInvalidArgument);
  EXPECT_EQ(gateway.sign(plain.data(), plain.size(), 0, out, plain.size() + 14, &n),
            Status::kBufferTooSmall);
}

TEST(LinkSigning, DisabledAcceptsEverythingAndConfigIsValidated) {
  plink::SigningConfig off;
  plink::LinkSigner plain_end(off);
  const std::vector<uint8_t> b = encode(sample_messages(false)[0]);
  MessageReject why = MessageReject::kTooShort;
  EXPECT_TRUE(plain_end.accept(b.data(), b.size(), &why));
  EXPECT_TRUE(off.validate().is_ok());
  plink::SigningConfig on;
  on.enabled = true;
  EXPECT_STREQ(on.validate().field, "signing.key");
  on.key[31] = 1;
  EXPECT_TRUE(on.validate().is_ok());
  on.peer_link_id = on.link_id;
  EXPECT_STREQ(on.validate().field, "signing.peer_link_id");
}

TEST(LinkSigning, TimestampUnitsAreTenMicrosecondsSince2015) {
  const uint64_t epoch_us = plink::kSigningEpochUnixS * 1000000ull;
  EXPECT_EQ(plink::signing_timestamp_from_unix_us(0), 0u);
  EXPECT_EQ(plink::signing_timestamp_from_unix_us(epoch_us), 0u);
  EXPECT_EQ(plink::signing_timestamp_from_unix_us(epoch_us + 1000000u), 100000u);
  // 2026-01-01T00:00:00Z = 1767225600 s: 11 years of 10 us units, far below 2^48.
  EXPECT_EQ(plink::signing_timestamp_from_unix_us(1767225600ull * 1000000ull),
            (1767225600ull - 1420070400ull) * 100000ull);
}

TEST(LinkSigning, RejectNamesAreDistinct) {
  EXPECT_STREQ(plink::message_reject_name(MessageReject::kUnsigned), "unsigned");
  EXPECT_STREQ(plink::message_reject_name(MessageReject::kUnknownLink), "unknown_link");
  EXPECT_STREQ(plink::message_reject_name(MessageReject::kBadTag), "bad_tag");
  EXPECT_STREQ(plink::message_reject_name(MessageReject::kReplay), "replay");
}

}  // namespace

namespace {

TEST(LinkSigning, KeyHexParsing) {
  uint8_t key[plink::kLinkKeySize] = {};
  const std::string hex64 = "000102030405060708090a0b0c0d0e0f101112131415161718191A1B1C1D1E1F";
  ASSERT_EQ(plink::parse_link_key_hex(hex64.data(), hex64.size(), key), Status::kOk);
  for (size_t i = 0; i < plink::kLinkKeySize; ++i) EXPECT_EQ(key[i], i);
  const std::string with_newline = "  " + hex64 + "\n";
  EXPECT_EQ(plink::parse_link_key_hex(with_newline.data(), with_newline.size(), key), Status::kOk);
  const std::string short_key = hex64.substr(2);
  EXPECT_EQ(plink::parse_link_key_hex(short_key.data(), short_key.size(), key), Status::kMalformed);
  const std::string long_key = hex64 + "00";
  EXPECT_EQ(plink::parse_link_key_hex(long_key.data(), long_key.size(), key), Status::kMalformed);
  std::string bad = hex64;
  bad[10] = 'g';
  EXPECT_EQ(plink::parse_link_key_hex(bad.data(), bad.size(), key), Status::kMalformed);
  std::string inner_space = hex64;
  inner_space[32] = ' ';
  EXPECT_EQ(plink::parse_link_key_hex(inner_space.data(), inner_space.size(), key),
            Status::kMalformed);
}

}  // namespace
