// When the gateway sends a YawSetpoint: at once on every valid command, again
// every period while commands are slower (each re-send carries the command's
// age_ms), and a NEUTRAL set-point with the alarm raised once no valid command
// arrived within the deadline (also at start, before any command). Pure logic
// on a millisecond clock (wraps allowed).
#ifndef PASILLO_GATEWAY_SETPOINT_SCHEDULER_HPP
#define PASILLO_GATEWAY_SETPOINT_SCHEDULER_HPP

#include <cstdint>

#include "core/link/messages.hpp"

namespace pasillo {
namespace gateway {

/// Milliseconds from `since` to `now` on a wrapping 32-bit clock [ms].
inline uint32_t elapsed_ms(uint32_t since, uint32_t now) {
  return now - since;
}

/// What poll() decided.
struct SetpointDecision {
  bool send = false;                   ///< a set-point is due now
  bool neutral = false;                ///< it is the neutral set-point (alarm raised)
  bool alarm_raised = false;           ///< the alarm went up on this poll
  core::link::YawSetpoint setpoint{};  ///< what to send (neutral: yaw 0, NO_VALID_DATA)
};

class SetpointScheduler {
 public:
  /// `period_ms` between sends [ms], `deadline_ms` without a valid command [ms]; the
  /// scheduler starts in alarm (neutral) at `now_ms`.
  SetpointScheduler(uint32_t period_ms, uint32_t deadline_ms, uint32_t now_ms);

  /// A valid command arrived: sent on the next poll, clears the alarm.
  void on_command(const core::link::YawSetpoint& setpoint, uint32_t now_ms);
  /// The set-point due at `now_ms`, if any; `neutral_stamp_ms` stamps a neutral one [ms].
  SetpointDecision poll(uint32_t now_ms, uint32_t neutral_stamp_ms);
  /// Sends the current set-point (or the neutral one) at the next poll.
  void send_now() { pending_ = true; }
  /// Milliseconds until the next poll() may have something to do [ms].
  uint32_t wait_ms(uint32_t now_ms) const;

  /// True while no valid command arrived within the deadline.
  bool alarm() const { return alarm_; }
  /// Alarms raised after a valid command (the alarm at start is not counted).
  uint32_t alarms() const { return alarms_; }
  /// True once a valid command arrived.
  bool has_command() const { return has_command_; }
  /// Time of the last valid command [ms] (valid when has_command()).
  uint32_t last_command_ms() const { return last_command_ms_; }

 private:
  uint32_t period_ms_;
  uint32_t deadline_ms_;
  bool has_command_ = false;
  bool alarm_ = true;
  bool pending_ = true;  // send at the first poll
  uint32_t alarms_ = 0;
  uint32_t last_command_ms_ = 0;
  uint32_t last_sent_ms_ = 0;
  core::link::YawSetpoint current_{};
};

/// A periodic event on a wrapping millisecond clock: due() once per period, never in bursts.
class PeriodicTimer {
 public:
  /// First due at `now_ms` + `period_ms` (or at once when `immediately`) [ms].
  PeriodicTimer(uint32_t period_ms, uint32_t now_ms, bool immediately)
      : period_ms_(period_ms), next_ms_(immediately ? now_ms : now_ms + period_ms) {}
  /// True when the period has come; the next one is a period later (skipping missed ones).
  bool due(uint32_t now_ms) {
    if (static_cast<int32_t>(now_ms - next_ms_) < 0) return false;
    next_ms_ += period_ms_;
    if (static_cast<int32_t>(now_ms - next_ms_) >= 0) next_ms_ = now_ms + period_ms_;
    return true;
  }
  /// Milliseconds until due [ms].
  uint32_t wait_ms(uint32_t now_ms) const {
    const int32_t left = static_cast<int32_t>(next_ms_ - now_ms);
    return left < 0 ? 0u : static_cast<uint32_t>(left);
  }

 private:
  uint32_t period_ms_;
  uint32_t next_ms_;
};

}  // namespace gateway
}  // namespace pasillo

#endif  // PASILLO_GATEWAY_SETPOINT_SCHEDULER_HPP
