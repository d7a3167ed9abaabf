// XBee delivery bookkeeping: frame ids 1..255 for Transmit Status, the bytes of
// each message in flight, and what to do when its status arrives or does not
// (retry up to N times, or give up). A message superseded by a newer one of the
// same kind (a set-point, a heartbeat) is not retried. Pure logic, fixed capacity.
#ifndef PASILLO_GATEWAY_DELIVERY_TRACKER_HPP
#define PASILLO_GATEWAY_DELIVERY_TRACKER_HPP

#include <cstddef>
#include <cstdint>

#include "core/link/messages.hpp"

namespace pasillo {
namespace gateway {

/// A message to send again.
struct Resend {
  core::link::MessageType type;
  uint8_t attempts;  ///< transmissions so far (1 = the first one)
  uint32_t sent_ms;  ///< time of the last transmission [ms]
  size_t length;     ///< [bytes]
  uint8_t message[core::link::kMaxRfPayload];
};

/// What a Transmit Status meant.
enum class DeliveryOutcome : uint8_t {
  kDelivered,     ///< status 0x00
  kRetry,         ///< failed: send *resend again
  kFailed,        ///< failed after every retry: given up
  kSuperseded,    ///< failed, but a newer message of its kind was sent since: dropped
  kUnknownFrame,  ///< no message in flight has this frame id (late or duplicate status)
};

/// Counters since construction [messages].
struct DeliveryCounters {
  uint32_t delivered = 0;       ///< Transmit Status success
  uint32_t failed_status = 0;   ///< Transmit Status with a failure code
  uint32_t timeouts = 0;        ///< no status within the timeout
  uint32_t retries = 0;         ///< re-sends asked for (status failure or timeout)
  uint32_t given_up = 0;        ///< messages dropped after max_retries re-sends
  uint32_t superseded = 0;      ///< failed messages not retried: a newer one was sent
  uint32_t unknown_status = 0;  ///< statuses for no message in flight
  uint32_t evicted = 0;         ///< in-flight entries dropped because the table was full
};

class DeliveryTracker {
 public:
  /// Messages in flight at most (the oldest is evicted beyond).
  static constexpr size_t kCapacity = 32;

  /// `max_retries` re-sends per message; `timeout_ms` for its status [ms].
  DeliveryTracker(uint8_t max_retries, uint32_t timeout_ms);

  /// A frame id in 1..255 that no message in flight uses (cycling).
  uint8_t next_frame_id();
  /// Records message bytes sent with `frame_id` at `now_ms` [ms]; `attempts` = 1 for a new
  /// message, Resend::attempts + 1 for a re-send. A new set-point or heartbeat supersedes
  /// the ones of its kind still in flight.
  void track(uint8_t frame_id, core::link::MessageType type, const uint8_t* message, size_t length,
             uint8_t attempts, uint32_t now_ms);
  /// A Transmit Status for `frame_id` with `delivery_status` (0 = success); on kRetry the
  /// message is in *resend.
  DeliveryOutcome on_status(uint8_t frame_id, uint8_t delivery_status, Resend* resend);
  /// Entries whose status is overdue at `now_ms`: calls on_resend(const Resend&) for each one
  /// to send again (the others are given up or superseded) [ms].
  template <class F>
  void expire(uint32_t now_ms, F&& on_resend) {
    for (Entry& e : entries_) {
      if (!e.in_use || now_ms - e.sent_ms < timeout_ms_) continue;
      ++counters_.timeouts;
      Resend r;
      if (fail(&e, &r) == DeliveryOutcome::kRetry) on_resend(r);
    }
  }
  /// Forgets every message in flight (the line was re-opened).
  void clear();
  /// Messages in flight.
  size_t in_flight() const;
  const DeliveryCounters& counters() const { return counters_; }

 private:
  struct Entry {
    bool in_use = false;
    bool superseded = false;
    uint8_t frame_id = 0;
    uint8_t attempts = 0;
    uint32_t sent_ms = 0;
    core::link::MessageType type = core::link::MessageType::kYawSetpoint;
    size_t length = 0;
    uint8_t message[core::link::kMaxRfPayload];
  };
  DeliveryOutcome fail(Entry* e, Resend* resend);
  bool id_in_use(uint8_t id) const;

  uint8_t max_retries_;
  uint32_t timeout_ms_;
  uint8_t last_id_ = 0;
  DeliveryCounters counters_;
  Entry entries_[kCapacity];
};

}  // namespace gateway
}  // namespace pasillo

#endif  // PASILLO_GATEWAY_DELIVERY_TRACKER_HPP
