// XBee API frames: 0x7E, 16-bit big-endian length, frame data, checksum
// 0xFF - (sum & 0xFF); API mode 2 escapes 0x7E 0x7D 0x11 0x13 as 0x7D, b^0x20
// (length and checksum are computed on the unescaped bytes).
#ifndef PASILLO_CORE_LINK_XBEE_FRAME_HPP
#define PASILLO_CORE_LINK_XBEE_FRAME_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/status.hpp"

namespace pasillo {
namespace core {
namespace link {

constexpr uint8_t kStartDelimiter = 0x7Eu;
constexpr uint8_t kEscape = 0x7Du;
constexpr uint8_t kXon = 0x11u;
constexpr uint8_t kXoff = 0x13u;
constexpr uint8_t kEscapeXor = 0x20u;

/// API mode 1 (no escaping) or 2 (escaped), as the radio's AP parameter.
enum class ApiMode : uint8_t { kUnescaped = 1, kEscaped = 2 };

/// Largest frame data the parser keeps (API identifier + fields) [bytes].
constexpr size_t kMaxFrameData = 128;
/// Largest encoded frame: delimiter + every other byte escaped [bytes].
constexpr size_t kMaxEncodedFrame = 1u + 2u * (2u + kMaxFrameData + 1u);

/// XBee checksum of frame data: 0xFF - (sum & 0xFF).
uint8_t xbee_checksum(const uint8_t* frame_data, size_t n);

/// True if `byte` must be escaped in API mode 2.
inline bool needs_escape(uint8_t byte) {
  return byte == kStartDelimiter || byte == kEscape || byte == kXon || byte == kXoff;
}

/// Frames `n` bytes of frame data (1..kMaxFrameData) into `out`; sets *written.
Status encode_frame(const uint8_t* frame_data, size_t n, ApiMode mode, uint8_t* out,
                    size_t capacity, size_t* written);

/// Why the frame parser dropped bytes or a frame.
enum class FrameReject : uint8_t {
  kChecksum = 0,  ///< the checksum byte did not match
  kLength,        ///< length 0 or above kMaxFrameData
  kInterrupted,   ///< a 0x7E arrived inside a frame (the new frame is parsed)
  kTimeout,       ///< no byte within the inter-byte timeout; partial frame dropped
  kBadEscape,     ///< API mode 2: 0x7D followed by a byte that is never escaped
  kGarbage,       ///< bytes outside any frame (counted per run of bytes)
};
/// Number of FrameReject values.
constexpr size_t kFrameRejectCount = 6;
/// Stable lower-case name of a reason, for logs and telemetry.
const char* frame_reject_name(FrameReject reason);

/// Counters of a FrameParser since construction or reset().
struct FrameStats {
  uint32_t good;                         ///< frames whose checksum matched
  uint32_t rejected[kFrameRejectCount];  ///< rejections, indexed by FrameReject
  uint32_t discarded_bytes;              ///< bytes that did not end in a good frame
  uint32_t good_bytes;                   ///< wire bytes of good frames, delimiter included
  uint32_t total_rejected() const;       ///< sum of rejected[]
};

/// Byte-at-a-time XBee API frame parser. Resynchronises on every 0x7E, drops
/// a partial frame when more than `timeout_ms` pass between two of its bytes.
/// API mode 2: a 0x7E anywhere inside a frame rejects it (kInterrupted) and
/// starts a new frame. API mode 1: a 0x7E cannot be told from data, so the
/// parser trusts the length field: a 0x7E starts a new frame only while idle
/// or in place of the length high byte (always 0x00 for lengths <= 128);
/// inside the length low byte, data and checksum it is data. When such a
/// frame then fails (kChecksum or kLength) the parser replays its bytes from
/// the first 0x7E among them, so a frame swallowed by a damaged one is still
/// found (if a replay completes a frame with bytes left over, the rest is
/// parsed by the next feed(), so feed() still returns one frame at a time).
/// Every wire byte ends up in good_bytes, discarded_bytes or pending_bytes().
class FrameParser {
 public:
  /// Default inter-byte timeout [ms].
  static constexpr uint32_t kDefaultTimeoutMs = 100u;

  explicit FrameParser(ApiMode mode = ApiMode::kEscaped, uint32_t timeout_ms = kDefaultTimeoutMs);

  /// Feeds one byte received at `now_ms` (any monotonic clock, wraps allowed).
  /// Returns true when it completed a good frame: data()/size() until the next feed().
  bool feed(uint8_t byte, uint32_t now_ms);
  /// Drops a partial frame older than the timeout without a new byte; true if dropped.
  bool poll(uint32_t now_ms);

  /// Frame data of the last good frame (API identifier first).
  const uint8_t* data() const { return buffer_; }
  /// Bytes in data() [bytes].
  size_t size() const { return size_; }
  /// Counters.
  const FrameStats& stats() const { return stats_; }
  /// Reason of the most recent rejection (valid once stats().total_rejected() > 0).
  FrameReject last_reject() const { return last_reject_; }
  /// Bytes received but not yet counted as good or discarded: the partial
  /// frame, plus (mode 1) bytes replayed after a recovered frame that the next
  /// feed() parses [bytes]. bytes fed == good_bytes + discarded_bytes + this.
  size_t pending_bytes() const;
  /// Forgets the partial frame and the counters.
  void reset();
  /// The API mode in use.
  ApiMode mode() const { return mode_; }

 private:
  enum class State : uint8_t { kIdle, kLengthHigh, kLengthLow, kData, kChecksum };
  /// What one byte did to the state machine.
  enum class Step : uint8_t { kNone, kStarted, kGood, kReplay };
  /// Mode 1 byte queue: the current frame's bytes after its delimiter (kept
  /// for a replay) and bytes not yet parsed. At most one frame plus one frame
  /// of backlog is ever held (see feed_unescaped) [bytes].
  static constexpr size_t kQueueCapacity = 2u * (2u + kMaxFrameData + 1u) + 2u;
  Step step(uint8_t byte);
  bool feed_unescaped(uint8_t byte);
  void start_frame();
  void reject(FrameReject reason);

  ApiMode mode_;
  uint32_t timeout_ms_;
  State state_ = State::kIdle;
  bool escape_next_ = false;
  bool in_garbage_ = false;
  uint32_t last_byte_ms_ = 0;
  uint16_t length_ = 0;       ///< length field of the frame being parsed [bytes]
  size_t size_ = 0;           ///< bytes of the last good frame in buffer_ [bytes]
  size_t work_size_ = 0;      ///< bytes of the frame being parsed in buffer_ [bytes]
  uint32_t frame_bytes_ = 0;  ///< wire bytes of the frame being parsed, delimiter included
  uint8_t sum_ = 0;
  FrameReject last_reject_ = FrameReject::kChecksum;
  FrameStats stats_{};
  uint8_t buffer_[kMaxFrameData] = {};
  size_t queue_n_ = 0;     ///< bytes in queue_
  size_t queue_pos_ = 0;   ///< next queue_ byte to parse
  size_t queue_from_ = 0;  ///< first byte after the current frame's delimiter
  uint8_t queue_[kQueueCapacity] = {};
};

}  // namespace link
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_LINK_XBEE_FRAME_HPP
