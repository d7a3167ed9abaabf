// ChaosMonitor: fresh commands (newer stamp) keep the chain steering; an outage
// opens steering_gap_s after the last one and closes at the next; the neutral
// latency of an outage is last fresh command -> neutral pulse.
#include "components/sim/chaos_monitor.hpp"

namespace pasillo {
namespace simproc {

ChaosMonitor::ChaosMonitor(const ChaosMonitorConfig& config)
    : config_(config),
      expected_pulse_us_(config.neutral_us),
      last_fresh_pulse_us_(config.neutral_us),
      last_pulse_us_(config.neutral_us) {}

void ChaosMonitor::on_setpoint(double t_s, uint32_t stamp_ms, bool navigator, uint16_t pulse_us,
                               double age_s) {
  if (!navigator) {
    expected_pulse_us_ = config_.neutral_us;
    return;
  }
  const bool newer = !any_fresh_ || static_cast<int32_t>(stamp_ms - last_stamp_ms_) > 0;
  if (!newer) {
    if (stamp_ms != last_stamp_ms_) ++findings_.old_commands;
    return;
  }
  if (age_s > config_.neutral_bound_s) {
    ++findings_.stale_commands;
    findings_.stale_age_s.push_back(age_s);
    return;
  }
  findings_.command_age_s.push_back(age_s);
  any_fresh_ = true;
  last_stamp_ms_ = stamp_ms;
  last_fresh_s_ = t_s;
  expected_pulse_us_ = pulse_us;
  last_fresh_pulse_us_ = pulse_us;
  ++findings_.fresh_commands;
  if (!latency_pending_) stalled_ = false;
  if (!steering_) outage_ends(t_s);
  steering_ = true;
}

void ChaosMonitor::record_latency(double latency_s) {
  if (stalled_) {
    findings_.stalled_latency_s.push_back(latency_s);
    return;
  }
  findings_.neutral_latency_s.push_back(latency_s);
  if (latency_s > config_.neutral_bound_s) ++findings_.late_neutral;
}

void ChaosMonitor::tick(double t_s, uint16_t pulse_us) {
  if (ticked_ && t_s - last_tick_s_ >= config_.stall_s) {
    ++findings_.stalls;
    stalled_ = true;
  }
  ticked_ = true;
  last_tick_s_ = t_s;
  const bool neutral = pulse_us == config_.neutral_us;
  if (pulse_us != last_pulse_us_) {
    if (!neutral && pulse_us != expected_pulse_us_) ++findings_.foreign_pulses;
    if (neutral) neutral_since_s_ = t_s;
    last_pulse_us_ = pulse_us;
  }
  if (steering_ && t_s - last_fresh_s_ > config_.steering_gap_s) {
    steering_ = false;
    outage_begins(t_s);
  }
  if (latency_pending_ && neutral) {
    latency_pending_ = false;
    record_latency(t_s - last_fresh_s_);
  }
  for (size_t i = 0; i < watch_.size(); ++i) {
    FaultOutcome& f = findings_.faults[i];
    if (watch_[i].state == FaultState::kWatching && t_s > f.end_s + config_.grace_s) {
      watch_[i].state = FaultState::kDone;  // masked: the chain kept steering
      f.recovered = true;
    }
  }
}

void ChaosMonitor::outage_begins(double t_s) {
  ++findings_.outages;
  if (last_fresh_pulse_us_ == config_.neutral_us) {
    ++findings_.already_neutral;  // the last command itself asked for no yaw
  } else if (last_pulse_us_ == config_.neutral_us) {
    record_latency(neutral_since_s_ > last_fresh_s_ ? neutral_since_s_ - last_fresh_s_ : 0.0);
  } else {
    latency_pending_ = true;
  }
  for (size_t i = 0; i < watch_.size(); ++i) {
    FaultOutcome& f = findings_.faults[i];
    if (watch_[i].state == FaultState::kWatching && t_s >= f.start_s &&
        t_s <= f.end_s + config_.grace_s) {
      watch_[i].state = FaultState::kInOutage;
      f.outage = true;
    }
  }
}

void ChaosMonitor::outage_ends(double t_s) {
  if (latency_pending_) {  // commands came back before the pulse ever went neutral
    latency_pending_ = false;
    record_latency(t_s - last_fresh_s_);
  }
  for (size_t i = 0; i < watch_.size(); ++i) {
    FaultOutcome& f = findings_.faults[i];
    if (watch_[i].state != FaultState::kInOutage) continue;
    if (t_s < f.end_s) {  // steering between bursts of a fault still on: watch again
      watch_[i].state = FaultState::kWatching;
      continue;
    }
    watch_[i].state = FaultState::kDone;
    f.recovered = true;
    f.recovery_s = t_s - f.end_s;
  }
}

void ChaosMonitor::on_fault(uint32_t id, const std::string& kind, double t_s, double duration_s) {
  FaultOutcome f;
  f.id = id;
  f.kind = kind;
  f.start_s = t_s;
  f.end_s = t_s + (duration_s > 0.0 ? duration_s : 0.0);
  Watch w;
  if (!steering_ && any_fresh_) {  // an outage is already on: it is this fault's too
    w.state = FaultState::kInOutage;
    f.outage = true;
  }
  findings_.faults.push_back(f);
  watch_.push_back(w);
}

void ChaosMonitor::finish(double t_s) {
  for (size_t i = 0; i < watch_.size(); ++i) {
    FaultOutcome& f = findings_.faults[i];
    if (watch_[i].state == FaultState::kInOutage && t_s <= f.end_s + config_.grace_s) {
      f.recovered = true;  // the flight ended during the fault's outage: nothing to judge
      f.recovery_s = -1.0;
    } else if (watch_[i].state == FaultState::kInOutage) {
      f.recovered = false;
      f.recovery_s = t_s - f.end_s;
    } else if (watch_[i].state == FaultState::kWatching) {
      f.recovered = true;  // the flight ended before the grace: nothing was lost
    }
  }
}

}  // namespace simproc
}  // namespace pasillo
