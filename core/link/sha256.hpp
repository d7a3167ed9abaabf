// SHA-256 (FIPS 180-4) for message signing: a streaming context in fixed
// storage (no heap), bytes in with update(), the 32-byte digest out with
// finish(). The block schedule is a rolling 16-word window to keep the
// firmware's stack small.
#ifndef PASILLO_CORE_LINK_SHA256_HPP
#define PASILLO_CORE_LINK_SHA256_HPP

#include <stddef.h>
#include <stdint.h>

namespace pasillo {
namespace core {
namespace link {

/// Digest and block sizes of SHA-256 [bytes].
constexpr size_t kSha256DigestSize = 32u;
constexpr size_t kSha256BlockSize = 64u;

class Sha256 {
 public:
  /// A context ready for update() (the FIPS 180-4 initial hash value).
  Sha256();
  /// Starts over.
  void reset();
  /// A context whose chaining value is `state` after `blocks` whole blocks (HMAC precomputation).
  void resume(const uint32_t state[8], uint64_t blocks);
  /// Hashes `n` more bytes.
  void update(const uint8_t* data, size_t n);
  /// Pads, writes the 32-byte digest to `out`; the context must be reset() before reuse.
  void finish(uint8_t out[kSha256DigestSize]);
  /// The chaining value (valid after whole blocks only, as for resume()).
  const uint32_t* state() const { return h_; }

 private:
  void compress(const uint8_t* block);

  uint32_t h_[8];
  uint8_t buffer_[kSha256BlockSize];
  size_t buffered_;
  uint64_t length_;  // bytes hashed [bytes]
};

/// One-shot digest of `n` bytes.
void sha256(const uint8_t* data, size_t n, uint8_t out[kSha256DigestSize]);

}  // namespace link
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_LINK_SHA256_HPP
