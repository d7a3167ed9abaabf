// The virtual URG-04LX: core::scip::Responder answers the commands and streams
// the scans; this file adds the device, wire pacing, fault injection and the
// timing log over one poll loop.
#include "components/urg_emulator/urg_emulator.hpp"

#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

namespace pasillo {
namespace urg {
namespace {

namespace scip = core::scip;

constexpr std::size_t kMaxQueued = 256u * 1024u;  // output kept while nobody reads [bytes]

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

scip::ResponderConfig responder_config(const UrgEmulatorOptions& options) {
  scip::ResponderConfig c;
  c.power_on_baud = options.baud;
  c.scan_period_ms = static_cast<uint32_t>(options.scan_period_ms < 1 ? 1 : options.scan_period_ms);
  c.first_step = static_cast<uint16_t>(kFirstStep);
  c.last_step = static_cast<uint16_t>(kLastStep);
  c.firmware = "3.3.00(pasillo urg emulator)";
  return c;
}

}  // namespace

UrgEmulator::UrgEmulator(UrgEmulatorOptions options, std::unique_ptr<ScanSource> source)
    : options_(std::move(options)),
      source_(std::move(source)),
      baud_(options_.baud),
      rng_(options_.seed),
      start_(Clock::now()),
      responder_(new scip::Responder(responder_config(options_), *this, *this)) {}

UrgEmulator::~UrgEmulator() {
  if (timing_log_ != nullptr) std::fclose(timing_log_);
}

UrgEmulatorStats UrgEmulator::stats() const {
  UrgEmulatorStats s = stats_;
  s.commands = responder_->stats().commands;
  s.lines_too_long = responder_->stats().lines_too_long;
  return s;
}

bool UrgEmulator::open(std::string* error) {
  if (!serial::is_supported_baud(options_.baud) || !responder_->config().validate().is_ok()) {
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
  return static_cast<uint32_t>(static_cast<uint64_t>(ms));  // the responder keeps 24 bits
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
    responder_->poll(now_ms(now));
    if (!flush(now, &error)) {
      std::fprintf(stderr, "pasillo-urg-emulator: error: %s\n", error.c_str());
      close_device();
      return 1;
    }

    Clock::time_point wake = now + std::chrono::seconds(1);
    const uint32_t responder_wait = responder_->wait_ms(now_ms(now));
    if (responder_wait < 1000u) {
      // to the start of the millisecond the responder is due in
      wake = std::min(wake, start_ + std::chrono::milliseconds(static_cast<int64_t>(now_ms(now)) +
                                                               responder_wait));
    }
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
        responder_->receive(buf, static_cast<std::size_t>(got), now_ms(Clock::now()));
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

void UrgEmulator::write(const uint8_t* reply, std::size_t n, const scip::ReplyInfo& info) {
  if (options_.verbose && info.to_command) {
    const uint8_t* lf = std::find(reply, reply + n, static_cast<uint8_t>('\n'));
    const std::string echo(reinterpret_cast<const char*>(reply),
                           static_cast<std::size_t>(lf - reply));
    std::fprintf(stderr, "pasillo-urg-emulator: debug: command '%s' -> %c%c\n",
                 printable(echo).c_str(), info.status[0], info.status[1]);
  }
  std::vector<uint8_t> bytes(reply, reply + n);
  if (info.scan) {
    ++stats_.scans_sent;
    if (chance(line_noise_.load() ? 0.5 : options_.corrupt_rate)) corrupt_one_checksum(&bytes);
  }
  const uint64_t overflowed = stats_.frames_overflowed;
  enqueue(bytes.data(), bytes.size());
  if (info.scan && timing_log_ != nullptr && stats_.frames_overflowed == overflowed) {
    frame_ends_.push_back(FrameEnd{tx_queued_total_, info.sensor_ms});
  }
}

void UrgEmulator::set_baud(uint32_t baud) {
  // The device follows once the bytes queued so far (the SS or RS reply) have left.
  pending_baud_ = baud;
  pending_baud_mark_ = tx_queued_total_;
}

bool UrgEmulator::busy() const {
  return options_.realtime_wire && queued() > 0;
}

bool UrgEmulator::next_scan(uint32_t* raw, std::size_t count) {
  std::vector<uint32_t> scan;
  std::string error;
  if (!source_->next_scan(&scan, &error) || scan.size() != count) {
    if (options_.verbose) {
      std::fprintf(stderr, "pasillo-urg-emulator: debug: no scan from the source: %s\n",
                   error.empty() ? "wrong size" : error.c_str());
    }
    return false;
  }
  std::copy(scan.begin(), scan.end(), raw);
  return true;
}

void UrgEmulator::corrupt_one_checksum(std::vector<uint8_t>* reply) {
  // Lines: echo, status, timestamp, data..., empty. Spoil one data line's checksum.
  std::vector<uint8_t>& buf = *reply;
  std::vector<std::size_t> line_ends;
  for (std::size_t i = 0; i < buf.size(); ++i) {
    if (buf[i] == '\n') line_ends.push_back(i);
  }
  if (line_ends.size() < 5) return;
  const std::size_t data_lines = line_ends.size() - 4;
  const std::size_t k = 3 + static_cast<std::size_t>(rng_() % data_lines);
  uint8_t& sum = buf[line_ends[k] - 1];
  const uint32_t shift = 1u + static_cast<uint32_t>(rng_() % 63u);
  sum = static_cast<uint8_t>(0x30u + ((static_cast<uint32_t>(sum) - 0x30u + shift) & 0x3Fu));
  ++stats_.frames_corrupted;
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
    if (queued() == 0) return true;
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
