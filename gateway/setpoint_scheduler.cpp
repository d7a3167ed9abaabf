// SetpointScheduler: immediate send, periodic re-send, deadline -> neutral.
#include "gateway/setpoint_scheduler.hpp"

#include <algorithm>

#include "core/link/neutral_setpoint.hpp"

namespace pasillo {
namespace gateway {

SetpointScheduler::SetpointScheduler(uint32_t period_ms, uint32_t deadline_ms, uint32_t now_ms)
    : period_ms_(period_ms), deadline_ms_(deadline_ms), last_sent_ms_(now_ms) {
  current_ = core::link::neutral_setpoint(0);
}

void SetpointScheduler::on_command(const core::link::YawSetpoint& setpoint, uint32_t now_ms) {
  current_ = setpoint;
  has_command_ = true;
  last_command_ms_ = now_ms;
  alarm_ = false;
  pending_ = true;
}

SetpointDecision SetpointScheduler::poll(uint32_t now_ms, uint32_t neutral_stamp_ms) {
  SetpointDecision d;
  if (!alarm_ && elapsed_ms(last_command_ms_, now_ms) >= deadline_ms_) {
    alarm_ = true;
    ++alarms_;
    pending_ = true;
    d.alarm_raised = true;
  }
  if (pending_ || elapsed_ms(last_sent_ms_, now_ms) >= period_ms_) {
    d.send = true;
    d.neutral = alarm_;
    d.setpoint = alarm_ ? core::link::neutral_setpoint(neutral_stamp_ms) : current_;
    // A re-send says how old its command is: the firmware's watchdog never mistakes it for
    // a new one (the neutral set-point is the gateway's own new command: age 0).
    if (!alarm_) {
      const uint32_t age = elapsed_ms(last_command_ms_, now_ms);
      d.setpoint.age_ms = static_cast<uint16_t>(std::min<uint32_t>(age, 0xFFFFu));
    }
    pending_ = false;
    last_sent_ms_ = now_ms;
  }
  return d;
}

uint32_t SetpointScheduler::wait_ms(uint32_t now_ms) const {
  if (pending_) return 0;
  const uint32_t since_sent = elapsed_ms(last_sent_ms_, now_ms);
  uint32_t wait = since_sent >= period_ms_ ? 0u : period_ms_ - since_sent;
  if (!alarm_) {
    const uint32_t since_cmd = elapsed_ms(last_command_ms_, now_ms);
    wait = std::min(wait, since_cmd >= deadline_ms_ ? 0u : deadline_ms_ - since_cmd);
  }
  return wait;
}

}  // namespace gateway
}  // namespace pasillo
