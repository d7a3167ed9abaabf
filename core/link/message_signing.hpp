// Authenticated link messages, in the manner of MAVLink 2 signing. A signed
// message (flags bit 0) carries, between its payload and its CRC-16:
//   link id u8 | timestamp u48 LE | tag[8] = HMAC-SHA256(key, header..timestamp)[0..8)
// The timestamp counts 10 us since 2015-01-01T00:00:00Z (MAVLink's epoch)
// when the sender has a clock, and is strictly increasing per sender in any
// case; a receiver acts on a message only when it is signed, comes from the
// peer's link id, has the right tag (compared in constant time) and a
// timestamp newer than the last one it accepted. See docs/LINK.md "Signing".
#ifndef PASILLO_CORE_LINK_MESSAGE_SIGNING_HPP
#define PASILLO_CORE_LINK_MESSAGE_SIGNING_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/params.hpp"
#include "core/common/status.hpp"
#include "core/link/hmac_sha256.hpp"
#include "core/link/messages.hpp"

namespace pasillo {
namespace core {
namespace link {

/// The per-vehicle secret [bytes].
constexpr size_t kLinkKeySize = 32u;
/// Truncated tag and timestamp sizes [bytes].
constexpr size_t kSignatureTagSize = 8u;
constexpr size_t kSignatureTimestampSize = 6u;
/// Largest timestamp (48 bits: 89 years of 10 us units) [10 us].
constexpr uint64_t kMaxSignatureTimestamp = 0xFFFFFFFFFFFFull;
/// The signing epoch, 2015-01-01T00:00:00Z, in Unix time [s].
constexpr uint64_t kSigningEpochUnixS = 1420070400ull;

/// Signing of one end of the link. Ranges and docs: kSigningParams (a `signing:` section).
struct SigningConfig {
  bool enabled = false;            ///< sign what is sent; act only on authentic, fresh messages
  uint8_t key[kLinkKeySize] = {};  ///< per-vehicle secret (32 random bytes)
  uint8_t link_id = 0u;            ///< link id this end signs with (gateway 0, firmware 1)
  uint8_t peer_link_id = 1u;       ///< the only link id accepted from the other end

  /// Ok, or "signing.key" (all zero) / "signing.peer_link_id" (equal to link_id) when enabled.
  ConfigCheck validate() const;
};

/// The description of SigningConfig, shared by the firmware's and the gateway's `signing:`
/// (signing_params.cpp); its key_file is a text key the host's loader reads.
extern const ParamTable kSigningParams;

/// The signature block of a signed message.
struct SignatureFields {
  uint8_t link_id;     ///< sender's link id
  uint64_t timestamp;  ///< [10 us since kSigningEpochUnixS]
  uint8_t tag[kSignatureTagSize];
};

/// A key written as 64 hex digits (either case), optionally surrounded by whitespace
/// (a key file's trailing newline); kMalformed for anything else.
Status parse_link_key_hex(const char* text, size_t n, uint8_t out[kLinkKeySize]);

/// Signing timestamp of a Unix time [us] -> [10 us since 2015-01-01]; 0 before the epoch.
uint64_t signing_timestamp_from_unix_us(uint64_t unix_us);

/// Signs an encoded unsigned message `msg` (n bytes, as encode_message wrote it) into `out`:
/// flags bit 0 set, the signature block inserted, the CRC recomputed; *written = n + 15.
Status sign_message(const HmacSha256& key, uint8_t link_id, uint64_t timestamp, const uint8_t* msg,
                    size_t n, uint8_t* out, size_t capacity, size_t* written);

/// Reads the signature block of a message that decode_message accepted; false if unsigned.
bool read_signature(const uint8_t* msg, size_t n, SignatureFields* out);

/// True when the tag of a decoded signed message is right (constant-time comparison).
bool tag_matches(const HmacSha256& key, const uint8_t* msg, size_t n);

/// One end of a signed link: signs with strictly increasing timestamps, accepts only
/// authentic, fresh messages from the peer. Holds the key's HMAC pad states, not the key.
class LinkSigner {
 public:
  explicit LinkSigner(const SigningConfig& config);

  bool enabled() const { return enabled_; }
  /// Signs `msg` (encoded, unsigned) with timestamp max(clock, last sent + 1, last accepted
  /// + 1): `clock` is the sender's signing time [10 us], 0 for a sender with no clock.
  /// kInvalidArgument after the 48-bit counter is exhausted.
  Status sign(const uint8_t* msg, size_t n, uint64_t clock, uint8_t* out, size_t capacity,
              size_t* written);
  /// A decoded message from the line: true when it may be acted on; else *why is
  /// kUnsigned, kUnknownLink, kBadTag or kReplay. Signing disabled: always true.
  bool accept(const uint8_t* msg, size_t n, MessageReject* why);

  /// Last timestamp signed / accepted [10 us] (0: none yet).
  uint64_t last_sent() const { return last_sent_; }
  uint64_t last_accepted() const { return last_accepted_; }
  /// Continues after `timestamp` (restored from persisted state): the next one is larger.
  void resume_after(uint64_t timestamp);

 private:
  HmacSha256 hmac_;
  bool enabled_;
  uint8_t link_id_;
  uint8_t peer_link_id_;
  uint64_t last_sent_;
  uint64_t last_accepted_;
};

}  // namespace link
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_LINK_MESSAGE_SIGNING_HPP
