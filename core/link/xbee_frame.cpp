// XBee API frame encoder and byte-at-a-time parser (API modes 1 and 2).
#include "core/link/xbee_frame.hpp"

namespace pasillo {
namespace core {
namespace link {

namespace {

bool put(uint8_t byte, ApiMode mode, uint8_t* out, size_t capacity, size_t* pos) {
  if (mode == ApiMode::kEscaped && needs_escape(byte)) {
    if (capacity - *pos < 2u) return false;
    out[(*pos)++] = kEscape;
    out[(*pos)++] = static_cast<uint8_t>(byte ^ kEscapeXor);
    return true;
  }
  if (capacity - *pos < 1u) return false;
  out[(*pos)++] = byte;
  return true;
}

}  // namespace

uint8_t xbee_checksum(const uint8_t* frame_data, size_t n) {
  uint8_t sum = 0;
  for (size_t i = 0; i < n; ++i) sum = static_cast<uint8_t>(sum + frame_data[i]);
  return static_cast<uint8_t>(0xFFu - sum);
}

Status encode_frame(const uint8_t* frame_data, size_t n, ApiMode mode, uint8_t* out,
                    size_t capacity, size_t* written) {
  if (written != nullptr) *written = 0;
  if (frame_data == nullptr || out == nullptr || written == nullptr || n == 0u ||
      n > kMaxFrameData || (mode != ApiMode::kUnescaped && mode != ApiMode::kEscaped)) {
    return Status::kInvalidArgument;
  }
  size_t pos = 0;
  if (capacity < 1u) return Status::kBufferTooSmall;
  out[pos++] = kStartDelimiter;
  bool ok = put(static_cast<uint8_t>(n >> 8), mode, out, capacity, &pos) &&
            put(static_cast<uint8_t>(n & 0xFFu), mode, out, capacity, &pos);
  for (size_t i = 0; ok && i < n; ++i) ok = put(frame_data[i], mode, out, capacity, &pos);
  ok = ok && put(xbee_checksum(frame_data, n), mode, out, capacity, &pos);
  if (!ok) return Status::kBufferTooSmall;
  *written = pos;
  return Status::kOk;
}

const char* frame_reject_name(FrameReject reason) {
  switch (reason) {
    case FrameReject::kChecksum: return "checksum";
    case FrameReject::kLength: return "length";
    case FrameReject::kInterrupted: return "interrupted";
    case FrameReject::kTimeout: return "timeout";
    case FrameReject::kBadEscape: return "bad_escape";
    case FrameReject::kGarbage: return "garbage";
  }
  return "unknown";
}

uint32_t FrameStats::total_rejected() const {
  uint32_t total = 0;
  for (size_t i = 0; i < kFrameRejectCount; ++i) total += rejected[i];
  return total;
}

FrameParser::FrameParser(ApiMode mode, uint32_t timeout_ms)
    : mode_(mode), timeout_ms_(timeout_ms) {}

void FrameParser::reset() {
  state_ = State::kIdle;
  escape_next_ = false;
  in_garbage_ = false;
  last_byte_ms_ = 0;
  length_ = 0;
  size_ = 0;
  work_size_ = 0;
  frame_bytes_ = 0;
  sum_ = 0;
  queue_n_ = 0;
  queue_pos_ = 0;
  queue_from_ = 0;
  last_reject_ = FrameReject::kChecksum;
  stats_ = FrameStats{};
}

void FrameParser::start_frame() {
  state_ = State::kLengthHigh;
  escape_next_ = false;
  in_garbage_ = false;
  length_ = 0;
  work_size_ = 0;
  sum_ = 0;
  frame_bytes_ = 1u;  // the delimiter
}

void FrameParser::reject(FrameReject reason) {
  stats_.rejected[static_cast<size_t>(reason)]++;
  last_reject_ = reason;
  stats_.discarded_bytes += frame_bytes_;
  frame_bytes_ = 0;
  state_ = State::kIdle;
  escape_next_ = false;
}

bool FrameParser::poll(uint32_t now_ms) {
  if (state_ == State::kIdle) return false;
  if (static_cast<uint32_t>(now_ms - last_byte_ms_) <= timeout_ms_) return false;
  reject(FrameReject::kTimeout);
  return true;
}

bool FrameParser::feed(uint8_t byte, uint32_t now_ms) {
  poll(now_ms);
  last_byte_ms_ = now_ms;
  if (mode_ == ApiMode::kUnescaped) return feed_unescaped(byte);
  return step(byte) == Step::kGood;
}

FrameParser::Step FrameParser::step(uint8_t byte) {
  if (state_ == State::kIdle) {
    if (byte == kStartDelimiter) {
      start_frame();
      return Step::kStarted;
    }
    if (!in_garbage_) {
      in_garbage_ = true;
      stats_.rejected[static_cast<size_t>(FrameReject::kGarbage)]++;
      last_reject_ = FrameReject::kGarbage;
    }
    stats_.discarded_bytes++;
    return Step::kNone;
  }
  if (byte == kStartDelimiter && (mode_ == ApiMode::kEscaped || state_ == State::kLengthHigh)) {
    reject(FrameReject::kInterrupted);
    start_frame();
    return Step::kStarted;
  }
  frame_bytes_++;
  uint8_t value = byte;
  if (mode_ == ApiMode::kEscaped) {
    if (escape_next_) {
      escape_next_ = false;
      value = static_cast<uint8_t>(byte ^ kEscapeXor);
      if (!needs_escape(value)) {
        reject(FrameReject::kBadEscape);
        return Step::kNone;
      }
    } else if (byte == kEscape) {
      escape_next_ = true;
      return Step::kNone;
    }
  }
  switch (state_) {
    case State::kLengthHigh:
      length_ = static_cast<uint16_t>(value << 8);
      state_ = State::kLengthLow;
      return Step::kNone;
    case State::kLengthLow:
      length_ = static_cast<uint16_t>(length_ | value);
      if (length_ == 0u || length_ > kMaxFrameData) {
        reject(FrameReject::kLength);
        return mode_ == ApiMode::kUnescaped ? Step::kReplay : Step::kNone;
      }
      state_ = State::kData;
      return Step::kNone;
    case State::kData:
      buffer_[work_size_++] = value;
      sum_ = static_cast<uint8_t>(sum_ + value);
      if (work_size_ == length_) state_ = State::kChecksum;
      return Step::kNone;
    case State::kChecksum: {
      if (static_cast<uint8_t>(0xFFu - sum_) != value) {
        reject(FrameReject::kChecksum);
        return mode_ == ApiMode::kUnescaped ? Step::kReplay : Step::kNone;
      }
      size_ = work_size_;
      stats_.good++;
      stats_.good_bytes += frame_bytes_;
      frame_bytes_ = 0;
      state_ = State::kIdle;
      return Step::kGood;
    }
    case State::kIdle: break;
  }
  return Step::kNone;
}

// Mode 1: every byte goes through queue_, which keeps the current frame's
// bytes. When a frame fails (kChecksum, kLength) it may have swallowed the
// delimiter of a real frame: parsing rewinds to the first 0x7E among its bytes.
// A good frame stops the loop; leftover bytes wait for the next feed(), which
// appends one byte and parses at least one, so the backlog never grows.
bool FrameParser::feed_unescaped(uint8_t byte) {
  if (queue_n_ == kQueueCapacity) {
    // Unreachable by the argument above; kept so that no input can overrun.
    stats_.discarded_bytes += static_cast<uint32_t>(queue_n_ - queue_pos_);
    if (state_ != State::kIdle) reject(FrameReject::kLength);
    queue_n_ = 0;
    queue_pos_ = 0;
    queue_from_ = 0;
  }
  queue_[queue_n_++] = byte;
  bool good = false;
  while (!good && queue_pos_ < queue_n_) {
    const Step result = step(queue_[queue_pos_++]);
    if (result == Step::kGood) {
      good = true;
    } else if (result == Step::kStarted) {
      queue_from_ = queue_pos_;
    } else if (result == Step::kReplay) {
      size_t j = queue_from_;
      while (j < queue_pos_ && queue_[j] != kStartDelimiter) ++j;
      if (j < queue_pos_) {
        // Bytes j.. were counted as discarded by the rejection; they are parsed again.
        stats_.discarded_bytes -= static_cast<uint32_t>(queue_pos_ - j);
        start_frame();
        queue_pos_ = j + 1u;
        queue_from_ = queue_pos_;
      }
    }
  }
  const size_t keep = state_ == State::kIdle ? queue_pos_ : queue_from_;
  for (size_t i = keep; i < queue_n_; ++i) queue_[i - keep] = queue_[i];
  queue_n_ -= keep;
  queue_pos_ -= keep;
  queue_from_ = state_ == State::kIdle ? 0u : queue_from_ - keep;
  return good;
}

size_t FrameParser::pending_bytes() const {
  return (state_ == State::kIdle ? 0u : frame_bytes_) + (queue_n_ - queue_pos_);
}

}  // namespace link
}  // namespace core
}  // namespace pasillo
