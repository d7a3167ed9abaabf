// The test side of the link: a fake firmware peer on a serial device (the far
// end of the gateway's pty, or the second radio of pasillo-xbee-emulator).
// A reader thread parses every frame with core::link::FrameParser, keeps the
// decoded messages with their arrival times, and (optionally) answers each
// Heartbeat as the firmware does; send() writes messages as Transmit Requests.
#ifndef PASILLO_TESTS_GATEWAY_FAKE_FIRMWARE_HPP
#define PASILLO_TESTS_GATEWAY_FAKE_FIRMWARE_HPP

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "components/common/serial/serial_port.hpp"
#include "core/link/messages.hpp"
#include "core/link/xbee_api.hpp"
#include "core/link/xbee_frame.hpp"

namespace pasillo {
namespace test {

using Clock = std::chrono::steady_clock;

/// One message the fake firmware received.
struct Received {
  Clock::time_point at;
  uint8_t api_id;    ///< 0x10 (direct UART) or 0x90 (through a radio)
  uint8_t frame_id;  ///< of a 0x10 frame (0 for 0x90)
  core::link::Message message;
};

class FakeFirmware {
 public:
  /// Opens `path` (raw, `baud`); answers heartbeats when `echo_heartbeats`.
  FakeFirmware(const std::string& path, bool echo_heartbeats,
               core::link::ApiMode mode = core::link::ApiMode::kEscaped, uint32_t baud = 115200)
      : echo_(echo_heartbeats), parser_(mode), mode_(mode) {
    std::string error;
    open_ = port_.open(path, baud, &error);
    error_ = error;
    fd_ = port_.fd();
    if (open_) thread_ = std::thread([this] { run(); });
  }
  /// Talks over an open descriptor (a pty master), not owned.
  FakeFirmware(int fd, bool echo_heartbeats,
               core::link::ApiMode mode = core::link::ApiMode::kEscaped)
      : echo_(echo_heartbeats), parser_(mode), mode_(mode), open_(fd >= 0), fd_(fd) {
    if (open_) thread_ = std::thread([this] { run(); });
  }
  ~FakeFirmware() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  FakeFirmware(const FakeFirmware&) = delete;
  FakeFirmware& operator=(const FakeFirmware&) = delete;

  bool is_open() const { return open_; }
  const std::string& error() const { return error_; }

  /// Sends one message as a Transmit Request (frame id 0) to `destination64`.
  bool send(core::link::Message msg, uint64_t destination64 = core::link::kBroadcast64) {
    std::lock_guard<std::mutex> lock(write_mutex_);
    msg.sequence = sequence_++;
    return send_locked(msg, destination64);
  }
  /// Writes raw bytes (for corruption tests).
  bool send_raw(const std::vector<uint8_t>& bytes) {
    std::lock_guard<std::mutex> lock(write_mutex_);
    std::string error;
    return serial::write_all(fd_, bytes.data(), bytes.size(), 500, "fake-firmware", &error);
  }
  /// The encoded frame of a message (to corrupt it).
  std::vector<uint8_t> frame_of(core::link::Message msg, uint64_t destination64) {
    uint8_t rf[core::link::kMaxRfPayload];
    size_t rf_n = 0;
    msg.sequence = sequence_++;
    core::link::encode_message(msg, rf, sizeof(rf), &rf_n);
    return frame_bytes(rf, rf_n, destination64);
  }

  /// Copies of the messages received so far.
  std::vector<Received> received() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_;
  }
  /// Waits until `predicate(received())` holds or `timeout_s` passes [s].
  bool wait(const std::function<bool(const std::vector<Received>&)>& predicate, double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                        [&] { return predicate(received_); });
  }
  /// Frames rejected by this side's parser.
  uint32_t frames_rejected() const { return rejected_.load(); }
  /// Messages that did not decode.
  uint32_t messages_rejected() const { return bad_messages_.load(); }
  /// The device was lost (read error).
  bool lost() const { return lost_.load(); }

 private:
  std::vector<uint8_t> frame_bytes(const uint8_t* rf, size_t rf_n, uint64_t destination64) {
    core::link::TransmitRequest req{};
    req.frame_id = 0;
    req.destination64 = destination64;
    req.destination16 = core::link::kUnknown16;
    req.rf_data = rf;
    req.rf_length = rf_n;
    uint8_t data[core::link::kMaxFrameData];
    size_t data_n = 0;
    core::link::encode_transmit_request(req, data, sizeof(data), &data_n);
    uint8_t out[core::link::kMaxEncodedFrame];
    size_t out_n = 0;
    core::link::encode_frame(data, data_n, mode_, out, sizeof(out), &out_n);
    return std::vector<uint8_t>(out, out + out_n);
  }
  bool send_locked(const core::link::Message& msg, uint64_t destination64) {
    uint8_t rf[core::link::kMaxRfPayload];
    size_t rf_n = 0;
    if (core::link::encode_message(msg, rf, sizeof(rf), &rf_n) != core::Status::kOk) return false;
    const std::vector<uint8_t> bytes = frame_bytes(rf, rf_n, destination64);
    std::string error;
    return serial::write_all(fd_, bytes.data(), bytes.size(), 500, "fake-firmware", &error);
  }
  uint32_t now_ms() const {
    return static_cast<uint32_t>(
        std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start_).count() + 1);
  }
  void run() {
    uint8_t buf[512];
    while (!stop_) {
      std::string error;
      const long n = serial::read_some(fd_, buf, sizeof(buf), 20, "fake-firmware", &error);
      if (n < 0) {
        lost_ = true;
        return;
      }
      const uint32_t now = now_ms();
      for (long i = 0; i < n; ++i) {
        if (!parser_.feed(buf[i], now)) continue;
        on_frame(parser_.data(), parser_.size());
      }
      rejected_ = parser_.stats().total_rejected();
    }
  }
  void on_frame(const uint8_t* frame, size_t size) {
    const uint8_t* rf = nullptr;
    size_t rf_n = 0;
    if (core::link::rf_payload(frame, size, &rf, &rf_n) != core::Status::kOk) return;
    Received r{};
    r.at = Clock::now();
    r.api_id = frame[0];
    r.frame_id = frame[0] == 0x10 && size > 1 ? frame[1] : 0;
    core::link::MessageReject why;
    if (core::link::decode_message(rf, rf_n, &r.message, &why) != core::Status::kOk) {
      ++bad_messages_;
      return;
    }
    if (echo_ && r.message.type == core::link::MessageType::kHeartbeat) {
      core::link::Message reply{};
      reply.type = core::link::MessageType::kHeartbeat;
      reply.heartbeat.sender_ms = now_ms();
      reply.heartbeat.echo_ms = r.message.heartbeat.sender_ms;
      std::lock_guard<std::mutex> lock(write_mutex_);
      reply.sequence = sequence_++;
      send_locked(reply, core::link::kBroadcast64);
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      received_.push_back(r);
    }
    cv_.notify_all();
  }

  bool echo_;
  core::link::FrameParser parser_;
  core::link::ApiMode mode_;
  serial::SerialPort port_;
  bool open_ = false;
  int fd_ = -1;
  std::string error_;
  Clock::time_point start_ = Clock::now();
  std::atomic<bool> stop_{false};
  std::atomic<bool> lost_{false};
  std::atomic<uint32_t> rejected_{0};
  std::atomic<uint32_t> bad_messages_{0};
  std::mutex write_mutex_;
  uint16_t sequence_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<Received> received_;
  std::thread thread_;
};

/// The yaw set-points among `messages`.
inline std::vector<Received> setpoints(const std::vector<Received>& messages) {
  std::vector<Received> out;
  for (const Received& r : messages) {
    if (r.message.type == core::link::MessageType::kYawSetpoint) out.push_back(r);
  }
  return out;
}

}  // namespace test
}  // namespace pasillo

#endif  // PASILLO_TESTS_GATEWAY_FAKE_FIRMWARE_HPP
