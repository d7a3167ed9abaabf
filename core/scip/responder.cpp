// Responder: the URG-04LX's answers to SCIP 2.0 commands, its revolutions and
// its stream, written with the core reply encoders.
#include "core/scip/responder.hpp"

#include "core/scip/angle_model.hpp"
#include "core/scip/command_check.hpp"
#include "core/scip/encoding.hpp"
#include "core/scip/reply_encoder.hpp"
#include "core/scip/session_config.hpp"
#include "core/scip/status_code.hpp"

namespace pasillo {
namespace core {
namespace scip {
namespace {

// Longest FIRM / SERI value [chars].
constexpr size_t kMaxIdentityValue = 40u;
// A parameter line's text buffer: "KEY:" + value + NUL [bytes].
constexpr size_t kParamText = kMaxIdentityValue + 8u;
// Smallest reading that is a distance; below it an error code [mm].
constexpr uint32_t kMinDistance = 20u;

// The two characters of a status parse_command_detailed() names.
void status_chars(StatusCode code, uint8_t* s) {
  s[0] = '0';
  switch (code) {
    case StatusCode::kOk: s[1] = '0'; break;
    case StatusCode::kCode01: s[1] = '1'; break;
    case StatusCode::kCode02: s[1] = '2'; break;
    case StatusCode::kCode03: s[1] = '3'; break;
    case StatusCode::kCode04: s[1] = '4'; break;
    case StatusCode::kCode05: s[1] = '5'; break;
    case StatusCode::kCode06: s[1] = '6'; break;
    case StatusCode::kCode07: s[1] = '7'; break;
    case StatusCode::kMissingParameters1: s[1] = 'C'; break;
    case StatusCode::kUndefinedCommand1: s[1] = 'D'; break;
    case StatusCode::kMissingParameters2: s[1] = 'F'; break;
    case StatusCode::kTagTooLong: s[1] = 'G'; break;
    case StatusCode::kTagInvalid: s[1] = 'H'; break;
    default: s[1] = 'E'; break;
  }
}

// A NUL-terminated text built in a fixed buffer (cut at its capacity).
class Text {
 public:
  Text() { buf_[0] = '\0'; }
  Text& put(const char* s) {
    for (; s != nullptr && *s != '\0' && n_ + 1u < kParamText; ++s) buf_[n_++] = *s;
    buf_[n_] = '\0';
    return *this;
  }
  Text& decimal(uint32_t v) {
    char d[10];
    size_t k = 0;
    do {
      d[k++] = static_cast<char>('0' + v % 10u);
      v /= 10u;
    } while (v != 0u && k < sizeof d);
    while (k > 0u && n_ + 1u < kParamText) buf_[n_++] = d[--k];
    buf_[n_] = '\0';
    return *this;
  }
  Text& hex6(uint32_t v) {
    static const char kDigits[] = "0123456789ABCDEF";
    for (int shift = 20; shift >= 0 && n_ + 1u < kParamText; shift -= 4) {
      buf_[n_++] = kDigits[(v >> static_cast<uint32_t>(shift)) & 0xFu];
    }
    buf_[n_] = '\0';
    return *this;
  }
  const char* c_str() const { return buf_; }

 private:
  char buf_[kParamText];
  size_t n_ = 0;
};

bool valid_value(const char* s) {
  if (s == nullptr) return false;
  size_t n = 0;
  for (; s[n] != '\0'; ++n) {
    const char c = s[n];
    if (n >= kMaxIdentityValue || c < 0x20 || c > 0x7E || c == ';') return false;
  }
  return true;
}

constexpr const char* kModel = "MODL:URG-04LX(Hokuyo Automatic Co.,Ltd.)";

}  // namespace

bool urg04lx_supports_baud(uint32_t baud) {
  return baud == 19200u || baud == 57600u || baud == 115200u || baud == 250000u ||
         baud == 500000u || baud == 750000u;
}

ConfigCheck ResponderConfig::validate() const {
  if (!is_urg_rate(power_on_baud)) return ConfigCheck::fail("power_on_baud", "must be a URG rate");
  if (scan_period_ms > 10000u) return ConfigCheck::fail("scan_period_ms", "must be 0..10000");
  if (last_step > kUrg04lxMaxStep) return ConfigCheck::fail("last_step", "must be <= 768");
  if (first_step > last_step) return ConfigCheck::fail("first_step", "must be <= last_step");
  if (!valid_value(firmware)) {
    return ConfigCheck::fail("firmware", "1..40 printable characters, no ';'");
  }
  if (!valid_value(serial))
    return ConfigCheck::fail("serial", "1..40 printable characters, no ';'");
  return ConfigCheck::ok();
}

Responder::Responder(const ResponderConfig& config, ResponderScanSource& source,
                     ResponderPort& port)
    : config_(config),
      source_(source),
      port_(port),
      baud_(config.power_on_baud),
      laser_on_(false),
      streaming_(false),
      scan_waiting_(false),
      stream_(make_command(CommandId::kNone)),
      remaining_(0u),
      skip_left_(0u),
      next_tick_(0u),
      latest_ms_(0u),
      line_length_(0u),
      line_overflow_(false),
      stats_() {
  for (size_t i = 0; i <= kUrg04lxMaxStep; ++i) latest_[i] = 0u;
}

void Responder::receive(const uint8_t* data, size_t n, uint32_t now_ms) {
  if (data == nullptr) return;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t c = data[i];
    if (c == '\n' || c == '\r') {
      if (line_overflow_) {
        ++stats_.lines_too_long;
      } else if (line_length_ > 0u) {
        on_line(line_, line_length_, now_ms);
      }
      line_length_ = 0u;
      line_overflow_ = false;
    } else if (line_length_ < kResponderMaxLine) {
      line_[line_length_++] = c;
    } else {
      line_overflow_ = true;
    }
  }
}

void Responder::on_line(const uint8_t* line, size_t n, uint32_t now_ms) {
  ++stats_.commands;
  const CommandCheck check = parse_command_detailed(line, n);
  if (check.status != StatusCode::kOk) {
    uint8_t s[2];
    status_chars(check.status, s);
    ++stats_.bad_commands;
    reply_raw_status(line, n, s[0], s[1]);
    return;
  }
  const Command& c = check.command;
  switch (c.id) {
    case CommandId::kScip20: reply_status(c, '0', 'E'); break;  // already speaking SCIP 2.0
    case CommandId::kQt:
      streaming_ = false;
      stop_laser();
      reply_status(c, '0', '0');
      break;
    case CommandId::kRs:
      streaming_ = false;
      stop_laser();
      reply_status(c, '0', '0');
      if (baud_ != config_.power_on_baud) change_baud(config_.power_on_baud);
      break;
    case CommandId::kBm:
      if (laser_on_) {
        reply_status(c, '0', '2');  // already on (a success for BM)
      } else {
        start_laser(now_ms);
        (void)revolve(now_ms);
        reply_status(c, '0', '0');
      }
      break;
    case CommandId::kSs:
      if (c.baud == baud_) {
        reply_status(c, '0', '3');  // already at that rate (a success for SS)
      } else if (c.baud == 38400u) {
        ++stats_.bad_commands;
        reply_status(c, '0', '4');  // in the SCIP list, not on the URG-04LX
      } else if (!urg04lx_supports_baud(c.baud)) {
        ++stats_.bad_commands;
        reply_status(c, '0', '2');
      } else {
        reply_status(c, '0', '0');
        change_baud(c.baud);  // after the reply, as the sensor
      }
      break;
    case CommandId::kVv: reply_identity(c); break;
    case CommandId::kPp: {
      Text dmin, dmax, ares, amin, amax, afrt, scan;
      dmin.put("DMIN:").decimal(kUrg04lxModel.dmin_mm);
      dmax.put("DMAX:").decimal(kUrg04lxModel.dmax_mm);
      ares.put("ARES:").decimal(kUrg04lxModel.ares);
      amin.put("AMIN:").decimal(config_.first_step);
      amax.put("AMAX:").decimal(config_.last_step);
      afrt.put("AFRT:").decimal(kUrg04lxModel.afrt);
      scan.put("SCAN:").decimal(kUrg04lxModel.scan_rpm);
      const char* lines[] = {kModel,       dmin.c_str(), dmax.c_str(), ares.c_str(),
                             amin.c_str(), amax.c_str(), afrt.c_str(), scan.c_str()};
      reply_params(c, lines, sizeof lines / sizeof lines[0]);
      break;
    }
    case CommandId::kIi: reply_state(c, now_ms); break;
    case CommandId::kMs:
    case CommandId::kMd:
    case CommandId::kGs:
    case CommandId::kGd: on_scan_command(c, now_ms); break;
    default:
      ++stats_.bad_commands;
      reply_status(c, '0', 'E');
      break;
  }
}

void Responder::on_scan_command(const Command& c, uint32_t now_ms) {
  if (c.end_step > kUrg04lxMaxStep) {
    ++stats_.bad_commands;
    reply_status(c, '0', '4');
  } else if (c.end_step < c.start_step) {
    ++stats_.bad_commands;
    reply_status(c, '0', '5');
  } else if (is_streaming_command(c.id)) {
    reply_status(c, '0', '0');
    streaming_ = true;
    stream_ = c;
    remaining_ = c.scans;
    skip_left_ = 0u;
    scan_waiting_ = false;
    if (!laser_on_) start_laser(now_ms);
  } else if (!laser_on_) {
    ++stats_.bad_commands;
    reply_status(c, '1', '0');  // GS/GD: the laser is off
  } else {
    reply_scan(c, true);
  }
}

bool Responder::revolve(uint32_t stamp_ms) {
  if (!laser_on_) return false;
  ++stats_.revolutions;
  const size_t count = config_.readings();
  if (source_.next_scan(values_, count)) {
    for (size_t i = 0; i < count; ++i) latest_[config_.first_step + i] = values_[i];
    latest_ms_ = stamp_ms & 0xFFFFFFu;
  } else {
    ++stats_.source_misses;
  }
  if (!streaming_) return true;
  if (skip_left_ > 0u) {
    --skip_left_;
    return true;
  }
  skip_left_ = stream_.skip;
  if (port_.busy()) {
    scan_waiting_ = true;  // sent as soon as the line is free
    return true;
  }
  send_stream_scan();
  return true;
}

void Responder::poll(uint32_t now_ms) {
  if (laser_on_ && config_.scan_period_ms > 0u && static_cast<int32_t>(now_ms - next_tick_) >= 0) {
    (void)revolve(now_ms);
    next_tick_ += config_.scan_period_ms;
    if (static_cast<int32_t>(next_tick_ - now_ms) <= 0)
      next_tick_ = now_ms + config_.scan_period_ms;
  }
  if (scan_waiting_ && streaming_ && !port_.busy()) send_stream_scan();
}

uint32_t Responder::wait_ms(uint32_t now_ms) const {
  if (scan_waiting_ && streaming_ && !port_.busy()) return 0u;
  if (!laser_on_ || config_.scan_period_ms == 0u) return 0xFFFFFFFFu;
  const int32_t d = static_cast<int32_t>(next_tick_ - now_ms);
  return d <= 0 ? 0u : static_cast<uint32_t>(d);
}

void Responder::send_stream_scan() {
  scan_waiting_ = false;
  Command echo = stream_;
  if (stream_.scans > 0u) {
    if (remaining_ > 0u) --remaining_;
    echo.scans = static_cast<uint8_t>(remaining_);
  }
  reply_scan(echo, false);
  if (stream_.scans > 0u && remaining_ == 0u) {
    streaming_ = false;
    stop_laser();
  }
}

void Responder::reply_scan(const Command& echo, bool to_command) {
  const uint32_t cluster = echo.cluster == 0u ? 1u : echo.cluster;
  const uint32_t limit = max_encodable(encoding_width(echo.id));
  size_t count = 0;
  for (uint32_t s = echo.start_step; s <= echo.end_step && count <= kUrg04lxMaxStep; s += cluster) {
    const uint32_t last = s + cluster - 1u < echo.end_step ? s + cluster - 1u : echo.end_step;
    // A cluster reads its nearest distance, or its first value when none is a distance.
    uint32_t best = 0u;
    bool have_distance = false;
    const uint32_t first = latest_[s];
    for (uint32_t step = s; step <= last; ++step) {
      const uint32_t v = latest_[step];
      if (v >= kMinDistance && (!have_distance || v < best)) {
        best = v;
        have_distance = true;
      }
    }
    uint32_t out = have_distance ? best : first;
    if (out > limit) out = 0u;  // beyond what the encoding can say: no return
    values_[count++] = out;
  }
  size_t n = 0;
  if (encode_scan_reply(echo, latest_ms_, values_, count, out_, sizeof out_, &n) != Status::kOk) {
    return;
  }
  ++stats_.scans_sent;
  const uint8_t s = is_streaming_command(echo.id) ? '9' : '0';  // MS/MD 99, GS/GD 00
  write(n, ReplyInfo{to_command, true, {s, s}, latest_ms_});
}

void Responder::reply_status(const Command& echo, uint8_t s0, uint8_t s1) {
  size_t n = 0;
  if (encode_status_reply(echo, s0, s1, out_, sizeof out_, &n) != Status::kOk) return;
  write(n, ReplyInfo{true, false, {s0, s1}, 0u});
}

void Responder::reply_raw_status(const uint8_t* line, size_t n, uint8_t s0, uint8_t s1) {
  // The echo is the line as received (it did not parse, so it cannot be rebuilt).
  size_t k = 0;
  for (size_t i = 0; i < n && i < kResponderMaxLine; ++i) out_[k++] = line[i];
  const uint8_t pair[2] = {s0, s1};
  out_[k++] = kLf;
  out_[k++] = s0;
  out_[k++] = s1;
  out_[k++] = checksum(pair, 2);
  out_[k++] = kLf;
  out_[k++] = kLf;
  write(k, ReplyInfo{true, false, {s0, s1}, 0u});
}

void Responder::reply_params(const Command& echo, const char* const* lines, size_t count) {
  size_t n = 0;
  if (encode_param_reply(echo, lines, count, out_, sizeof out_, &n) != Status::kOk) return;
  write(n, ReplyInfo{true, false, {'0', '0'}, 0u});
}

void Responder::reply_identity(const Command& echo) {
  Text firm, seri;
  firm.put("FIRM:").put(config_.firmware);
  seri.put("SERI:").put(config_.serial);
  const char* lines[] = {"VEND:Hokuyo Automatic Co.,Ltd.", "PROD:SOKUIKI Sensor URG-04LX",
                         firm.c_str(), "PROT:SCIP 2.0", seri.c_str()};
  reply_params(echo, lines, sizeof lines / sizeof lines[0]);
}

void Responder::reply_state(const Command& echo, uint32_t now_ms) {
  Text sbps, time;
  sbps.put("SBPS:").decimal(baud_).put("[bps]");
  time.put("TIME:").hex6(now_ms & 0xFFFFFFu);
  const char* lines[] = {kModel,
                         laser_on_ ? "LASR:ON" : "LASR:OFF",
                         "SCSP:Initial(600)[rpm]",
                         streaming_ ? "MESM:Measuring by Normal Mode" : "MESM:Idle",
                         sbps.c_str(),
                         time.c_str(),
                         "STAT:Sensor works well."};
  reply_params(echo, lines, sizeof lines / sizeof lines[0]);
}

void Responder::start_laser(uint32_t now_ms) {
  laser_on_ = true;
  next_tick_ = now_ms + config_.scan_period_ms;
}

void Responder::stop_laser() {
  laser_on_ = false;
  scan_waiting_ = false;
}

void Responder::change_baud(uint32_t baud) {
  baud_ = baud;
  port_.set_baud(baud);
}

void Responder::write(size_t n, const ReplyInfo& info) {
  port_.write(out_, n, info);
}

}  // namespace scip
}  // namespace core
}  // namespace pasillo
