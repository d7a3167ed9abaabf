// Message signing: the signature block, the tag and the freshness rule.
#include "core/link/message_signing.hpp"

#include "core/link/crc16.hpp"

namespace pasillo {
namespace core {
namespace link {

namespace {

constexpr size_t kOverhead = kMessageHeaderSize + kMessageCrcSize;
constexpr size_t kLinkIdSize = 1u;
static_assert(kLinkIdSize + kSignatureTimestampSize + kSignatureTagSize == kSignatureSize,
              "signature block layout");

/// Bytes the tag covers: header, payload, link id and timestamp [bytes].
size_t signed_span(const uint8_t* msg) {
  return kMessageHeaderSize + msg[5] + kLinkIdSize + kSignatureTimestampSize;
}

/// True when msg is a whole message of its length byte, signed or not as `signed_form`.
bool well_formed(const uint8_t* msg, size_t n, bool signed_form) {
  if (msg == nullptr || n < kOverhead) return false;
  const bool is_signed = (msg[1] & kMessageFlagSigned) != 0u;
  if (is_signed != signed_form) return false;
  return n == kOverhead + msg[5] + (signed_form ? kSignatureSize : 0u);
}

}  // namespace

ConfigCheck SigningConfig::validate() const {
  if (!enabled) return ConfigCheck::ok();
  uint32_t any = 0u;
  for (size_t i = 0; i < kLinkKeySize; ++i) any |= key[i];
  if (any == 0u) return ConfigCheck::fail("signing.key", "must not be all zero when enabled");
  if (link_id == peer_link_id) {
    return ConfigCheck::fail("signing.peer_link_id", "must differ from signing.link_id");
  }
  return ConfigCheck::ok();
}

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

}  // namespace

Status parse_link_key_hex(const char* text, size_t n, uint8_t out[kLinkKeySize]) {
  if (text == nullptr || out == nullptr) return Status::kInvalidArgument;
  size_t begin = 0u;
  while (begin < n && is_space(text[begin])) ++begin;
  size_t end = n;
  while (end > begin && is_space(text[end - 1u])) --end;
  if (end - begin != 2u * kLinkKeySize) return Status::kMalformed;
  uint8_t key[kLinkKeySize];
  for (size_t i = 0; i < kLinkKeySize; ++i) {
    const int hi = hex_value(text[begin + 2u * i]);
    const int lo = hex_value(text[begin + 2u * i + 1u]);
    if (hi < 0 || lo < 0) return Status::kMalformed;
    key[i] = static_cast<uint8_t>((hi << 4) | lo);
  }
  for (size_t i = 0; i < kLinkKeySize; ++i) out[i] = key[i];
  return Status::kOk;
}

uint64_t signing_timestamp_from_unix_us(uint64_t unix_us) {
  const uint64_t epoch_us = kSigningEpochUnixS * 1000000ull;
  if (unix_us <= epoch_us) return 0u;
  const uint64_t t = (unix_us - epoch_us) / 10u;
  return t > kMaxSignatureTimestamp ? kMaxSignatureTimestamp : t;
}

Status sign_message(const HmacSha256& key, uint8_t link_id, uint64_t timestamp, const uint8_t* msg,
                    size_t n, uint8_t* out, size_t capacity, size_t* written) {
  if (written != nullptr) *written = 0u;
  if (out == nullptr || written == nullptr || !well_formed(msg, n, false) ||
      timestamp > kMaxSignatureTimestamp) {
    return Status::kInvalidArgument;
  }
  const size_t total = n + kSignatureSize;
  if (total > kMaxRfPayload || capacity < total) return Status::kBufferTooSmall;
  const size_t body = n - kMessageCrcSize;  // header + payload
  for (size_t i = 0; i < body; ++i) out[i] = msg[i];
  out[1] = static_cast<uint8_t>(out[1] | kMessageFlagSigned);
  out[body] = link_id;
  for (size_t i = 0; i < kSignatureTimestampSize; ++i) {
    out[body + kLinkIdSize + i] = static_cast<uint8_t>((timestamp >> (8u * i)) & 0xFFu);
  }
  const size_t span = body + kLinkIdSize + kSignatureTimestampSize;
  uint8_t digest[kSha256DigestSize];
  key.mac(out, span, digest);
  for (size_t i = 0; i < kSignatureTagSize; ++i) out[span + i] = digest[i];
  const size_t crc_at = span + kSignatureTagSize;
  const uint16_t crc = crc16(out, crc_at);
  out[crc_at] = static_cast<uint8_t>(crc & 0xFFu);
  out[crc_at + 1u] = static_cast<uint8_t>(crc >> 8);
  *written = total;
  return Status::kOk;
}

bool read_signature(const uint8_t* msg, size_t n, SignatureFields* out) {
  if (!well_formed(msg, n, true) || out == nullptr) return false;
  const size_t at = kMessageHeaderSize + msg[5];
  out->link_id = msg[at];
  uint64_t t = 0u;
  for (size_t i = 0; i < kSignatureTimestampSize; ++i) {
    t |= static_cast<uint64_t>(msg[at + kLinkIdSize + i] & 0xFFu) << (8u * i);
  }
  out->timestamp = t;
  for (size_t i = 0; i < kSignatureTagSize; ++i) {
    out->tag[i] = msg[at + kLinkIdSize + kSignatureTimestampSize + i];
  }
  return true;
}

bool tag_matches(const HmacSha256& key, const uint8_t* msg, size_t n) {
  if (!well_formed(msg, n, true)) return false;
  const size_t span = signed_span(msg);
  uint8_t digest[kSha256DigestSize];
  key.mac(msg, span, digest);
  return constant_time_equal(digest, msg + span, kSignatureTagSize);
}

LinkSigner::LinkSigner(const SigningConfig& config)
    : hmac_(),
      enabled_(config.enabled),
      link_id_(config.link_id),
      peer_link_id_(config.peer_link_id),
      last_sent_(0u),
      last_accepted_(0u) {
  if (enabled_) hmac_.set_key(config.key, kLinkKeySize);
}

Status LinkSigner::sign(const uint8_t* msg, size_t n, uint64_t clock, uint8_t* out, size_t capacity,
                        size_t* written) {
  uint64_t t = clock;
  if (t <= last_sent_) t = last_sent_ + 1u;
  if (t <= last_accepted_) t = last_accepted_ + 1u;
  if (t > kMaxSignatureTimestamp) {
    if (written != nullptr) *written = 0u;
    return Status::kInvalidArgument;
  }
  const Status s = sign_message(hmac_, link_id_, t, msg, n, out, capacity, written);
  if (s == Status::kOk) last_sent_ = t;
  return s;
}

bool LinkSigner::accept(const uint8_t* msg, size_t n, MessageReject* why) {
  if (!enabled_) return true;
  SignatureFields fields;
  MessageReject reason = MessageReject::kUnsigned;
  if (!read_signature(msg, n, &fields)) {
    reason = MessageReject::kUnsigned;
  } else if (fields.link_id != peer_link_id_) {
    reason = MessageReject::kUnknownLink;
  } else if (!tag_matches(hmac_, msg, n)) {
    reason = MessageReject::kBadTag;
  } else if (fields.timestamp <= last_accepted_) {
    reason = MessageReject::kReplay;
  } else {
    last_accepted_ = fields.timestamp;
    return true;
  }
  if (why != nullptr) *why = reason;
  return false;
}

void LinkSigner::resume_after(uint64_t timestamp) {
  if (timestamp > last_sent_) last_sent_ = timestamp;
}

}  // namespace link
}  // namespace core
}  // namespace pasillo
