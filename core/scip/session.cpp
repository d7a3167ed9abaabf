// The SCIP 2.0 session state machine (see session.hpp).
#include "core/scip/session.hpp"

#include "core/scip/timestamp.hpp"

namespace pasillo {
namespace core {
namespace scip {

namespace {

void copy_text(const char* from, char* to) {
  size_t i = 0;
  for (; from[i] != '\0' && i < kMaxIdentityText; ++i) to[i] = from[i];
  to[i] = '\0';
}

void clear_identity(Identity* identity) {
  identity->vendor[0] = '\0';
  identity->product[0] = '\0';
  identity->firmware[0] = '\0';
  identity->serial[0] = '\0';
}

}  // namespace

const char* session_fault_name(SessionFault fault) {
  switch (fault) {
    case SessionFault::kNone: return "none";
    case SessionFault::kNoSensor: return "no_sensor";
    case SessionFault::kNoReply: return "no_reply";
    case SessionFault::kBadReply: return "bad_reply";
    case SessionFault::kBadAngleModel: return "bad_angle_model";
    case SessionFault::kBadCommand: return "bad_command";
    case SessionFault::kScanTimeout: return "scan_timeout";
    case SessionFault::kRejectedFrames: return "rejected_frames";
  }
  return "unknown";
}

const char* session_phase_name(SessionPhase phase) {
  switch (phase) {
    case SessionPhase::kIdle: return "idle";
    case SessionPhase::kProbe: return "probe";
    case SessionPhase::kScip20: return "scip20";
    case SessionPhase::kSs: return "ss";
    case SessionPhase::kSettle: return "settle";
    case SessionPhase::kVv: return "vv";
    case SessionPhase::kPp: return "pp";
    case SessionPhase::kReady: return "ready";
    case SessionPhase::kStart: return "start";
    case SessionPhase::kStreaming: return "streaming";
    case SessionPhase::kStop: return "stop";
  }
  return "unknown";
}

Session::Session(const SessionConfig& config, uint32_t* ranges, size_t capacity, Identity* identity)
    : config_(config),
      identity_(identity),
      capacity_(ranges == nullptr ? 0u : capacity),
      parser_(ranges, capacity),
      model_(kUrg04lxModel),
      geometry_(),
      phase_(SessionPhase::kIdle),
      awaited_(CommandId::kNone),
      attempt_(0u),
      probe_round_(0u),
      probe_index_(0u),
      sent_ms_(0u),
      last_scan_ms_(0u),
      baud_(0u),
      pending_baud_(0u),
      tx_(),
      tx_length_(0u),
      tx_sent_(0u),
      stats_(),
      failure_() {
  failure_.fault = SessionFault::kNone;
  failure_.command = CommandId::kNone;
  failure_.status = StatusCode::kOk;
  failure_.reject = RejectReason::kGarbage;
  if (identity_ != nullptr) clear_identity(identity_);
}

link::LaserStateCode Session::state() const {
  switch (phase_) {
    case SessionPhase::kReady:
    case SessionPhase::kStart:
    case SessionPhase::kStop: return link::LaserStateCode::kStopped;
    case SessionPhase::kStreaming: return link::LaserStateCode::kSending;
    default: return link::LaserStateCode::kUninitialised;
  }
}

bool Session::busy() const {
  return phase_ != SessionPhase::kIdle && phase_ != SessionPhase::kReady &&
         phase_ != SessionPhase::kStreaming;
}

CommandId Session::stream_command() const {
  return config_.three_char ? CommandId::kMd : CommandId::kMs;
}

// The probe sequence: baud, power_on_baud, then (probe_all_rates) the other URG rates, each once.
uint32_t Session::probe_rate(size_t index) const {
  uint32_t seen[2u + kUrgRateCount];
  size_t n = 0;
  const uint32_t first[2] = {config_.baud, config_.power_on_baud};
  for (size_t k = 0; k < 2u + kUrgRateCount; ++k) {
    const uint32_t rate =
        k < 2u ? first[k] : (config_.probe_all_rates ? kUrgRateChoices[k - 2u].value : 0u);
    if (rate == 0u) continue;
    bool dup = false;
    for (size_t j = 0; j < n; ++j) dup = dup || seen[j] == rate;
    if (dup) continue;
    if (n == index) return rate;
    seen[n++] = rate;
  }
  return 0u;
}

size_t Session::probe_rate_count() const {
  size_t n = 0;
  while (probe_rate(n) != 0u) ++n;
  return n;
}

bool Session::command(link::LaserAction action, uint32_t now_ms) {
  switch (action) {
    case link::LaserAction::kInit: {
      failure_.fault = SessionFault::kNone;
      if (identity_ != nullptr) clear_identity(identity_);
      uint8_t line[kMaxCommandLength + 1u];
      size_t n = 0;
      const Command scan = make_scan_command(stream_command(), config_.start_step, config_.end_step,
                                             config_.cluster, 0u, 0u, nullptr);
      if (config_.readings() > capacity_ ||
          build_command(scan, line, sizeof(line), &n) != Status::kOk) {
        fail(SessionFault::kBadCommand, stream_command());
        return false;
      }
      probe_round_ = 0u;
      start_probe(0u, now_ms);
      return true;
    }
    case link::LaserAction::kStart:
      if (phase_ == SessionPhase::kStreaming || phase_ == SessionPhase::kStart) return true;
      if (phase_ != SessionPhase::kReady) return false;
      send(stream_command(), SessionPhase::kStart, 1u, now_ms);
      return true;
    case link::LaserAction::kStop:
      if (phase_ == SessionPhase::kReady || phase_ == SessionPhase::kStop) return true;
      if (phase_ != SessionPhase::kStreaming && phase_ != SessionPhase::kStart) return false;
      send(CommandId::kQt, SessionPhase::kStop, 1u, now_ms);
      return true;
  }
  return false;
}

void Session::start_probe(size_t index, uint32_t now_ms) {
  probe_index_ = static_cast<uint8_t>(index);
  const uint32_t rate = probe_rate(index);
  if (rate != baud_) {
    pending_baud_ = rate;
    baud_ = rate;
  }
  parser_.finish();  // a reply cut by the rate change is not a reply
  send(CommandId::kQt, SessionPhase::kProbe, 1u, now_ms);
}

void Session::send(CommandId id, SessionPhase phase, uint8_t attempt, uint32_t now_ms) {
  size_t length = 0;
  Status s = Status::kInvalidArgument;
  if (id == CommandId::kMs || id == CommandId::kMd) {
    const Command scan = make_scan_command(id, config_.start_step, config_.end_step,
                                           config_.cluster, 0u, 0u, nullptr);
    s = build_command(scan, tx_, sizeof(tx_), &length);
  } else if (id == CommandId::kSs) {
    s = build_ss(config_.baud, tx_, sizeof(tx_), &length);
  } else {
    s = build_simple(id, tx_, sizeof(tx_), &length);
  }
  if (s != Status::kOk) {
    fail(SessionFault::kBadCommand, id);
    return;
  }
  phase_ = phase;
  awaited_ = id;
  attempt_ = attempt;
  sent_ms_ = now_ms;
  tx_length_ = static_cast<uint8_t>(length);
  tx_sent_ = 0u;
  ++stats_.commands_sent;
  if (attempt > 1u) ++stats_.retries;
}

void Session::fail(SessionFault fault, CommandId command) {
  failure_.fault = fault;
  failure_.command = command;
  phase_ = SessionPhase::kIdle;
  awaited_ = CommandId::kNone;
  tx_length_ = 0u;
  tx_sent_ = 0u;
  ++stats_.failures;
}

void Session::bad_reply(const Frame& frame) {
  ++stats_.bad_replies;
  failure_.status = frame.status.code;
  failure_.raw[0] = frame.status.raw[0];
  failure_.raw[1] = frame.status.raw[1];
}

void Session::receive(const uint8_t* bytes, size_t n, uint32_t now_ms, ScanSink& sink) {
  for (size_t i = 0; i < n; ++i) {
    const ParseEvent event = parser_.feed(bytes[i]);
    if (event == ParseEvent::kFrame) {
      on_frame(parser_.frame(), now_ms, sink);
    } else if (event == ParseEvent::kRejected) {
      on_rejected(parser_.rejection(), now_ms);
    }
  }
}

void Session::after_probe(uint32_t now_ms) {
  send(CommandId::kScip20, SessionPhase::kScip20, 1u, now_ms);
}

void Session::on_rejected(const Rejection& rejection, uint32_t now_ms) {
  switch (phase_) {
    case SessionPhase::kProbe:
      // A SCIP 1.1 sensor answers QT in its own form: it is there, at this rate.
      if (rejection.command == CommandId::kQt) after_probe(now_ms);
      break;
    case SessionPhase::kScip20:
      // The 1.1 form of the SCIP2.0 reply: the sensor has switched.
      if (rejection.command == CommandId::kScip20) {
        if (baud_ != config_.baud) {
          send(CommandId::kSs, SessionPhase::kSs, 1u, now_ms);
        } else {
          send(CommandId::kVv, SessionPhase::kVv, 1u, now_ms);
        }
      }
      break;
    case SessionPhase::kStreaming:
      ++stats_.frames_rejected;
      on_stream_error();
      break;
    default: break;
  }
}

void Session::keep_identity(const Frame& frame) {
  if (identity_ == nullptr) return;
  for (size_t i = 0; i < frame.param_count; ++i) {
    const ParamLine& line = frame.params[i];
    if (line.key_is("VEND")) copy_text(line.value(), identity_->vendor);
    if (line.key_is("PROD")) copy_text(line.value(), identity_->product);
    if (line.key_is("FIRM")) copy_text(line.value(), identity_->firmware);
    if (line.key_is("SERI")) copy_text(line.value(), identity_->serial);
  }
}

void Session::on_frame(const Frame& frame, uint32_t now_ms, ScanSink& sink) {
  const CommandId id = frame.command.id;
  const StatusCode status = frame.status.code;
  switch (phase_) {
    case SessionPhase::kProbe:
      if (id == CommandId::kQt) after_probe(now_ms);  // any status: the sensor is there
      break;
    case SessionPhase::kScip20:
      if (id != CommandId::kScip20) break;
      // 00: switched; 0E: already SCIP 2.0 (the command is unknown there).
      if (status == StatusCode::kOk || status == StatusCode::kUndefinedCommand2) {
        if (baud_ != config_.baud) {
          send(CommandId::kSs, SessionPhase::kSs, 1u, now_ms);
        } else {
          send(CommandId::kVv, SessionPhase::kVv, 1u, now_ms);
        }
      } else {
        bad_reply(frame);
        fail(SessionFault::kBadReply, id);
      }
      break;
    case SessionPhase::kSs:
      if (id != CommandId::kSs) break;
      if (is_success(id, status)) {  // 00: switches after this reply; 03: already there
        ++stats_.baud_switches;
        pending_baud_ = config_.baud;
        baud_ = config_.baud;
        phase_ = SessionPhase::kSettle;
        awaited_ = CommandId::kNone;
        sent_ms_ = now_ms;
      } else {
        bad_reply(frame);
        fail(SessionFault::kBadReply, id);
      }
      break;
    case SessionPhase::kVv:
      if (id != CommandId::kVv) break;
      if (frame.kind == FrameKind::kParameters && status == StatusCode::kOk) {
        keep_identity(frame);
        send(CommandId::kPp, SessionPhase::kPp, 1u, now_ms);
      } else {
        bad_reply(frame);
        fail(SessionFault::kBadReply, id);
      }
      break;
    case SessionPhase::kPp:
      if (id != CommandId::kPp) break;
      if (frame.kind != FrameKind::kParameters || status != StatusCode::kOk) {
        bad_reply(frame);
        fail(SessionFault::kBadReply, id);
      } else if (parse_angle_model(frame.params, frame.param_count, &model_) != Status::kOk ||
                 !model_.validate().is_ok() ||
                 scan_geometry(model_, config_.start_step, config_.end_step, config_.cluster,
                               config_.three_char ? 3u : 2u, &geometry_) != Status::kOk ||
                 geometry_.count > capacity_) {
        ++stats_.bad_replies;
        model_ = kUrg04lxModel;
        fail(SessionFault::kBadAngleModel, id);
      } else {
        phase_ = SessionPhase::kReady;
        awaited_ = CommandId::kNone;
      }
      break;
    case SessionPhase::kStart:
      if (id != stream_command()) break;
      if (frame.kind == FrameKind::kStatus && status == StatusCode::kOk) {
        phase_ = SessionPhase::kStreaming;
        awaited_ = CommandId::kNone;
        last_scan_ms_ = now_ms;
        stats_.consecutive_errors = 0u;
      } else if (frame.kind == FrameKind::kScan) {
        // The 00 reply was lost: scans prove the stream runs.
        phase_ = SessionPhase::kStreaming;
        awaited_ = CommandId::kNone;
        last_scan_ms_ = now_ms;
        stats_.consecutive_errors = 0u;
        on_scan_frame(frame, now_ms, sink);
      } else {
        bad_reply(frame);
        failure_.fault = SessionFault::kBadReply;
        failure_.command = id;
        phase_ = SessionPhase::kReady;  // still stopped: the sensor refused the command
        awaited_ = CommandId::kNone;
      }
      break;
    case SessionPhase::kStreaming:
      if (frame.kind == FrameKind::kScan) on_scan_frame(frame, now_ms, sink);
      break;
    case SessionPhase::kStop:
      if (id == CommandId::kQt) {
        phase_ = SessionPhase::kReady;
        awaited_ = CommandId::kNone;
      }
      break;
    default: break;
  }
}

void Session::on_scan_frame(const Frame& frame, uint32_t now_ms, ScanSink& sink) {
  const Command& c = frame.command;
  const uint8_t cluster = config_.cluster == 0u ? 1u : config_.cluster;
  const uint8_t echo_cluster = c.cluster == 0u ? 1u : c.cluster;
  if (c.id != stream_command() || c.start_step != config_.start_step ||
      c.end_step != config_.end_step || echo_cluster != cluster || frame.count != geometry_.count) {
    ++stats_.frames_mismatched;
    on_stream_error();
    return;
  }
  stats_.consecutive_errors = 0u;
  last_scan_ms_ = now_ms;
  ++stats_.scans;
  ScanDelivery scan;
  scan.raw = frame.ranges;
  scan.count = frame.count;
  scan.geometry = &geometry_;
  scan.sensor_ms = frame.timestamp_raw & (kTimestampPeriod - 1u);
  scan.received_ms = now_ms;
  sink.on_scan(scan);
}

void Session::on_stream_error() {
  ++stats_.consecutive_errors;
  if (stats_.consecutive_errors >= config_.max_consecutive_errors) {
    failure_.reject = parser_.rejection().reason;
    fail(SessionFault::kRejectedFrames, stream_command());
  }
}

void Session::on_timeout(uint32_t now_ms) {
  if (phase_ == SessionPhase::kProbe) {
    size_t next = static_cast<size_t>(probe_index_) + 1u;
    if (next >= probe_rate_count()) {
      next = 0u;
      ++probe_round_;
    }
    if (probe_round_ >= config_.attempts) {
      ++stats_.timeouts;
      fail(SessionFault::kNoSensor, CommandId::kQt);
      return;
    }
    start_probe(next, now_ms);
    return;
  }
  if (attempt_ < config_.attempts) {
    parser_.finish();
    send(awaited_, phase_, static_cast<uint8_t>(attempt_ + 1u), now_ms);
    return;
  }
  ++stats_.timeouts;
  fail(SessionFault::kNoReply, awaited_);
}

void Session::poll(uint32_t now_ms, SessionPort& port) {
  if (phase_ == SessionPhase::kSettle && now_ms - sent_ms_ >= kBaudSettleMs) {
    parser_.finish();
    send(CommandId::kVv, SessionPhase::kVv, 1u, now_ms);
  } else if (busy() && phase_ != SessionPhase::kSettle &&
             now_ms - sent_ms_ > config_.reply_timeout_ms) {
    on_timeout(now_ms);
  } else if (phase_ == SessionPhase::kStreaming &&
             now_ms - last_scan_ms_ > config_.scan_timeout_ms) {
    ++stats_.timeouts;
    fail(SessionFault::kScanTimeout, stream_command());
  }
  if (pending_baud_ != 0u) {
    port.set_baud(pending_baud_);  // a port without rates goes on at the rate it has
    pending_baud_ = 0u;
  }
  while (tx_sent_ < tx_length_) {
    const size_t n = port.write(tx_ + tx_sent_, static_cast<size_t>(tx_length_ - tx_sent_));
    if (n == 0u) break;
    tx_sent_ = static_cast<uint8_t>(tx_sent_ + n);
  }
}

uint32_t Session::wait_ms(uint32_t now_ms) const {
  if (pending_baud_ != 0u || tx_sent_ < tx_length_) return 0u;
  uint32_t limit = 0u;
  uint32_t since = 0u;
  if (phase_ == SessionPhase::kSettle) {
    limit = kBaudSettleMs;
    since = sent_ms_;
  } else if (busy()) {
    limit = config_.reply_timeout_ms + 1u;
    since = sent_ms_;
  } else if (phase_ == SessionPhase::kStreaming) {
    limit = config_.scan_timeout_ms + 1u;
    since = last_scan_ms_;
  } else {
    return 0xFFFFFFFFu;
  }
  const uint32_t elapsed = now_ms - since;
  return elapsed >= limit ? 0u : limit - elapsed;
}

}  // namespace scip
}  // namespace core
}  // namespace pasillo
