// DeliveryTracker: frame ids, statuses, timeouts and retries.
#include "gateway/delivery_tracker.hpp"

#include <cstring>

namespace pasillo {
namespace gateway {

DeliveryTracker::DeliveryTracker(uint8_t max_retries, uint32_t timeout_ms)
    : max_retries_(max_retries), timeout_ms_(timeout_ms) {}

bool DeliveryTracker::id_in_use(uint8_t id) const {
  for (const Entry& e : entries_) {
    if (e.in_use && e.frame_id == id) return true;
  }
  return false;
}

uint8_t DeliveryTracker::next_frame_id() {
  for (int i = 0; i < 255; ++i) {
    last_id_ = static_cast<uint8_t>(last_id_ == 255 ? 1 : last_id_ + 1);
    if (!id_in_use(last_id_)) return last_id_;
  }
  return last_id_;  // unreachable: at most kCapacity ids are in use
}

void DeliveryTracker::track(uint8_t frame_id, core::link::MessageType type, const uint8_t* message,
                            size_t length, uint8_t attempts, uint32_t now_ms) {
  const bool supersedes = attempts == 1 && (type == core::link::MessageType::kYawSetpoint ||
                                            type == core::link::MessageType::kHeartbeat);
  Entry* slot = nullptr;
  Entry* oldest = &entries_[0];
  for (Entry& e : entries_) {
    if (e.in_use && supersedes && e.type == type) e.superseded = true;
    if (!e.in_use && slot == nullptr) slot = &e;
    if (e.in_use && (!oldest->in_use || now_ms - e.sent_ms > now_ms - oldest->sent_ms)) {
      oldest = &e;
    }
  }
  if (slot == nullptr) {
    ++counters_.evicted;
    slot = oldest;
  }
  slot->in_use = true;
  slot->superseded = false;
  slot->frame_id = frame_id;
  slot->attempts = attempts;
  slot->sent_ms = now_ms;
  slot->type = type;
  slot->length = length > sizeof(slot->message) ? sizeof(slot->message) : length;
  std::memcpy(slot->message, message, slot->length);
}

DeliveryOutcome DeliveryTracker::fail(Entry* e, Resend* resend) {
  e->in_use = false;
  if (e->superseded) {
    ++counters_.superseded;
    return DeliveryOutcome::kSuperseded;
  }
  if (e->attempts > max_retries_) {
    ++counters_.given_up;
    return DeliveryOutcome::kFailed;
  }
  ++counters_.retries;
  resend->type = e->type;
  resend->attempts = e->attempts;
  resend->sent_ms = e->sent_ms;
  resend->length = e->length;
  std::memcpy(resend->message, e->message, e->length);
  return DeliveryOutcome::kRetry;
}

DeliveryOutcome DeliveryTracker::on_status(uint8_t frame_id, uint8_t delivery_status,
                                           Resend* resend) {
  for (Entry& e : entries_) {
    if (!e.in_use || e.frame_id != frame_id) continue;
    if (delivery_status == 0) {
      e.in_use = false;
      ++counters_.delivered;
      return DeliveryOutcome::kDelivered;
    }
    ++counters_.failed_status;
    return fail(&e, resend);
  }
  ++counters_.unknown_status;
  return DeliveryOutcome::kUnknownFrame;
}

void DeliveryTracker::clear() {
  for (Entry& e : entries_) e.in_use = false;
}

size_t DeliveryTracker::in_flight() const {
  size_t n = 0;
  for (const Entry& e : entries_) n += e.in_use ? 1u : 0u;
  return n;
}

}  // namespace gateway
}  // namespace pasillo
