// The debug UART's lines (see debug_report.hpp).
#include "firmware/port/mps2_an386/debug_report.hpp"

#include "firmware/port/mps2_an386/debug_line.hpp"
#include "firmware/port/mps2_an386/icount_calibration.hpp"

namespace pasillo {
namespace mps2 {

namespace {
constexpr uint32_t kNsPerTick = 1000u / TimerClock::kTicksPerUs;  // 40 ns
}

void DebugReport::boot() {
  const firmware::PwmTiming& t = app_->pwm_timing();
  const bool standalone = app_->config().mode == core::link::FirmwareMode::kStandalone;
  DebugLine("boot")
      .field("mode", standalone ? "standalone" : "companion")
      .field("tbclk_hz", t.tbclk_hz)
      .field("tbprd", t.tbprd)
      .field("trip_age_ms", firmware::failsafe_trip_age_ms(app_->config(), app_->task_set()))
      .field("timeout_ms", app_->config().failsafe.timeout_ms)
      .send(out_);
  const uint32_t ticks = time_calibration_loop();
  DebugLine("calibration")
      .field("instructions", kCalibrationInstructions)
      .field("ticks", ticks)
      .field("ns", static_cast<uint64_t>(ticks) * kNsPerTick)
      .send(out_);
}

void DebugReport::boot_failed(const core::ConfigCheck& check) {
  DebugLine("boot_failed").field("field", check.field).field("reason", check.reason).send(out_);
}

void DebugReport::pulse_if_changed() {
  const firmware::AppStatus s = app_->status();
  const bool failsafe = (s.flags & core::link::kTelemetryFailsafe) != 0u;
  const bool cmpa_moved = pwm_->changes() != reported_changes_;
  if (!cmpa_moved && failsafe == reported_failsafe_ && s.watchdog_trips == reported_trips_) {
    return;
  }
  reported_changes_ = pwm_->changes();
  reported_failsafe_ = failsafe;
  reported_trips_ = s.watchdog_trips;
  DebugLine("pwm")
      .field("t_us", cmpa_moved ? pwm_->changed_us() : clock_->now_us())
      .field("pulse_us", pwm_->pulse_us())
      .field("cmpa", pwm_->cmpa())
      .field("failsafe", failsafe ? 1u : 0u)
      .field("age_ms", s.setpoint_age_ms)
      .field("trips", s.watchdog_trips)
      .send(out_);
}

void DebugReport::decode_cost(uint32_t ticks, uint32_t irqs) {
  decode_ticks_ = ticks;
  decode_irqs_ = irqs;
}

void DebugReport::navigation_cost(uint32_t ticks, uint32_t irqs) {
  ++scans_;
  DebugLine("scan")
      .field("n", scans_)
      .field("decode_ticks", decode_ticks_)
      .field("nav_ticks", ticks)
      .field("total_ns", static_cast<uint64_t>(decode_ticks_ + ticks) * kNsPerTick)
      .field("irqs", decode_irqs_ + irqs)
      .send(out_);
}

void DebugReport::every_second() {
  const uint32_t now = clock_->now_ms();
  if (now - last_stat_ms_ < 1000u) return;
  last_stat_ms_ = now;
  const firmware::AppStatus s = app_->status();
  const firmware::LinkStats& ls = app_->link_stats();
  DebugLine("stat")
      .field("t_us", clock_->now_us())
      .field("scans", s.scans_received)
      .field("navigated", s.scans_navigated)
      .field("good", ls.messages_good)
      .field("bad", ls.bad())
      .field("trips", s.watchdog_trips)
      .field("pulse_us", s.pulse_us)
      .field("laser_state", static_cast<uint64_t>(s.laser_state))
      .field("laser_holds", laser_->rx_holds())
      .field("laser_rx", laser_->rx_bytes())
      .send(out_);
}

}  // namespace mps2
}  // namespace pasillo
