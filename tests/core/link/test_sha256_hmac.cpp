// SHA-256 and HMAC-SHA256 of core/link: FIPS 180-4 / RFC 4231 vectors, and
// OpenSSL (SHA256, HMAC) as the reference over random keys, messages and
// update splits; constant_time_equal.
#include <gtest/gtest.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <openssl/sha.h>

#include <random>
#include <string>
#include <vector>

#include "core/link/hmac_sha256.hpp"
#include "core/link/sha256.hpp"
#include "link_test_util.hpp"

using namespace link_test;

namespace {

std::vector<uint8_t> bytes_of(const std::string& s) {
  return std::vector<uint8_t>(s.begin(), s.end());
}

std::string hex(const uint8_t* d, size_t n) {
  std::string out;
  char buf[3];
  for (size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof(buf), "%02x", d[i]);
    out += buf;
  }
  return out;
}

std::string sha_hex(const std::vector<uint8_t>& m) {
  uint8_t d[plink::kSha256DigestSize];
  plink::sha256(m.data(), m.size(), d);
  return hex(d, sizeof(d));
}

std::string hmac_hex(const std::vector<uint8_t>& key, const std::vector<uint8_t>& m) {
  uint8_t d[plink::kSha256DigestSize];
  plink::hmac_sha256(key.data(), key.size(), m.data(), m.size(), d);
  return hex(d, sizeof(d));
}

TEST(LinkSha256, Fips180Vectors) {
  EXPECT_EQ(sha_hex({}), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha_hex(bytes_of("abc")),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha_hex(bytes_of("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // One million 'a', fed in 1000-byte pieces.
  plink::Sha256 ctx;
  const std::vector<uint8_t> a(1000, 'a');
  for (int i = 0; i < 1000; ++i) ctx.update(a.data(), a.size());
  uint8_t d[32];
  ctx.finish(d);
  EXPECT_EQ(hex(d, 32), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(LinkSha256, MatchesOpenSslOverRandomInputsAndSplits) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const size_t n = std::uniform_int_distribution<size_t>(0, 300)(rng);
    std::vector<uint8_t> m(n);
    for (auto& b : m) b = static_cast<uint8_t>(rng());
    uint8_t ref[SHA256_DIGEST_LENGTH];
    SHA256(m.data(), m.size(), ref);
    plink::Sha256 ctx;
    size_t at = 0;
    while (at < n) {
      const size_t step = std::min(n - at, std::uniform_int_distribution<size_t>(0, 80)(rng));
      ctx.update(m.data() + at, step);
      at += step;
    }
    uint8_t d[32];
    ctx.finish(d);
    ASSERT_EQ(hex(d, 32), hex(ref, 32)) << "length " << n;
  }
}

TEST(LinkHmacSha256, Rfc4231Vectors) {
  EXPECT_EQ(hmac_hex(std::vector<uint8_t>(20, 0x0b), bytes_of("Hi There")),
            "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
  EXPECT_EQ(hmac_hex(bytes_of("Jefe"), bytes_of("what do ya want for nothing?")),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
  EXPECT_EQ(hmac_hex(std::vector<uint8_t>(20, 0xaa), std::vector<uint8_t>(50, 0xdd)),
            "773ea91e36800e46854db8ebd09181a72959098b3ef8c122d9635514ced565fe");
  std::vector<uint8_t> key4;
  for (uint8_t i = 1; i <= 25; ++i) key4.push_back(i);
  EXPECT_EQ(hmac_hex(key4, std::vector<uint8_t>(50, 0xcd)),
            "82558a389a443c0ea4cc819899f2083a85f0faa3e578f8077a2e3ff46729665b");
  // Test case 5: the tag truncated to 128 bits.
  EXPECT_EQ(
      hmac_hex(std::vector<uint8_t>(20, 0x0c), bytes_of("Test With Truncation")).substr(0, 32),
      "a3b6167473100ee06e0c796c2955552b");
  // Keys longer than a block are hashed first.
  EXPECT_EQ(hmac_hex(std::vector<uint8_t>(131, 0xaa),
                     bytes_of("Test Using Larger Than Block-Size Key - Hash Key First")),
            "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54");
  EXPECT_EQ(hmac_hex(std::vector<uint8_t>(131, 0xaa),
                     bytes_of("This is a test using a larger than block-size key and a larger "
                              "than block-size data. The key needs to be hashed before being "
                              "used by the HMAC algorithm.")),
            "9b09ffa71b942fcb27635fbcd5b0e944bfdc63644f0713938a7f51535c3a35e2");
}

TEST(LinkHmacSha256, MatchesOpenSslOverRandomKeysAndMessages) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<uint8_t> key(std::uniform_int_distribution<size_t>(0, 150)(rng));
    std::vector<uint8_t> m(std::uniform_int_distribution<size_t>(0, 200)(rng));
    for (auto& b : key) b = static_cast<uint8_t>(rng());
    for (auto& b : m) b = static_cast<uint8_t>(rng());
    uint8_t ref[EVP_MAX_MD_SIZE];
    unsigned int ref_n = 0;
    static const uint8_t kEmpty = 0;
    HMAC(EVP_sha256(), key.empty() ? &kEmpty : key.data(), static_cast<int>(key.size()), m.data(),
         m.size(), ref, &ref_n);
    ASSERT_EQ(ref_n, 32u);
    // The precomputed form, used twice to show it keeps no state between MACs.
    plink::HmacSha256 h;
    h.set_key(key.data(), key.size());
    uint8_t d[32];
    h.mac(m.data(), m.size(), d);
    ASSERT_EQ(hex(d, 32), hex(ref, 32)) << "key " << key.size() << " message " << m.size();
    h.mac(m.data(), m.size(), d);
    ASSERT_EQ(hex(d, 32), hex(ref, 32));
  }
}

TEST(LinkHmacSha256, ConstantTimeEqualFindsEveryDifference) {
  uint8_t a[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  uint8_t b[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_TRUE(plink::constant_time_equal(a, b, 8));
  EXPECT_TRUE(plink::constant_time_equal(a, b, 0));
  for (size_t i = 0; i < 8; ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      b[i] = static_cast<uint8_t>(b[i] ^ (1u << bit));
      EXPECT_FALSE(plink::constant_time_equal(a, b, 8)) << i << " " << bit;
      b[i] = a[i];
    }
  }
}

}  // namespace
