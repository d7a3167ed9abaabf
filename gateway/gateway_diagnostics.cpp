// GatewayDiagnostics (see gateway_diagnostics.hpp).
#include "gateway/gateway_diagnostics.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace pasillo {
namespace gateway {

namespace {
using diagnostics::Level;

double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double fraction(uint64_t part, uint64_t whole) {
  return whole > 0 ? std::min(1.0, static_cast<double>(part) / static_cast<double>(whole)) : 0.0;
}
// No firmware telemetry for this long: the firmware (or the link back) is silent [s].
constexpr double kTelemetrySilentS = 3.0;
}  // namespace

double LinkLoss::worst() const {
  return std::max(heartbeats, std::max(attempts, telemetry));
}

GatewayDiagnostics::GatewayDiagnostics(dds::Node& node, const std::string& node_name,
                                       const std::string& device,
                                       const diagnostics::GatewayDiagnosticsConfig& config)
    : config_(config),
      heartbeats_sent_(config.window_s),
      rtt_samples_(config.window_s),
      rtt_sum_us_(config.window_s),
      attempts_(config.window_s),
      failures_(config.window_s),
      telemetry_received_(config.window_s),
      telemetry_gaps_(config.window_s),
      signing_rejected_(config.window_s),
      deadline_alarms_(config.window_s),
      trips_(config.window_s) {
  publisher_ = std::make_unique<diagnostics::DiagnosticsPublisher>(
      node, node_name, device.empty() ? diagnostics::host_name() : device);
  publisher_->add("link", [this](diagnostics::StatusBuilder& b) { link_task(b); });
  publisher_->add("signing", [this](diagnostics::StatusBuilder& b) { signing_task(b); });
  publisher_->add("deadline", [this](diagnostics::StatusBuilder& b) { deadline_task(b); });
  publisher_->add("firmware", [this](diagnostics::StatusBuilder& b) { firmware_task(b); });
  publisher_->start();
}

GatewayDiagnostics::~GatewayDiagnostics() {
  publisher_->stop();
}

void GatewayDiagnostics::on_link_status(const pasillo::msg::LinkStatus& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = status;
  have_status_ = true;
}

void GatewayDiagnostics::on_telemetry(const pasillo::msg::FirmwareTelemetry& telemetry) {
  std::lock_guard<std::mutex> lock(mutex_);
  telemetry_ = telemetry;
  have_telemetry_ = true;
  telemetry_at_s_ = steady_s();
}

void GatewayDiagnostics::link_task(diagnostics::StatusBuilder& b) {
  pasillo::msg::LinkStatus s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!have_status_) {
      b.summary(Level::kWarn, "no link status yet");
      return;
    }
    s = status_;
  }
  const double now = steady_s();
  const bool xbee = s.transport() == "xbee";
  // Totals rebuilt from the status: the round-trip sum from its mean, the XBee
  // attempts as first sends plus retries, failures as retries plus give-ups.
  const uint64_t rtt_sum_us = std::isfinite(s.rtt_mean_ms())
                                  ? static_cast<uint64_t>(s.rtt_mean_ms() * 1e3 * s.rtt_samples())
                                  : 0;
  const uint64_t sends = static_cast<uint64_t>(s.setpoints_sent()) + s.heartbeats_sent() +
                         s.laser_commands_sent() + s.retries();
  const uint64_t hb = heartbeats_sent_.update(now, s.heartbeats_sent());
  const uint64_t replies = rtt_samples_.update(now, s.rtt_samples());
  const uint64_t sum_us = rtt_sum_us_.update(now, rtt_sum_us);
  const uint64_t attempts = attempts_.update(now, sends);
  const uint64_t failures =
      failures_.update(now, static_cast<uint64_t>(s.retries()) + s.tx_failures());
  uint32_t tel_received = 0, tel_gaps = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (have_telemetry_) {
      tel_received = telemetry_.received();
      tel_gaps = telemetry_.sequence_gaps();
    }
  }
  const uint64_t received = telemetry_received_.update(now, tel_received);
  const uint64_t gaps = telemetry_gaps_.update(now, tel_gaps);
  LinkLoss loss;
  // A heartbeat sent in the last round trip has no reply yet: allow one.
  loss.heartbeats = fraction(hb > replies + 1 ? hb - replies - 1 : 0, hb);
  loss.attempts = xbee ? fraction(failures, attempts) : 0.0;
  loss.telemetry = fraction(gaps, received + gaps);
  const double rtt_ms =
      replies > 0 ? static_cast<double>(sum_us) / 1e3 / static_cast<double>(replies) : NAN;
  char text[128];
  if (!s.connected()) {
    b.summary(Level::kError, "device not open: " + s.device());
  } else if (heartbeats_sent_.span_s() >= config_.window_s * 0.5 && hb > 2 && replies == 0) {
    b.summary(Level::kError, "no heartbeat reply in the window");
  } else {
    std::snprintf(text, sizeof text, "loss %.0f %%, rtt %.1f ms", loss.worst() * 100.0,
                  std::isnan(rtt_ms) ? 0.0 : rtt_ms);
    b.summary(Level::kOk, text);
    if (loss.worst() >= config_.loss_error) {
      b.summary(Level::kError, std::string("lossy link: ") + text);
    } else if (loss.worst() >= config_.loss_warn) {
      b.summary(Level::kWarn, std::string("lossy link: ") + text);
    }
    if (!std::isnan(rtt_ms) && rtt_ms >= config_.rtt_error_ms) {
      b.merge(Level::kError, std::string("slow round trip: ") + text);
    } else if (!std::isnan(rtt_ms) && rtt_ms >= config_.rtt_warn_ms) {
      b.merge(Level::kWarn, std::string("slow round trip: ") + text);
    }
  }
  b.add("transport", s.transport());
  b.add("device", s.device());
  b.add_bool("connected", s.connected());
  b.add("rtt_ms_in_window", rtt_ms, 2);
  b.add("rtt_last_ms", s.rtt_last_ms(), 2);
  b.add("loss_in_window", loss.worst(), 3);
  b.add("heartbeat_loss", loss.heartbeats, 3);
  b.add("xbee_attempt_loss", loss.attempts, 3);
  b.add("telemetry_loss", loss.telemetry, 3);
  b.add("retries", static_cast<uint64_t>(s.retries()));
  b.add("tx_failures", static_cast<uint64_t>(s.tx_failures()));
  b.add("reconnects", static_cast<uint64_t>(s.reconnects()));
  b.add("frames_bad", static_cast<uint64_t>(s.frames_bad()));
  b.add("messages_bad", static_cast<uint64_t>(s.messages_bad()));
}

void GatewayDiagnostics::signing_task(diagnostics::StatusBuilder& b) {
  pasillo::msg::LinkStatus s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = status_;
  }
  const uint64_t rejected = static_cast<uint64_t>(s.messages_rejected_unsigned()) +
                            s.messages_rejected_unknown_link() + s.messages_rejected_bad_tag() +
                            s.messages_rejected_replay();
  const uint64_t recent = signing_rejected_.update(steady_s(), rejected);
  char text[96];
  if (recent > 0) {
    std::snprintf(text, sizeof text, "%llu messages rejected by signing in %.0f s",
                  static_cast<unsigned long long>(recent), config_.window_s);
    b.summary(Level::kWarn, text);
  } else {
    b.summary(Level::kOk, "no signing rejection");
  }
  b.add("rejected_total", rejected);
  b.add("rejected_in_window", recent);
  b.add("unsigned", static_cast<uint64_t>(s.messages_rejected_unsigned()));
  b.add("unknown_link", static_cast<uint64_t>(s.messages_rejected_unknown_link()));
  b.add("bad_tag", static_cast<uint64_t>(s.messages_rejected_bad_tag()));
  b.add("replay", static_cast<uint64_t>(s.messages_rejected_replay()));
}

void GatewayDiagnostics::deadline_task(diagnostics::StatusBuilder& b) {
  pasillo::msg::LinkStatus s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = status_;
  }
  const uint64_t recent = deadline_alarms_.update(steady_s(), s.deadline_alarms());
  if (s.deadline_alarm()) {
    b.summary(Level::kWarn, "deadline alarm: no valid rt/yaw_cmd, sending neutral");
  } else if (recent > 0) {
    b.summary(Level::kWarn, "deadline alarms in the window");
  } else {
    b.summary(Level::kOk, "commands on time");
  }
  b.add_bool("alarm", s.deadline_alarm());
  b.add("alarms", static_cast<uint64_t>(s.deadline_alarms()));
  b.add("alarms_in_window", recent);
  b.add("last_command_age_ms", s.last_command_age_ms(), 1);
  b.add("owner", s.yaw_owner_source());
  b.add("owner_strength", static_cast<uint64_t>(std::max(0, s.yaw_owner_strength())));
  b.add("commands_stale", static_cast<uint64_t>(s.commands_stale()));
}

void GatewayDiagnostics::firmware_task(diagnostics::StatusBuilder& b) {
  pasillo::msg::FirmwareTelemetry t;
  bool have = false;
  double at = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    t = telemetry_;
    have = have_telemetry_;
    at = telemetry_at_s_;
  }
  const double now = steady_s();
  const uint64_t trips = trips_.update(now, have ? t.watchdog_trips() : 0u);
  if (!have) {
    b.summary(Level::kWarn, "no firmware telemetry yet");
    return;
  }
  char text[96];
  if (now - at > kTelemetrySilentS) {
    std::snprintf(text, sizeof text, "no firmware telemetry for %.1f s", now - at);
    b.summary(Level::kError, text);
  } else if (t.failsafe()) {
    std::snprintf(text, sizeof text, "failsafe: neutral pulse %u us", t.pulse_us());
    b.summary(Level::kWarn, text);
  } else if (trips > 0) {
    b.summary(Level::kWarn, "failsafe tripped in the window");
  } else {
    std::snprintf(text, sizeof text, "pulse %u us", t.pulse_us());
    b.summary(Level::kOk, text);
  }
  b.add("pulse_us", static_cast<uint64_t>(t.pulse_us()));
  b.add_bool("failsafe", t.failsafe());
  b.add("failsafe_trips", static_cast<uint64_t>(t.watchdog_trips()));
  b.add("failsafe_trips_in_window", trips);
  b.add("mode", std::string(t.mode() == 0 ? "companion" : "standalone"));
  b.add("setpoint_age_ms", static_cast<uint64_t>(t.setpoint_age_ms()));
  b.add("frames_bad", static_cast<uint64_t>(t.frames_bad()));
  b.add("uptime_ms", static_cast<uint64_t>(t.uptime_ms()));
}

}  // namespace gateway
}  // namespace pasillo
