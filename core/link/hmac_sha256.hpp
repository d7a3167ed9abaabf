// HMAC-SHA256 (RFC 2104, FIPS 198-1) with the key's inner and outer pads
// hashed once (set_key), so each MAC of a short message costs two SHA-256
// compressions; and a constant-time comparison for tags.
#ifndef PASILLO_CORE_LINK_HMAC_SHA256_HPP
#define PASILLO_CORE_LINK_HMAC_SHA256_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/link/sha256.hpp"

namespace pasillo {
namespace core {
namespace link {

/// A keyed HMAC-SHA256: the chaining values after (key ^ ipad) and (key ^ opad).
class HmacSha256 {
 public:
  /// An HMAC with the empty key (call set_key()).
  HmacSha256();
  /// Sets the key: any length (longer than 64 bytes is hashed first, RFC 2104).
  void set_key(const uint8_t* key, size_t n);
  /// HMAC of `n` bytes into `out` (32 bytes).
  void mac(const uint8_t* data, size_t n, uint8_t out[kSha256DigestSize]) const;
  /// Forgets the key (zeroes the precomputed states).
  void clear();

 private:
  uint32_t inner_[8];
  uint32_t outer_[8];
};

/// One-shot HMAC-SHA256 of `n` bytes under a `key_n`-byte key.
void hmac_sha256(const uint8_t* key, size_t key_n, const uint8_t* data, size_t n,
                 uint8_t out[kSha256DigestSize]);

/// a[0..n) == b[0..n), in time independent of where they differ.
bool constant_time_equal(const uint8_t* a, const uint8_t* b, size_t n);

}  // namespace link
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_LINK_HMAC_SHA256_HPP
