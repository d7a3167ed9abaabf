// LaserDiagnostics (see laser_diagnostics.hpp).
#include "components/laser/laser_diagnostics.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/scip/command.hpp"
#include "core/scip/scan_timing.hpp"

namespace pasillo {
namespace laser {

namespace {
using core::link::LaserStateCode;
using diagnostics::Level;

double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

const char* laser_state_name(LaserStateCode s) {
  switch (s) {
    case LaserStateCode::kUninitialised: return "uninitialised";
    case LaserStateCode::kStopped: return "stopped";
    case LaserStateCode::kSending: return "sending";
  }
  return "unknown";
}

bool expected_scan_rate(const core::scip::SessionConfig& session, uint32_t baud,
                        const core::scip::AngleModel& model, double* min_hz, double* max_hz) {
  const core::scip::Command ms = core::scip::make_scan_command(
      session.three_char ? core::scip::CommandId::kMd : core::scip::CommandId::kMs,
      session.start_step, session.end_step, session.cluster, 0u, 0u, nullptr);
  core::scip::ScanTiming t;
  if (core::scip::scan_timing(ms, core::scip::expected_readings(ms), baud, model, &t) !=
          core::Status::kOk ||
      t.period_us == 0 || t.motor_us == 0) {
    return false;
  }
  *min_hz = 1e6 / static_cast<double>(t.period_us);
  *max_hz = 1e6 / static_cast<double>(t.motor_us);
  return true;
}

LaserDiagnostics::LaserDiagnostics(dds::Node& node, const std::string& node_name,
                                   const std::string& device,
                                   const diagnostics::LaserDiagnosticsConfig& config,
                                   std::function<LaserHealthCounters()> counters)
    : config_(config),
      device_(device),
      counters_(std::move(counters)),
      bad_window_(config.window_s),
      reconnect_window_(config.window_s) {
  diagnostics::FrequencyExpectation e;
  e.tolerance = config.rate_tolerance;
  e.window_s = config.window_s;
  rate_.expect(e);
  publisher_ = std::make_unique<diagnostics::DiagnosticsPublisher>(node, node_name, device);
  publisher_->add("scan rate", [this](diagnostics::StatusBuilder& b) { rate_task(b); });
  publisher_->add("device", [this](diagnostics::StatusBuilder& b) { device_task(b); });
  publisher_->add("frames", [this](diagnostics::StatusBuilder& b) { frames_task(b); });
  publisher_->add("clock", [this](diagnostics::StatusBuilder& b) { clock_task(b); });
  publisher_->start();
}

LaserDiagnostics::~LaserDiagnostics() {
  publisher_->stop();
}

void LaserDiagnostics::on_connected(const core::scip::Identity& identity, uint32_t baud,
                                    const core::scip::SessionConfig& session,
                                    const core::scip::AngleModel& model) {
  double lo = 0.0, hi = 0.0;
  const bool timed = expected_scan_rate(session, baud, model, &lo, &hi);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    connected_once_ = true;
    identity_ = identity;
    baud_ = baud;
    if (timed) {
      min_hz_ = lo;
      max_hz_ = hi;
    }
    error_.clear();
  }
  if (timed) {
    diagnostics::FrequencyExpectation e;
    e.min_hz = lo;
    e.max_hz = hi;
    e.tolerance = config_.rate_tolerance;
    e.window_s = config_.window_s;
    rate_.expect(e);
  }
  if (identity.serial[0] != '\0') publisher_->set_hardware_id(identity.serial);
}

void LaserDiagnostics::on_scan(double offset_s) {
  rate_.tick();
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = steady_s();
  if (!has_offset_) {
    first_offset_s_ = offset_s;
    first_offset_at_s_ = now;
  }
  has_offset_ = true;
  offset_s_ = offset_s;
  offset_at_s_ = now;
}

void LaserDiagnostics::on_error(const std::string& error) {
  std::lock_guard<std::mutex> lock(mutex_);
  error_ = error;
}

void LaserDiagnostics::rate_task(diagnostics::StatusBuilder& b) {
  const LaserHealthCounters c = counters_();
  rate_.run(steady_s(), &b);  // keeps the window going whatever the state
  if (c.state != LaserStateCode::kSending) {
    b.summary(Level::kWarn, std::string("not streaming: ") + laser_state_name(c.state));
  }
}

void LaserDiagnostics::device_task(diagnostics::StatusBuilder& b) {
  const LaserHealthCounters c = counters_();
  std::lock_guard<std::mutex> lock(mutex_);
  if (c.state == LaserStateCode::kUninitialised) {
    b.summary(Level::kError, error_.empty() ? "not connected" : "not connected: " + error_);
  } else {
    b.summary(Level::kOk, std::string(identity_.product) + " " + laser_state_name(c.state));
  }
  b.add("device", device_);
  b.add("state", std::string(laser_state_name(c.state)));
  b.add("vendor", std::string(identity_.vendor));
  b.add("product", std::string(identity_.product));
  b.add("firmware", std::string(identity_.firmware));
  b.add("serial", std::string(identity_.serial));
  b.add("baud", static_cast<uint64_t>(baud_));
  b.add("open_failures", c.open_failures);
}

void LaserDiagnostics::frames_task(diagnostics::StatusBuilder& b) {
  const LaserHealthCounters c = counters_();
  const double now = steady_s();
  const uint64_t bad = bad_window_.update(now, c.rejected);
  const uint64_t reconnects = reconnect_window_.update(now, c.reconnects);
  b.summary(Level::kOk, "no bad frames");
  char text[96];
  if (config_.bad_frames_warn > 0 && bad >= config_.bad_frames_warn) {
    std::snprintf(text, sizeof text, "%llu bad frames in %.0f s",
                  static_cast<unsigned long long>(bad), config_.window_s);
    b.merge(Level::kWarn, text);
  }
  if (reconnects > 0) {
    std::snprintf(text, sizeof text, "%llu reconnects in %.0f s",
                  static_cast<unsigned long long>(reconnects), config_.window_s);
    b.merge(Level::kWarn, text);
  }
  b.add("frames_good", c.published);
  b.add("frames_bad", c.rejected);
  b.add("frames_bad_in_window", bad);
  b.add("reconnects", c.reconnects);
  b.add("reconnects_in_window", reconnects);
}

void LaserDiagnostics::clock_task(diagnostics::StatusBuilder& b) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!has_offset_) {
    b.summary(Level::kOk, "no scan yet");
    return;
  }
  char text[96];
  std::snprintf(text, sizeof text, "host - sensor %.3f s", offset_s_);
  b.summary(Level::kOk, text);
  b.add("offset_s", offset_s_, 6);
  const double span = offset_at_s_ - first_offset_at_s_;
  b.add("offset_change_ms", (offset_s_ - first_offset_s_) * 1e3, 3);
  b.add("drift_ppm", span > 10.0 ? (offset_s_ - first_offset_s_) / span * 1e6 : 0.0, 1);
}

}  // namespace laser
}  // namespace pasillo
