// Laser driver: the SCIP 2.0 session as a non-blocking state machine.
#include "firmware/app/laser_driver.hpp"

namespace pasillo {
namespace firmware {

namespace scip = core::scip;
using core::link::LaserAction;
using core::link::LaserStateCode;

core::ConfigCheck LaserConfig::validate() const {
  if (end_step > 768u) return core::ConfigCheck::fail("laser.end_step", "must be <= 768");
  if (start_step > end_step) {
    return core::ConfigCheck::fail("laser.start_step", "must be <= laser.end_step");
  }
  if (static_cast<size_t>(end_step - start_step) + 1u > kMaxReadings) {
    return core::ConfigCheck::fail("laser.end_step", "more steps than the firmware holds (682)");
  }
  if (reply_timeout_ms < 10u || reply_timeout_ms > 10000u) {
    return core::ConfigCheck::fail("laser.reply_timeout_ms", "must be in [10, 10000] ms");
  }
  if (attempts < 1u || attempts > 10u) {
    return core::ConfigCheck::fail("laser.attempts", "must be in [1, 10]");
  }
  if (scan_timeout_ms < 100u || scan_timeout_ms > 60000u) {
    return core::ConfigCheck::fail("laser.scan_timeout_ms", "must be in [100, 60000] ms");
  }
  if (baud < 1200u || baud > 999999u) {
    return core::ConfigCheck::fail("laser.baud", "must be in [1200, 999999] bit/s");
  }
  if (power_on_baud != 0u && (power_on_baud < 1200u || power_on_baud > 999999u)) {
    return core::ConfigCheck::fail("laser.power_on_baud", "must be 0 or in [1200, 999999] bit/s");
  }
  return core::ConfigCheck::ok();
}

LaserDriver::LaserDriver(const LaserConfig& config)
    : config_(config),
      ranges_(),
      parser_(ranges_, kMaxReadings),
      model_(scip::kUrg04lxModel),
      geometry_(),
      phase_(Phase::kIdle),
      attempt_(0u),
      sent_ms_(0u),
      last_scan_ms_(0u),
      rejected_seen_(0u),
      tx_(),
      tx_length_(0u),
      tx_sent_(0u),
      pending_baud_(0u),
      stats_() {}

LaserStateCode LaserDriver::state() const {
  switch (phase_) {
    case Phase::kReady:
    case Phase::kAwaitMs:
    case Phase::kAwaitStop: return LaserStateCode::kStopped;
    case Phase::kStreaming: return LaserStateCode::kSending;
    default: return LaserStateCode::kUninitialised;
  }
}

bool LaserDriver::command(LaserAction action, uint32_t now_ms) {
  switch (action) {
    case LaserAction::kInit:
      attempt_ = 1u;
      pending_baud_ = config_.baud;
      send_for(Phase::kAwaitQt, now_ms);
      return true;
    case LaserAction::kStart:
      if (phase_ == Phase::kStreaming || phase_ == Phase::kAwaitMs) return true;
      if (phase_ != Phase::kReady) return false;
      attempt_ = 1u;
      send_for(Phase::kAwaitMs, now_ms);
      return true;
    case LaserAction::kStop:
      if (phase_ == Phase::kReady || phase_ == Phase::kAwaitStop) return true;
      if (phase_ != Phase::kStreaming && phase_ != Phase::kAwaitMs) return false;
      attempt_ = 1u;
      send_for(Phase::kAwaitStop, now_ms);
      return true;
  }
  return false;
}

void LaserDriver::send_for(Phase phase, uint32_t now_ms) {
  core::Status s = core::Status::kInvalidArgument;
  size_t length = 0u;
  switch (phase) {
    case Phase::kAwaitQt:
    case Phase::kAwaitQtSlow:
    case Phase::kAwaitStop:
      s = scip::build_simple(scip::CommandId::kQt, tx_, sizeof(tx_), &length);
      break;
    case Phase::kAwaitSs: s = scip::build_ss(config_.baud, tx_, sizeof(tx_), &length); break;
    case Phase::kAwaitScip:
      s = scip::build_simple(scip::CommandId::kScip20, tx_, sizeof(tx_), &length);
      break;
    case Phase::kAwaitPp:
      s = scip::build_simple(scip::CommandId::kPp, tx_, sizeof(tx_), &length);
      break;
    case Phase::kAwaitMs:
      s = scip::build_ms(config_.start_step, config_.end_step, 0u, 0u, 0u, nullptr, tx_,
                         sizeof(tx_), &length);
      break;
    default: break;
  }
  phase_ = phase;
  sent_ms_ = now_ms;
  if (s != core::Status::kOk) {
    fail(now_ms);
    return;
  }
  tx_length_ = length;
  tx_sent_ = 0u;
  ++stats_.commands_sent;
}

void LaserDriver::fail(uint32_t /*now_ms*/) {
  phase_ = Phase::kIdle;
  tx_length_ = 0u;
  tx_sent_ = 0u;
}

void LaserDriver::receive(const uint8_t* bytes, size_t n, uint32_t now_ms, ScanSink& sink) {
  for (size_t i = 0; i < n; ++i) {
    const scip::ParseEvent event = parser_.feed(bytes[i]);
    if (event == scip::ParseEvent::kFrame) on_frame(parser_.frame(), now_ms, sink);
  }
  stats_.frames_rejected = parser_.stats().rejected_total();
}

void LaserDriver::on_frame(const scip::Frame& frame, uint32_t now_ms, ScanSink& sink) {
  const scip::CommandId id = frame.command.id;
  const scip::StatusCode status = frame.status.code;
  switch (phase_) {
    case Phase::kAwaitQt:
      if (id == scip::CommandId::kQt) {
        attempt_ = 1u;
        send_for(Phase::kAwaitScip, now_ms);
      }
      break;
    case Phase::kAwaitQtSlow:
      if (id == scip::CommandId::kQt) {
        attempt_ = 1u;
        send_for(Phase::kAwaitSs, now_ms);
      }
      break;
    case Phase::kAwaitSs:
      if (id != scip::CommandId::kSs) break;
      // 00: switched after this reply; 03: already at that rate.
      if (status == scip::StatusCode::kOk || status == scip::StatusCode::kCode03) {
        ++stats_.baud_switches;
        pending_baud_ = config_.baud;
        attempt_ = 1u;
        send_for(Phase::kAwaitScip, now_ms);
      } else {
        ++stats_.bad_replies;
        fail(now_ms);
      }
      break;
    case Phase::kAwaitScip:
      if (id != scip::CommandId::kScip20) break;
      if (status == scip::StatusCode::kOk || status == scip::StatusCode::kUndefinedCommand2) {
        attempt_ = 1u;
        send_for(Phase::kAwaitPp, now_ms);
      } else {
        ++stats_.bad_replies;
        fail(now_ms);
      }
      break;
    case Phase::kAwaitPp:
      if (id != scip::CommandId::kPp) break;
      if (frame.kind == scip::FrameKind::kParameters && status == scip::StatusCode::kOk &&
          scip::parse_angle_model(frame.params, frame.param_count, &model_) == core::Status::kOk &&
          scip::scan_geometry(model_, config_.start_step, config_.end_step, 0u, 2u, &geometry_) ==
              core::Status::kOk) {
        phase_ = Phase::kReady;
      } else {
        ++stats_.bad_replies;
        fail(now_ms);
      }
      break;
    case Phase::kAwaitMs:
      if (id != scip::CommandId::kMs) break;
      if (frame.kind == scip::FrameKind::kStatus && status == scip::StatusCode::kOk) {
        phase_ = Phase::kStreaming;
        last_scan_ms_ = now_ms;
      } else if (frame.kind == scip::FrameKind::kScan) {
        phase_ = Phase::kStreaming;  // the 00 reply was lost; scans prove the stream runs
        last_scan_ms_ = now_ms;
      } else {
        ++stats_.bad_replies;
        phase_ = Phase::kReady;
      }
      break;
    case Phase::kStreaming:
      if (frame.kind == scip::FrameKind::kScan && id == scip::CommandId::kMs) {
        if (frame.count != geometry_.count) {
          ++stats_.bad_replies;
          break;
        }
        last_scan_ms_ = now_ms;
        ++stats_.scans;
        sink.on_scan(frame.ranges, frame.count, geometry_, frame.timestamp_raw, now_ms);
      }
      break;
    case Phase::kAwaitStop:
      if (id == scip::CommandId::kQt) phase_ = Phase::kReady;
      break;
    default: break;
  }
}

void LaserDriver::poll(uint32_t now_ms, hal::SciPort& port) {
  if (pending_baud_ != 0u) {
    port.set_baud(pending_baud_);  // a port without rates (false) keeps going as it is
    pending_baud_ = 0u;
  }
  while (tx_sent_ < tx_length_) {
    const size_t n = port.write(tx_ + tx_sent_, tx_length_ - tx_sent_);
    if (n == 0u) break;
    tx_sent_ += n;
  }
  const bool awaiting = phase_ == Phase::kAwaitQt || phase_ == Phase::kAwaitQtSlow ||
                        phase_ == Phase::kAwaitSs || phase_ == Phase::kAwaitScip ||
                        phase_ == Phase::kAwaitPp || phase_ == Phase::kAwaitMs ||
                        phase_ == Phase::kAwaitStop;
  if (awaiting && now_ms - sent_ms_ > config_.reply_timeout_ms) {
    if (attempt_ < config_.attempts) {
      ++attempt_;
      parser_.finish();
      send_for(phase_, now_ms);
    } else if (phase_ == Phase::kAwaitQt && config_.power_on_baud != 0u &&
               config_.power_on_baud != config_.baud) {
      // No answer at the operating rate: the sensor is probably fresh from power-on.
      attempt_ = 1u;
      parser_.finish();
      pending_baud_ = config_.power_on_baud;
      send_for(Phase::kAwaitQtSlow, now_ms);
    } else {
      ++stats_.timeouts;
      fail(now_ms);
    }
  } else if (phase_ == Phase::kStreaming && now_ms - last_scan_ms_ > config_.scan_timeout_ms) {
    ++stats_.timeouts;
    fail(now_ms);
  }
}

}  // namespace firmware
}  // namespace pasillo
