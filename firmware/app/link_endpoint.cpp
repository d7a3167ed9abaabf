// Link endpoint: frame parsing, message decoding and the transmit queue.
#include "firmware/app/link_endpoint.hpp"

namespace pasillo {
namespace firmware {

namespace link = core::link;

core::ConfigCheck LinkConfig::validate() const {
  return core::params_check(kLinkParams, this, "link.");
}

uint32_t LinkStats::bad() const {
  uint32_t total = frame_rejects + unexpected_messages;
  for (size_t i = 0; i < link::kMessageRejectCount; ++i) total += message_rejects[i];
  return total;
}

LinkEndpoint::LinkEndpoint(const LinkConfig& config, const link::SigningConfig& signing)
    : config_(config),
      parser_(config.api_mode, config.frame_timeout_ms),
      signer_(signing),
      parser_rejects_seen_(0u),
      sequence_(0u),
      stats_(),
      last_reject_(link::MessageReject::kTooShort),
      tx_(),
      tx_head_(0u),
      tx_count_(0u) {}

void LinkEndpoint::count_frame_rejects() {
  const uint32_t total = parser_.stats().total_rejected();
  // kGarbage counts runs of bytes outside frames; they are noise, not frames, but a
  // corrupted frame shows up as one, so every parser rejection counts as bad.
  stats_.frame_rejects += total - parser_rejects_seen_;
  parser_rejects_seen_ = total;
}

bool LinkEndpoint::feed(uint8_t byte, uint32_t now_ms, link::Message* out) {
  const bool complete = parser_.feed(byte, now_ms);
  count_frame_rejects();
  if (!complete) return false;
  const uint8_t* rf = nullptr;
  size_t rf_length = 0u;
  if (link::rf_payload(parser_.data(), parser_.size(), &rf, &rf_length) != core::Status::kOk) {
    ++stats_.ignored_frames;
    return false;
  }
  link::Message msg;
  link::MessageReject why = link::MessageReject::kTooShort;
  // Structure and CRC first (cheap), then the tag and the timestamp.
  if (link::decode_message(rf, rf_length, &msg, &why) != core::Status::kOk ||
      !signer_.accept(rf, rf_length, &why)) {
    count_reject(why);
    return false;
  }
  if (msg.type != link::MessageType::kYawSetpoint && msg.type != link::MessageType::kHeartbeat &&
      msg.type != link::MessageType::kLaserCommand) {
    ++stats_.unexpected_messages;
    return false;
  }
  ++stats_.messages_good;
  if (out != nullptr) *out = msg;
  return true;
}

void LinkEndpoint::count_reject(link::MessageReject why) {
  const size_t index = static_cast<size_t>(why);
  if (index < link::kMessageRejectCount) ++stats_.message_rejects[index];
  last_reject_ = why;
}

void LinkEndpoint::poll(uint32_t now_ms) {
  parser_.poll(now_ms);
  count_frame_rejects();
}

bool LinkEndpoint::enqueue(const uint8_t* bytes, size_t n) {
  if (n > kLinkTxQueueBytes - tx_count_) return false;
  for (size_t i = 0; i < n; ++i) {
    tx_[(tx_head_ + tx_count_) % kLinkTxQueueBytes] = bytes[i];
    ++tx_count_;
  }
  return true;
}

bool LinkEndpoint::send(link::Message msg) {
  msg.sequence = sequence_;
  uint8_t payload[link::kMaxRfPayload];
  size_t payload_length = 0u;
  if (link::encode_message(msg, payload, sizeof(payload), &payload_length) != core::Status::kOk) {
    ++stats_.tx_dropped;
    return false;
  }
  uint8_t signed_payload[link::kMaxRfPayload];
  const uint8_t* rf = payload;
  if (signer_.enabled()) {
    // No clock of its own: timestamps continue from the last one accepted from the ground.
    if (signer_.sign(payload, payload_length, 0u, signed_payload, sizeof(signed_payload),
                     &payload_length) != core::Status::kOk) {
      ++stats_.tx_dropped;
      return false;
    }
    rf = signed_payload;
  }
  link::TransmitRequest request;
  request.frame_id = 0u;
  request.destination64 = config_.ground_address64;
  request.destination16 = link::kUnknown16;
  request.broadcast_radius = 0u;
  request.options = 0u;
  request.rf_data = rf;
  request.rf_length = payload_length;
  uint8_t frame_data[link::kMaxFrameData];
  size_t frame_length = 0u;
  uint8_t encoded[link::kMaxEncodedFrame];
  size_t encoded_length = 0u;
  if (link::encode_transmit_request(request, frame_data, sizeof(frame_data), &frame_length) !=
          core::Status::kOk ||
      link::encode_frame(frame_data, frame_length, config_.api_mode, encoded, sizeof(encoded),
                         &encoded_length) != core::Status::kOk ||
      !enqueue(encoded, encoded_length)) {
    ++stats_.tx_dropped;
    return false;
  }
  ++sequence_;
  ++stats_.tx_messages;
  return true;
}

size_t LinkEndpoint::flush(hal::SciPort& port) {
  size_t written = 0u;
  while (tx_count_ > 0u) {
    const size_t contiguous = kLinkTxQueueBytes - tx_head_;
    const size_t chunk = tx_count_ < contiguous ? tx_count_ : contiguous;
    const size_t n = port.write(tx_ + tx_head_, chunk);
    if (n == 0u) break;
    tx_head_ = (tx_head_ + n) % kLinkTxQueueBytes;
    tx_count_ -= n;
    written += n;
  }
  return written;
}

}  // namespace firmware
}  // namespace pasillo
