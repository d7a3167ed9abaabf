// The virtual URG-04LX: SCIP 2.0 command handling, scan streaming, wire pacing
// and fault injection over one poll loop.
#include "components/urg_emulator/urg_emulator.hpp"

#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include "core/scip/command_check.hpp"
#include "core/scip/encoding.hpp"
#include "core/scip/reply_encoder.hpp"

namespace pasillo {
namespace urg {
namespace {

namespace scip = core::scip;
using scip::CommandId;
using scip::StatusCode;

constexpr std::size_t kMaxLine = 256;             // longest command line handled [bytes]
constexpr std::size_t kMaxQueued = 256u * 1024u;  // output kept while nobody reads [bytes]
constexpr const char* kModel = "MODL:URG-04LX(Hokuyo Automatic Corporation)";

// The two characters of a status code this emulator sends.
const char* status_chars(StatusCode code) {
  switch (code) {
    case StatusCode::kOk: return "00";
    case StatusCode::kCode01: return "01";
    case StatusCode::kCode02: return "02";
    case StatusCode::kCode03: return "03";
    case StatusCode::kCode04: return "04";
    case StatusCode::kCode05: return "05";
    case StatusCode::kCode06: return "06";
    case StatusCode::kCode07: return "07";
    case StatusCode::kMissingParameters1: return "0C";
    case StatusCode::kUndefinedCommand1: return "0D";
    case StatusCode::kMissingParameters2: return "0F";
    case StatusCode::kTagTooLong: return "0G";
    case StatusCode::kTagInvalid: return "0H";
    default: return "0E";
  }
}

// The line with control and non-ASCII bytes as \xNN, for logs.
std::string printable(const std::string& line) {
  std::string out;
  for (char ch : line) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7F) {
      out.push_back(ch);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02X", c);
      out += buf;
    }
  }
  return out;
}

}  // namespace

bool urg_supports_baud(uint32_t baud) {
  return baud == 19200 || baud == 57600 || baud == 115200 || baud == 250000 || baud == 500000 ||
         baud == 750000;
}

UrgEmulator::UrgEmulator(UrgEmulatorOptions options, std::unique_ptr<ScanSource> source)
    : options_(std::move(options)),
      source_(std::move(source)),
      baud_(options_.baud),
      rng_(options_.seed),
      start_(Clock::now()),
      latest_(kScanReadings, 0u) {}

UrgEmulator::~UrgEmulator() {
  if (timing_log_ != nullptr) std::fclose(timing_log_);
}

bool UrgEmulator::open(std::string* error) {
  if (!serial::is_supported_baud(options_.baud)) {
    if (error != nullptr) *error = "unsupported baud rate " + std::to_string(options_.baud);
    return false;
  }
  if (options_.scan_period_ms < 1 || options_.scan_period_ms > kMaxScanPeriodMs) {
    if (error != nullptr)
      *error = "scan period out of 1.." + std::to_string(kMaxScanPeriodMs) + " ms";
    return false;
  }
  if (!options_.timing_log.empty() && timing_log_ == nullptr) {
    timing_log_ = std::fopen(options_.timing_log.c_str(), "w");
    if (timing_log_ == nullptr) {
      if (error != nullptr) {
        *error = "cannot write the timing log " + options_.timing_log + ": " + std::strerror(errno);
      }
      return false;
    }
    // Line-buffered: each line is in the file once its frame has been written.
    std::setvbuf(timing_log_, nullptr, _IOLBF, 4096);
  }
  if (options_.device.empty()) {
    if (!pty_.open(options_.baud, options_.pty_link, error)) return false;
    client_path_ = pty_.client_path();
  } else {
    if (!port_.open(options_.device, options_.baud, error)) return false;
    client_path_ = options_.device;
  }
  baud_ = options_.baud;
  start_ = Clock::now();
  next_byte_time_ = start_;
  return true;
}

const std::string& UrgEmulator::client_path() const {
  return client_path_;
}

int UrgEmulator::io_fd() const {
  return options_.device.empty() ? pty_.master_fd() : port_.fd();
}

void UrgEmulator::close_device() {
  pty_.close();
  port_.close();
}

bool UrgEmulator::apply_baud(uint32_t baud, std::string* error) {
  const bool ok =
      options_.device.empty() ? pty_.set_baud(baud, error) : port_.set_baud(baud, error);
  if (ok) baud_ = baud;
  return ok;
}

uint32_t UrgEmulator::now_ms(Clock::time_point now) const {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now - start_).count();
  return static_cast<uint32_t>(static_cast<uint64_t>(ms) & 0xFFFFFFu);
}

bool UrgEmulator::chance(double p) {
  if (p <= 0.0) return false;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p;
}

int UrgEmulator::run(int stop_fd) {
  const bool has_hangup = options_.hangup_after_s > 0.0;
  const Clock::time_point hangup_at =
      start_ + std::chrono::duration_cast<Clock::duration>(
                   std::chrono::duration<double>(has_hangup ? options_.hangup_after_s : 0.0));
  std::string error;
  uint8_t buf[512];
  for (;;) {
    Clock::time_point now = Clock::now();
    if (has_hangup && now >= hangup_at) {
      std::fprintf(stderr, "pasillo-urg-emulator: closing %s after %.3f s (--hangup-after-s)\n",
                   client_path_.c_str(), options_.hangup_after_s);
      close_device();
      return 0;
    }
    if (laser_on_ && now >= next_tick_) {
      on_tick(now);
      const std::chrono::milliseconds period(options_.scan_period_ms);
      next_tick_ += period;
      if (next_tick_ <= now) next_tick_ = now + period;
    }
    if (!flush(now, &error)) {
      std::fprintf(stderr, "pasillo-urg-emulator: error: %s\n", error.c_str());
      close_device();
      return 1;
    }

    Clock::time_point wake = now + std::chrono::seconds(1);
    if (laser_on_) wake = std::min(wake, next_tick_);
    if (has_hangup) wake = std::min(wake, hangup_at);
    const bool paced_wait = options_.realtime_wire && queued() > 0 && next_byte_time_ > now;
    if (paced_wait) wake = std::min(wake, next_byte_time_);
    const auto wait_us = std::chrono::duration_cast<std::chrono::microseconds>(wake - now).count();
    const int timeout_ms = wait_us <= 0 ? 0 : static_cast<int>((wait_us + 999) / 1000);

    pollfd fds[2];
    fds[0] = pollfd{stop_fd, POLLIN, 0};
    short events = POLLIN;
    if (queued() > 0 && !paced_wait) events = static_cast<short>(events | POLLOUT);
    fds[1] = pollfd{io_fd(), events, 0};
    const int r = ::poll(fds, 2, timeout_ms);
    if (r < 0) {
      if (errno == EINTR) continue;
      std::fprintf(stderr, "pasillo-urg-emulator: error: poll failed: %s\n", std::strerror(errno));
      close_device();
      return 1;
    }
    if ((fds[0].revents & (POLLIN | POLLHUP)) != 0) {
      close_device();
      return 0;
    }
    if ((fds[1].revents & POLLIN) != 0) {
      const ssize_t got = ::read(io_fd(), buf, sizeof(buf));
      if (got > 0) {
        on_bytes(buf, static_cast<std::size_t>(got), Clock::now());
      } else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
        std::fprintf(stderr, "pasillo-urg-emulator: error: %s: device lost (%s)\n",
                     client_path_.c_str(), got == 0 ? "end of file" : std::strerror(errno));
        close_device();
        return 1;
      }
    } else if ((fds[1].revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) {
      std::fprintf(stderr, "pasillo-urg-emulator: error: %s: device hung up\n",
                   client_path_.c_str());
      close_device();
      return 1;
    }
  }
}

void UrgEmulator::on_bytes(const uint8_t* data, std::size_t n, Clock::time_point now) {
  for (std::size_t i = 0; i < n; ++i) {
    const uint8_t c = data[i];
    if (c == '\n' || c == '\r') {
      if (rx_overflow_) {
        ++stats_.lines_too_long;
        if (options_.verbose) {
          std::fprintf(stderr, "pasillo-urg-emulator: debug: ignored a line over %zu bytes\n",
                       kMaxLine);
        }
      } else if (!rx_line_.empty()) {
        on_line(rx_line_, now);
      }
      rx_line_.clear();
      rx_overflow_ = false;
    } else if (rx_line_.size() < kMaxLine) {
      rx_line_.push_back(static_cast<char>(c));
    } else {
      rx_overflow_ = true;
    }
  }
}

void UrgEmulator::on_line(const std::string& line, Clock::time_point now) {
  ++stats_.commands;
  const scip::CommandCheck check =
      scip::parse_command_detailed(reinterpret_cast<const uint8_t*>(line.data()), line.size());
  std::string answer;
  const scip::Command& cmd = check.command;
  const auto status = [&](const char* s) {
    answer = s;
    reply_status(cmd, s);
  };
  if (check.status != StatusCode::kOk) {
    answer = status_chars(check.status);
    reply_status(line, check.status);
  } else {
    switch (cmd.id) {
      case CommandId::kScip20: status("0E"); break;  // already speaking SCIP 2.0
      case CommandId::kQt:
        streaming_ = false;
        stop_laser();
        status("00");
        break;
      case CommandId::kRs:
        streaming_ = false;
        stop_laser();
        status("00");
        if (baud_ != options_.baud || pending_baud_ != 0) {
          pending_baud_ = options_.baud;
          pending_baud_mark_ = tx_queued_total_;
        }
        break;
      case CommandId::kBm:
        if (laser_on_) {
          status("02");
        } else {
          start_laser(now);
          measure(now);
          status("00");
        }
        break;
      case CommandId::kSs: {
        const uint32_t target = pending_baud_ != 0 ? pending_baud_ : baud_;
        if (cmd.baud == target) {
          status("03");
        } else if (cmd.baud == 38400) {
          status("04");  // in the SCIP list, not on the URG-04LX
        } else if (!urg_supports_baud(cmd.baud)) {
          status("02");
        } else {
          status("00");
          pending_baud_ = cmd.baud;
          pending_baud_mark_ = tx_queued_total_;
        }
        break;
      }
      case CommandId::kVv:
        answer = "00";
        reply_params(cmd, {"VEND:Hokuyo Automatic Co.,Ltd.", "PROD:SOKUIKI Sensor URG-04LX",
                           "FIRM:3.3.00(pasillo urg emulator)", "PROT:SCIP 2.0", "SERI:H0000000"});
        break;
      case CommandId::kPp:
        answer = "00";
        reply_params(cmd, {kModel, "DMIN:20", "DMAX:5600", "ARES:1024", "AMIN:44", "AMAX:725",
                           "AFRT:384", "SCAN:600"});
        break;
      case CommandId::kIi: {
        answer = "00";
        char time_line[32];
        std::snprintf(time_line, sizeof(time_line), "TIME:%06X", now_ms(now));
        reply_params(
            cmd, {kModel, laser_on_ ? "LASR:ON" : "LASR:OFF", "SCSP:Initial(600)[rpm]",
                  streaming_ ? "MESM:Measuring by Normal Mode" : "MESM:Idle",
                  "SBPS:" + std::to_string(baud_) + "[bps]", time_line, "STAT:Sensor works well."});
        break;
      }
      case CommandId::kMs:
      case CommandId::kMd:
      case CommandId::kGs:
      case CommandId::kGd:
        if (cmd.end_step > kMaxStep) {
          status("04");
        } else if (cmd.end_step < cmd.start_step) {
          status("05");
        } else if (scip::is_streaming_command(cmd.id)) {
          status("00");
          streaming_ = true;
          stream_ = cmd;
          remaining_ = cmd.scans;
          skip_left_ = 0;
          scan_waiting_ = false;
          if (!laser_on_) start_laser(now);
        } else if (!laser_on_) {
          status("10");  // GD/GS: laser is off
        } else {
          answer = "00";
          reply_scan(cmd);
        }
        break;
      default: status("0E"); break;
    }
  }
  if (options_.verbose) {
    std::fprintf(stderr, "pasillo-urg-emulator: debug: command '%s' -> %s\n",
                 printable(line).c_str(), answer.c_str());
  }
}

void UrgEmulator::reply_status(const std::string& echo, StatusCode code) {
  const char* s = status_chars(code);
  std::string out = echo;
  out.push_back('\n');
  out.push_back(s[0]);
  out.push_back(s[1]);
  const uint8_t pair[2] = {static_cast<uint8_t>(s[0]), static_cast<uint8_t>(s[1])};
  out.push_back(static_cast<char>(scip::checksum(pair, 2)));
  out += "\n\n";
  enqueue(reinterpret_cast<const uint8_t*>(out.data()), out.size());
}

void UrgEmulator::reply_status(const scip::Command& echo, const char* status) {
  uint8_t buf[scip::kMaxCommandLength + 8];
  std::size_t n = 0;
  if (scip::encode_status_reply(echo, static_cast<uint8_t>(status[0]),
                                static_cast<uint8_t>(status[1]), buf, sizeof(buf),
                                &n) == core::Status::kOk) {
    enqueue(buf, n);
  }
}

void UrgEmulator::reply_params(const scip::Command& echo, const std::vector<std::string>& lines) {
  std::vector<const char*> texts;
  std::size_t size = scip::kMaxCommandLength + 8;
  for (const std::string& l : lines) {
    texts.push_back(l.c_str());
    size += l.size() + 3;
  }
  std::vector<uint8_t> buf(size);
  std::size_t n = 0;
  if (scip::encode_param_reply(echo, texts.data(), texts.size(), buf.data(), buf.size(), &n) ==
      core::Status::kOk) {
    enqueue(buf.data(), n);
  }
}

std::vector<uint32_t> UrgEmulator::scan_values(const scip::Command& command) const {
  const uint32_t cluster = command.cluster == 0 ? 1u : command.cluster;
  const uint32_t limit = scip::max_encodable(scip::encoding_width(command.id));
  std::vector<uint32_t> values;
  for (uint32_t s = command.start_step; s <= command.end_step; s += cluster) {
    const uint32_t last = std::min<uint32_t>(s + cluster - 1u, command.end_step);
    uint32_t best = 0;
    bool have_valid = false;
    uint32_t first = 0;
    for (uint32_t step = s; step <= last; ++step) {
      const uint32_t v = step >= kFirstStep && step <= kLastStep ? latest_[step - kFirstStep] : 0u;
      if (step == s) first = v;
      if (v >= 20u && (!have_valid || v < best)) {
        best = v;
        have_valid = true;
      }
    }
    uint32_t out = have_valid ? best : first;
    if (out > limit) out = 0;  // beyond what the encoding can say: no return
    values.push_back(out);
  }
  return values;
}

void UrgEmulator::reply_scan(const scip::Command& echo) {
  const std::vector<uint32_t> values = scan_values(echo);
  std::vector<uint8_t> buf(scip::scan_reply_size(echo, values.size()) + 8);
  std::size_t n = 0;
  if (scip::encode_scan_reply(echo, latest_ms_, values.data(), values.size(), buf.data(),
                              buf.size(), &n) != core::Status::kOk) {
    return;
  }
  ++stats_.scans_sent;
  if (chance(line_noise_.load() ? 0.5 : options_.corrupt_rate)) {
    // Lines: echo, status, timestamp, data..., empty. Spoil one data line's checksum.
    std::vector<std::size_t> line_ends;
    for (std::size_t i = 0; i < n; ++i) {
      if (buf[i] == '\n') line_ends.push_back(i);
    }
    if (line_ends.size() >= 5) {
      const std::size_t data_lines = line_ends.size() - 4;
      const std::size_t k = 3 + static_cast<std::size_t>(rng_() % data_lines);
      uint8_t& sum = buf[line_ends[k] - 1];
      const uint32_t shift = 1u + static_cast<uint32_t>(rng_() % 63u);
      sum = static_cast<uint8_t>(0x30u + ((static_cast<uint32_t>(sum) - 0x30u + shift) & 0x3Fu));
      ++stats_.frames_corrupted;
    }
  }
  const uint64_t overflowed = stats_.frames_overflowed;
  enqueue(buf.data(), n);
  if (timing_log_ != nullptr && stats_.frames_overflowed == overflowed) {
    frame_ends_.push_back(FrameEnd{tx_queued_total_, latest_ms_});
  }
}

void UrgEmulator::start_laser(Clock::time_point now) {
  laser_on_ = true;
  next_tick_ = now + std::chrono::milliseconds(options_.scan_period_ms);
}

void UrgEmulator::stop_laser() {
  laser_on_ = false;
  scan_waiting_ = false;
}

bool UrgEmulator::measure(Clock::time_point now) {
  std::vector<uint32_t> scan;
  std::string error;
  if (!source_->next_scan(&scan, &error) || scan.size() != kScanReadings) {
    if (options_.verbose) {
      std::fprintf(stderr, "pasillo-urg-emulator: debug: no scan from the source: %s\n",
                   error.empty() ? "wrong size" : error.c_str());
    }
    return false;
  }
  latest_ = std::move(scan);
  latest_ms_ = now_ms(now);
  return true;
}

void UrgEmulator::on_tick(Clock::time_point now) {
  measure(now);
  if (!streaming_) return;
  if (skip_left_ > 0) {
    --skip_left_;
    return;
  }
  skip_left_ = stream_.skip;
  if (options_.realtime_wire && queued() > 0) {
    scan_waiting_ = true;  // sent as soon as the wire is free
    return;
  }
  send_stream_scan();
}

void UrgEmulator::send_stream_scan() {
  scan_waiting_ = false;
  scip::Command echo = stream_;
  if (stream_.scans > 0) {
    if (remaining_ > 0) --remaining_;
    echo.scans = static_cast<uint8_t>(remaining_);
  }
  reply_scan(echo);
  if (stream_.scans > 0 && remaining_ == 0) {
    streaming_ = false;
    stop_laser();
  }
}

void UrgEmulator::enqueue(const uint8_t* data, std::size_t n) {
  if (queued() + n > kMaxQueued) {
    ++stats_.frames_overflowed;
    return;
  }
  if (queued() == 0 && tx_head_ > 0) {
    tx_.clear();
    tx_head_ = 0;
  }
  const Clock::time_point now = Clock::now();
  if (queued() == 0 && next_byte_time_ < now) next_byte_time_ = now;
  const std::size_t before = tx_.size();
  if (chance(line_noise_.load() ? 1.0 : options_.garbage_rate)) {
    const std::size_t count = 1u + static_cast<std::size_t>(rng_() % 16u);
    for (std::size_t i = 0; i < count; ++i) tx_.push_back(static_cast<uint8_t>(rng_() & 0xFFu));
    ++stats_.garbage_inserts;
  }
  const double drop_rate = line_noise_.load() ? 0.01 : options_.drop_rate;
  for (std::size_t i = 0; i < n; ++i) {
    if (chance(drop_rate)) {
      ++stats_.bytes_dropped;
      continue;
    }
    tx_.push_back(data[i]);
  }
  tx_queued_total_ += tx_.size() - before;
}

bool UrgEmulator::flush(Clock::time_point now, std::string* error) {
  for (;;) {
    if (pending_baud_ != 0 && tx_sent_total_ >= pending_baud_mark_) {
      const uint32_t target = pending_baud_;
      pending_baud_ = 0;
      if (!apply_baud(target, error)) return false;
      if (options_.verbose) {
        std::fprintf(stderr, "pasillo-urg-emulator: debug: now at %u baud\n", target);
      }
    }
    if (queued() == 0) {
      if (scan_waiting_ && streaming_) {
        send_stream_scan();
        continue;
      }
      return true;
    }
    std::size_t allowed = queued();
    const uint64_t mark_left = pending_baud_ != 0 ? pending_baud_mark_ - tx_sent_total_ : 0;
    if (pending_baud_ != 0) allowed = std::min<std::size_t>(allowed, mark_left);
    const std::chrono::duration<double> byte_time(10.0 / static_cast<double>(baud_));
    if (options_.realtime_wire) {
      if (now < next_byte_time_) return true;
      const double due = std::chrono::duration<double>(now - next_byte_time_) / byte_time;
      allowed = std::min<std::size_t>(allowed, 1u + static_cast<std::size_t>(due));
    }
    const ssize_t w = ::write(io_fd(), tx_.data() + tx_head_, allowed);
    if (w < 0) {
      if (errno == EAGAIN || errno == EINTR) return true;
      *error = client_path_ + ": write failed: " + std::strerror(errno);
      return false;
    }
    tx_head_ += static_cast<std::size_t>(w);
    tx_sent_total_ += static_cast<uint64_t>(w);
    log_sent_frames();
    if (options_.realtime_wire) {
      next_byte_time_ +=
          std::chrono::duration_cast<Clock::duration>(byte_time * static_cast<double>(w));
    }
    if (static_cast<std::size_t>(w) < allowed) return true;
    if (options_.realtime_wire && pending_baud_ == 0) return true;
  }
}

void UrgEmulator::log_sent_frames() {
  if (frame_ends_.empty() || tx_sent_total_ < frame_ends_.front().end_mark) return;
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  const long long ns = static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
  while (!frame_ends_.empty() && tx_sent_total_ >= frame_ends_.front().end_mark) {
    std::fprintf(timing_log_, "%u %lld\n", frame_ends_.front().sensor_ms, ns);
    frame_ends_.pop_front();
  }
}

}  // namespace urg
}  // namespace pasillo
