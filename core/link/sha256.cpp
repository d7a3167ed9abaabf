// SHA-256 compression and padding (FIPS 180-4 sections 4.2.2, 5.1.1, 6.2).
#include "core/link/sha256.hpp"

namespace pasillo {
namespace core {
namespace link {

namespace {

const uint32_t kRound[64] = {
    0x428a2f98u, 0x71374491u, 0xb5c0fbcfu, 0xe9b5dba5u, 0x3956c25bu, 0x59f111f1u, 0x923f82a4u,
    0xab1c5ed5u, 0xd807aa98u, 0x12835b01u, 0x243185beu, 0x550c7dc3u, 0x72be5d74u, 0x80deb1feu,
    0x9bdc06a7u, 0xc19bf174u, 0xe49b69c1u, 0xefbe4786u, 0x0fc19dc6u, 0x240ca1ccu, 0x2de92c6fu,
    0x4a7484aau, 0x5cb0a9dcu, 0x76f988dau, 0x983e5152u, 0xa831c66du, 0xb00327c8u, 0xbf597fc7u,
    0xc6e00bf3u, 0xd5a79147u, 0x06ca6351u, 0x14292967u, 0x27b70a85u, 0x2e1b2138u, 0x4d2c6dfcu,
    0x53380d13u, 0x650a7354u, 0x766a0abbu, 0x81c2c92eu, 0x92722c85u, 0xa2bfe8a1u, 0xa81a664bu,
    0xc24b8b70u, 0xc76c51a3u, 0xd192e819u, 0xd6990624u, 0xf40e3585u, 0x106aa070u, 0x19a4c116u,
    0x1e376c08u, 0x2748774cu, 0x34b0bcb5u, 0x391c0cb3u, 0x4ed8aa4au, 0x5b9cca4fu, 0x682e6ff3u,
    0x748f82eeu, 0x78a5636fu, 0x84c87814u, 0x8cc70208u, 0x90befffau, 0xa4506cebu, 0xbef9a3f7u,
    0xc67178f2u};

const uint32_t kInitial[8] = {0x6a09e667u, 0xbb67ae85u, 0x3c6ef372u, 0xa54ff53au,
                              0x510e527fu, 0x9b05688cu, 0x1f83d9abu, 0x5be0cd19u};

inline uint32_t rotr(uint32_t x, unsigned n) {
  return ((x >> n) | (x << (32u - n))) & 0xFFFFFFFFu;
}

/// Message schedule word r >= 16 in the rolling 16-word window.
inline void schedule(uint32_t* w, int r) {
  const uint32_t w15 = w[(r - 15) & 15];
  const uint32_t w2 = w[(r - 2) & 15];
  const uint32_t s0 = rotr(w15, 7) ^ rotr(w15, 18) ^ (w15 >> 3);
  const uint32_t s1 = rotr(w2, 17) ^ rotr(w2, 19) ^ (w2 >> 10);
  w[r & 15] = (w[r & 15] + s0 + w[(r - 7) & 15] + s1) & 0xFFFFFFFFu;
}

/// One round (FIPS 180-4 6.2.2 step 3): d += T1 becomes the new e, h = T1 + T2 the new a.
inline void round(uint32_t a, uint32_t b, uint32_t c, uint32_t* d, uint32_t e, uint32_t f,
                  uint32_t g, uint32_t* h, uint32_t k_plus_w) {
  const uint32_t big1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
  const uint32_t ch = (e & f) ^ (~e & g);
  const uint32_t t1 = (*h + big1 + ch + k_plus_w) & 0xFFFFFFFFu;
  const uint32_t big0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
  const uint32_t maj = (a & b) ^ (a & c) ^ (b & c);
  *d = (*d + t1) & 0xFFFFFFFFu;
  *h = (t1 + big0 + maj) & 0xFFFFFFFFu;
}

}  // namespace

Sha256::Sha256() : h_(), buffer_(), buffered_(0u), length_(0u) {
  reset();
}

void Sha256::reset() {
  for (int i = 0; i < 8; ++i) h_[i] = kInitial[i];
  buffered_ = 0u;
  length_ = 0u;
}

void Sha256::resume(const uint32_t state[8], uint64_t blocks) {
  for (int i = 0; i < 8; ++i) h_[i] = state[i];
  buffered_ = 0u;
  length_ = blocks * kSha256BlockSize;
}

void Sha256::compress(const uint8_t* block) {
  uint32_t w[16];
  for (int i = 0; i < 16; ++i) {
    w[i] = (static_cast<uint32_t>(block[4 * i] & 0xFFu) << 24) |
           (static_cast<uint32_t>(block[4 * i + 1] & 0xFFu) << 16) |
           (static_cast<uint32_t>(block[4 * i + 2] & 0xFFu) << 8) |
           static_cast<uint32_t>(block[4 * i + 3] & 0xFFu);
  }
  uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6], h = h_[7];
  // Eight rounds per pass, the working variables renamed instead of moved.
  for (int t = 0; t < 64; t += 8) {
    if (t >= 16) {
      for (int r = t; r < t + 8; ++r) schedule(w, r);
    }
    round(a, b, c, &d, e, f, g, &h, kRound[t + 0] + w[(t + 0) & 15]);
    round(h, a, b, &c, d, e, f, &g, kRound[t + 1] + w[(t + 1) & 15]);
    round(g, h, a, &b, c, d, e, &f, kRound[t + 2] + w[(t + 2) & 15]);
    round(f, g, h, &a, b, c, d, &e, kRound[t + 3] + w[(t + 3) & 15]);
    round(e, f, g, &h, a, b, c, &d, kRound[t + 4] + w[(t + 4) & 15]);
    round(d, e, f, &g, h, a, b, &c, kRound[t + 5] + w[(t + 5) & 15]);
    round(c, d, e, &f, g, h, a, &b, kRound[t + 6] + w[(t + 6) & 15]);
    round(b, c, d, &e, f, g, h, &a, kRound[t + 7] + w[(t + 7) & 15]);
  }
  const uint32_t v[8] = {a, b, c, d, e, f, g, h};
  for (int i = 0; i < 8; ++i) h_[i] = (h_[i] + v[i]) & 0xFFFFFFFFu;
}

void Sha256::update(const uint8_t* data, size_t n) {
  length_ += n;
  size_t i = 0u;
  if (buffered_ > 0u) {
    while (i < n && buffered_ < kSha256BlockSize) buffer_[buffered_++] = data[i++];
    if (buffered_ < kSha256BlockSize) return;
    compress(buffer_);
    buffered_ = 0u;
  }
  for (; i + kSha256BlockSize <= n; i += kSha256BlockSize) compress(data + i);
  while (i < n) buffer_[buffered_++] = data[i++];
}

void Sha256::finish(uint8_t out[kSha256DigestSize]) {
  const uint64_t bits = length_ * 8u;
  buffer_[buffered_++] = 0x80u;
  if (buffered_ > kSha256BlockSize - 8u) {
    while (buffered_ < kSha256BlockSize) buffer_[buffered_++] = 0u;
    compress(buffer_);
    buffered_ = 0u;
  }
  while (buffered_ < kSha256BlockSize - 8u) buffer_[buffered_++] = 0u;
  for (int i = 0; i < 8; ++i) {
    buffer_[kSha256BlockSize - 1u - static_cast<size_t>(i)] =
        static_cast<uint8_t>((bits >> (8 * i)) & 0xFFu);
  }
  compress(buffer_);
  buffered_ = 0u;
  for (int i = 0; i < 8; ++i) {
    for (int k = 0; k < 4; ++k) {
      out[4 * i + k] = static_cast<uint8_t>((h_[i] >> (24 - 8 * k)) & 0xFFu);
    }
  }
}

void sha256(const uint8_t* data, size_t n, uint8_t out[kSha256DigestSize]) {
  Sha256 ctx;
  ctx.update(data, n);
  ctx.finish(out);
}

}  // namespace link
}  // namespace core
}  // namespace pasillo
