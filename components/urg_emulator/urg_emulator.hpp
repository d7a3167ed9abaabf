// A virtual Hokuyo URG-04LX: the one SCIP 2.0 sensor end (core::scip::Responder)
// on a pseudo-terminal (or a given serial device) with scans from a ScanSource,
// plus what the wire adds: baud changes on the device, optional wire-time
// pacing, fault injection and a timing log.
#ifndef PASILLO_COMPONENTS_URG_EMULATOR_URG_EMULATOR_HPP
#define PASILLO_COMPONENTS_URG_EMULATOR_URG_EMULATOR_HPP

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "components/common/serial/pseudo_terminal.hpp"
#include "components/common/serial/serial_port.hpp"
#include "components/urg_emulator/scan_source.hpp"
#include "core/scip/responder.hpp"

namespace pasillo {
namespace urg {

/// Time between scans: SCAN 600 rpm [ms].
constexpr int kScanPeriodMs = 100;
/// Longest scan period --scan-period-ms accepts [ms].
constexpr int kMaxScanPeriodMs = 10000;

/// How the emulator runs.
struct UrgEmulatorOptions {
  std::string device;           ///< serial device to serve; empty: a new pseudo-terminal
  std::string pty_link;         ///< symlink made to the pseudo-terminal; empty: none
  uint32_t baud = 19200;        ///< power-on bit rate, as the real sensor [bit/s]
  bool realtime_wire = false;   ///< pace output at the wire time of the bit rate (10 bits/byte)
  double corrupt_rate = 0.0;    ///< probability per scan reply of one bad data checksum [0..1]
  double garbage_rate = 0.0;    ///< probability per reply of random bytes before it [0..1]
  double drop_rate = 0.0;       ///< probability per byte of it being lost [0..1]
  double hangup_after_s = 0.0;  ///< close the device (device loss) after this time, 0 = never [s]
  uint64_t seed = 1;            ///< seed of the fault injection
  bool verbose = false;         ///< one debug line per client command on stderr
  int scan_period_ms = kScanPeriodMs;  ///< time between scans, 1..kMaxScanPeriodMs [ms]
  /// File that gets one line per scan reply, "sensor_timestamp_ms monotonic_ns", the
  /// CLOCK_MONOTONIC time just after its last byte was written; empty: none.
  std::string timing_log;
};

/// Counters since open() [events].
struct UrgEmulatorStats {
  uint64_t commands = 0;           ///< command lines received
  uint64_t scans_sent = 0;         ///< scan replies queued (MS/MD/GS/GD)
  uint64_t frames_corrupted = 0;   ///< scan replies with a checksum spoiled on purpose
  uint64_t garbage_inserts = 0;    ///< runs of random bytes inserted
  uint64_t bytes_dropped = 0;      ///< bytes dropped on purpose
  uint64_t frames_overflowed = 0;  ///< replies lost because nobody read the device
  uint64_t lines_too_long = 0;     ///< received lines over 256 bytes, ignored
};

/// The emulated sensor; run() serves it until told to stop.
class UrgEmulator : private core::scip::ResponderPort, private core::scip::ResponderScanSource {
 public:
  /// An emulator with `options` and scans from `source`.
  UrgEmulator(UrgEmulatorOptions options, std::unique_ptr<ScanSource> source);
  /// Closes the timing log (the device closes with its members).
  ~UrgEmulator();
  UrgEmulator(const UrgEmulator&) = delete;
  UrgEmulator& operator=(const UrgEmulator&) = delete;

  /// Creates the pseudo-terminal (and its link) or opens the device, and the timing log;
  /// one-line *error.
  bool open(std::string* error);
  /// Serves until `stop_fd` becomes readable (0), the hang-up time (0) or an I/O error (1,
  /// after a one-line message on stderr). Closes the device and removes the link on return.
  int run(int stop_fd);

  /// The path a client opens: the link, the pty slave or the device.
  const std::string& client_path() const;
  /// The current bit rate [bit/s].
  uint32_t baud() const { return baud_; }
  /// Counters.
  UrgEmulatorStats stats() const;
  /// A burst of line noise while on (any thread): random bytes before every reply, 1 % of
  /// the bytes lost and a bad checksum in half the scans (the chaos flights' fault).
  void set_line_noise(bool on) { line_noise_.store(on); }

 private:
  using Clock = std::chrono::steady_clock;

  int io_fd() const;
  void close_device();
  bool apply_baud(uint32_t baud, std::string* error);
  uint32_t now_ms(Clock::time_point now) const;

  // core::scip::ResponderPort: the replies go to the wire queue.
  void write(const uint8_t* reply, std::size_t n, const core::scip::ReplyInfo& info) override;
  void set_baud(uint32_t baud) override;
  bool busy() const override;
  // core::scip::ResponderScanSource: one revolution from the ScanSource.
  bool next_scan(uint32_t* raw, std::size_t count) override;

  void corrupt_one_checksum(std::vector<uint8_t>* reply);
  void enqueue(const uint8_t* data, std::size_t n);
  bool flush(Clock::time_point now, std::string* error);
  void log_sent_frames();
  std::size_t queued() const { return tx_.size() - tx_head_; }
  bool chance(double p);

  UrgEmulatorOptions options_;
  std::unique_ptr<ScanSource> source_;
  serial::PseudoTerminal pty_;
  serial::SerialPort port_;
  std::string client_path_;
  uint32_t baud_;
  std::mt19937_64 rng_;
  std::atomic<bool> line_noise_{false};
  Clock::time_point start_;
  UrgEmulatorStats stats_;
  std::unique_ptr<core::scip::Responder> responder_;

  std::vector<uint8_t> tx_;
  std::size_t tx_head_ = 0;
  uint64_t tx_queued_total_ = 0;
  uint64_t tx_sent_total_ = 0;
  uint32_t pending_baud_ = 0;
  uint64_t pending_baud_mark_ = 0;
  Clock::time_point next_byte_time_;

  /// Scan replies not fully written yet: (tx_queued_total_ at their last byte, timestamp [ms]).
  struct FrameEnd {
    uint64_t end_mark;
    uint32_t sensor_ms;
  };
  std::FILE* timing_log_ = nullptr;
  std::deque<FrameEnd> frame_ends_;
};

}  // namespace urg
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_URG_EMULATOR_URG_EMULATOR_HPP
