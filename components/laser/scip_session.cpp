// The core SCIP session over a ByteLink, blocking per step (see scip_session.hpp).
#include "components/laser/scip_session.hpp"

#include <algorithm>

#include "core/common/scan.hpp"
#include "core/scip/ranges.hpp"
#include "core/scip/status_code.hpp"

namespace pasillo {
namespace laser {
namespace {

namespace scip = core::scip;

constexpr double kOffsetDriftS = 2e-5;  // lower-envelope follow rate per scan [s]
constexpr int kLongestReadMs = 20;      // a drive step waits at most this for bytes [ms]

double system_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

ScipSession::ScipSession(ByteLink& link, const scip::SessionConfig& config, Clock clock)
    : link_(link),
      config_(config),
      clock_(clock ? std::move(clock) : Clock(system_seconds)),
      epoch_(std::chrono::steady_clock::now()),
      storage_(core::kMaxScanReadings),
      metres_(core::kMaxScanReadings),
      identity_(),
      session_(config, storage_.data(), storage_.size(), &identity_) {}

uint32_t ScipSession::now_ms() const {
  return static_cast<uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                   std::chrono::steady_clock::now() - epoch_)
                                   .count());
}

SessionStats ScipSession::stats() const {
  const scip::SessionStats& s = session_.stats();
  SessionStats out;
  out.frames_good = s.scans;
  out.frames_rejected = static_cast<uint64_t>(s.frames_rejected) + s.frames_mismatched;
  out.consecutive_errors = s.consecutive_errors;
  out.baud = session_.baud();
  return out;
}

size_t ScipSession::write(const uint8_t* data, size_t n) {
  std::string error;
  if (link_error_.empty() && !link_.write_all(data, n, &error)) link_error_ = error;
  return n;  // a failed write is reported by drive()/poll(), not retried
}

bool ScipSession::set_baud(uint32_t baud) {
  std::string error;
  if (!link_.set_baud(baud, &error)) {
    if (link_error_.empty()) link_error_ = error;
    return false;
  }
  link_.discard_input();  // bytes at the old rate are noise
  return true;
}

bool ScipSession::link_ok(std::string* error) {
  if (link_error_.empty()) return true;
  *error = link_error_;
  link_error_.clear();
  return false;
}

std::string ScipSession::failure_text() const {
  const scip::SessionFailure& f = session_.failure();
  const std::string name = scip::command_name(f.command);
  switch (f.fault) {
    case scip::SessionFault::kNone: break;
    case scip::SessionFault::kNoSensor: return "no SCIP reply at any baud rate";
    case scip::SessionFault::kNoReply:
      return "no reply to " + name + " within " + std::to_string(config_.reply_timeout_ms) +
             " ms (" + std::to_string(config_.attempts) + " attempts)";
    case scip::SessionFault::kBadReply:
      return name + " answered " + scip::status_code_name(f.status) + " (" +
             scip::status_text(f.command, f.status) + ")";
    case scip::SessionFault::kBadAngleModel:
      return "PP reply lacks a valid angle model (DMIN, DMAX, ARES, AMIN, AMAX, AFRT, SCAN) for "
             "steps " +
             std::to_string(config_.start_step) + ".." + std::to_string(config_.end_step);
    case scip::SessionFault::kBadCommand:
      return "scan command out of range (steps " + std::to_string(config_.start_step) + ".." +
             std::to_string(config_.end_step) + ")";
    case scip::SessionFault::kScanTimeout:
      return "no scan for " + std::to_string(config_.scan_timeout_ms) + " ms";
    case scip::SessionFault::kRejectedFrames:
      return std::to_string(config_.max_consecutive_errors) +
             " frames in a row rejected (last: " + scip::reject_reason_name(f.reject) + ")";
  }
  return std::string("session ") + scip::session_phase_name(session_.phase());
}

bool ScipSession::drive(const std::function<bool()>& done, std::string* error) {
  for (;;) {
    session_.poll(now_ms(), *this);
    if (!link_ok(error)) return false;
    if (done()) return true;
    const uint32_t wait = session_.wait_ms(now_ms());
    const int read_ms =
        static_cast<int>(std::max<uint32_t>(1u, std::min<uint32_t>(wait, kLongestReadMs)));
    const long n = link_.read_some(read_buffer_.data(), read_buffer_.size(), read_ms, error);
    if (n < 0) return false;
    session_.receive(read_buffer_.data(), static_cast<size_t>(n), now_ms(), *this);
  }
}

bool ScipSession::connect(std::string* error) {
  const core::ConfigCheck check = config_.validate();
  if (!check.is_ok()) {
    *error = std::string("laser config: ") + check.field + ": " + check.reason;
    return false;
  }
  has_offset_ = false;
  unwrapper_.reset();
  if (!session_.command(core::link::LaserAction::kInit, now_ms())) {
    *error = failure_text();
    return false;
  }
  if (!drive([this] { return !session_.initialising(); }, error)) return false;
  if (session_.phase() != scip::SessionPhase::kReady) {
    *error = failure_text();
    return false;
  }
  return true;
}

bool ScipSession::start_streaming(std::string* error) {
  if (!session_.command(core::link::LaserAction::kStart, now_ms())) {
    *error = "start before connect";
    return false;
  }
  if (!drive([this] { return session_.phase() != scip::SessionPhase::kStart; }, error)) {
    return false;
  }
  if (!streaming()) {
    *error = failure_text();
    return false;
  }
  return true;
}

bool ScipSession::stop_streaming(std::string* error) {
  if (!session_.command(core::link::LaserAction::kStop, now_ms())) {
    *error = "stop when not streaming";
    return false;
  }
  if (!drive([this] { return session_.phase() != scip::SessionPhase::kStop; }, error)) {
    return false;
  }
  if (session_.phase() != scip::SessionPhase::kReady) {
    *error = failure_text();
    return false;
  }
  return true;
}

void ScipSession::on_scan(const scip::ScanDelivery& scan) {
  if (on_scan_ == nullptr) return;  // a scan before the MS reply was awaited to its end
  const double now_s = clock_();
  const uint64_t sensor_ms = unwrapper_.unwrap(scan.sensor_ms);
  // Lower envelope of (host - sensor): the least-delayed frame bounds the offset.
  const double candidate = now_s - static_cast<double>(sensor_ms) / 1000.0;
  if (!has_offset_ || candidate < offset_s_) {
    offset_s_ = candidate;
    has_offset_ = true;
  } else {
    offset_s_ += kOffsetDriftS;
  }
  scip::raw_to_metres(scan.raw, scan.count, metres_.data(), metres_.size());
  const ScanSample sample{sensor_ms,      static_cast<double>(sensor_ms) / 1000.0 + offset_s_,
                          *scan.geometry, scan.raw,
                          metres_.data(), scan.count};
  (*on_scan_)(sample);
}

bool ScipSession::poll(int timeout_ms, const std::function<void(const ScanSample&)>& on_scan,
                       std::string* error) {
  const bool was_streaming = streaming();
  const long n = link_.read_some(read_buffer_.data(), read_buffer_.size(), timeout_ms, error);
  if (n < 0) return false;
  on_scan_ = &on_scan;
  session_.receive(read_buffer_.data(), static_cast<size_t>(n), now_ms(), *this);
  session_.poll(now_ms(), *this);
  on_scan_ = nullptr;
  if (!link_ok(error)) return false;
  if (was_streaming && !streaming()) {
    *error = failure_text();
    return false;
  }
  return true;
}

}  // namespace laser
}  // namespace pasillo
