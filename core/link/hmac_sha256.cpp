// HMAC-SHA256 over precomputed pad states; constant-time tag comparison.
#include "core/link/hmac_sha256.hpp"

namespace pasillo {
namespace core {
namespace link {

namespace {

/// Zeroes key material so the compiler cannot drop the stores.
void wipe(uint8_t* p, size_t n) {
  volatile uint8_t* v = p;
  for (size_t i = 0; i < n; ++i) v[i] = 0u;
}

}  // namespace

HmacSha256::HmacSha256() : inner_(), outer_() {
  set_key(nullptr, 0u);
}

void HmacSha256::set_key(const uint8_t* key, size_t n) {
  uint8_t block[kSha256BlockSize] = {};
  if (n > kSha256BlockSize) {
    sha256(key, n, block);
  } else {
    for (size_t i = 0; i < n; ++i) block[i] = key[i];
  }
  Sha256 ctx;
  for (size_t i = 0; i < kSha256BlockSize; ++i) block[i] = static_cast<uint8_t>(block[i] ^ 0x36u);
  ctx.update(block, kSha256BlockSize);
  for (int i = 0; i < 8; ++i) inner_[i] = ctx.state()[i];
  ctx.reset();
  // (k ^ 0x36) ^ (0x36 ^ 0x5c) == k ^ 0x5c
  for (size_t i = 0; i < kSha256BlockSize; ++i) block[i] = static_cast<uint8_t>(block[i] ^ 0x6Au);
  ctx.update(block, kSha256BlockSize);
  for (int i = 0; i < 8; ++i) outer_[i] = ctx.state()[i];
  wipe(block, sizeof(block));
}

void HmacSha256::mac(const uint8_t* data, size_t n, uint8_t out[kSha256DigestSize]) const {
  Sha256 ctx;
  ctx.resume(inner_, 1u);
  ctx.update(data, n);
  uint8_t inner_digest[kSha256DigestSize];
  ctx.finish(inner_digest);
  ctx.resume(outer_, 1u);
  ctx.update(inner_digest, sizeof(inner_digest));
  ctx.finish(out);
}

void HmacSha256::clear() {
  volatile uint32_t* a = inner_;
  volatile uint32_t* b = outer_;
  for (int i = 0; i < 8; ++i) {
    a[i] = 0u;
    b[i] = 0u;
  }
}

void hmac_sha256(const uint8_t* key, size_t key_n, const uint8_t* data, size_t n,
                 uint8_t out[kSha256DigestSize]) {
  HmacSha256 h;
  h.set_key(key, key_n);
  h.mac(data, n, out);
  h.clear();
}

bool constant_time_equal(const uint8_t* a, const uint8_t* b, size_t n) {
  uint32_t diff = 0u;
  for (size_t i = 0; i < n; ++i) diff |= static_cast<uint32_t>((a[i] ^ b[i]) & 0xFFu);
  return diff == 0u;
}

}  // namespace link
}  // namespace core
}  // namespace pasillo
