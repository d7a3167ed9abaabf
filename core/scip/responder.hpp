// The sensor end of SCIP 2.0: one non-blocking URG-04LX for every host that
// plays the sensor (the emulator process, the simulator, the firmware's tests
// and task-cost tool). Command bytes in (receive), whole replies and rate
// changes out through a ResponderPort, the caller's millisecond clock, scans
// from a caller-supplied ResponderScanSource. No heap, fixed buffers.
//
// Answers: QT (stream and laser off), RS (also back to the power-on rate),
// SCIP2.0 (0E: already SCIP 2.0), VV, PP and II (KEY:value;S lines), BM
// (laser on; 02 when already on), SS (00 and the port follows after the
// reply; 03 same rate, 04 38400, 02 a rate the URG-04LX lacks), MS/MD
// (00, then one 99 reply per revolution: echo with the scans left, 24-bit
// timestamp, checksummed data lines; a counted stream ends with the laser
// off), GS/GD (one scan of the latest revolution; 10 with the laser off),
// end step > 768 04, end < start 05, and every malformed command the status
// core::scip::parse_command_detailed names, echoed as received.
#ifndef PASILLO_CORE_SCIP_RESPONDER_HPP
#define PASILLO_CORE_SCIP_RESPONDER_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/status.hpp"
#include "core/scip/command.hpp"

namespace pasillo {
namespace core {
namespace scip {

/// Last step a scan command may ask for on the URG-04LX (steps 0..768) [step].
constexpr uint16_t kUrg04lxMaxStep = 768u;
/// Longest received line handled; longer lines are ignored and counted [bytes].
constexpr size_t kResponderMaxLine = 64u;
/// Largest reply: an MD scan of steps 0..768, cluster 1, with the longest echo [bytes].
constexpr size_t kResponderMaxReply = 2560u;

/// True for the rates SS accepts on a URG-04LX: 19200, 57600, 115200, 250000, 500000, 750000
/// [bit/s].
bool urg04lx_supports_baud(uint32_t baud);

/// What a reply written to the port is.
struct ReplyInfo {
  bool to_command;     ///< the answer to a command line (false: a streamed scan)
  bool scan;           ///< carries scan data (MS/MD 99 or GS/GD 00 with data)
  uint8_t status[2];   ///< the two status characters
  uint32_t sensor_ms;  ///< scan: its 24-bit timestamp [ms]
};

/// The byte line to the host, as the responder drives it.
class ResponderPort {
 public:
  /// Takes one whole reply of `n` bytes.
  virtual void write(const uint8_t* reply, size_t n, const ReplyInfo& info) = 0;
  /// Switches the line to `baud` after the bytes written so far have left [bit/s].
  virtual void set_baud(uint32_t baud) = 0;
  /// True while earlier bytes are still on their way (a paced wire): a streamed scan then
  /// waits, and the newest revolution is sent when the line is free.
  virtual bool busy() const { return false; }

 protected:
  ~ResponderPort() {}
};

/// Where the emulated sensor's readings come from.
class ResponderScanSource {
 public:
  /// Fills raw[0..count) with one revolution's values for steps first_step..last_step of the
  /// ResponderConfig (0 = no return, 1..19 = error code, else [mm]); false when there is
  /// none (the previous revolution's values stay).
  virtual bool next_scan(uint32_t* raw, size_t count) = 0;

 protected:
  ~ResponderScanSource() {}
};

/// How the emulated sensor behaves.
struct ResponderConfig {
  uint32_t power_on_baud = 19200u;  ///< rate at construction and after RS, a URG rate [bit/s]
  /// Time between revolutions while the laser is on, 1..10000; 0 = only when the caller
  /// calls revolve() [ms].
  uint32_t scan_period_ms = 100u;
  uint16_t first_step = 44u;        ///< first step the source measures (PP AMIN) [step]
  uint16_t last_step = 725u;        ///< last step the source measures (PP AMAX), up to 768 [step]
  const char* firmware = "3.3.00";  ///< FIRM of the VV reply (NUL-terminated, <= 40 chars)
  const char* serial = "H0000000";  ///< SERI of the VV reply (NUL-terminated, <= 40 chars)

  /// Ok, or the offending field and why.
  ConfigCheck validate() const;
  /// Readings the source supplies per revolution [readings].
  size_t readings() const {
    return last_step < first_step ? 0u : static_cast<size_t>(last_step - first_step) + 1u;
  }
};

/// Counters since construction [events].
struct ResponderStats {
  uint32_t commands;        ///< command lines answered
  uint32_t bad_commands;    ///< of which answered with an error status (malformed or range)
  uint32_t lines_too_long;  ///< lines over kResponderMaxLine bytes, ignored
  uint32_t revolutions;     ///< revolutions measured
  uint32_t scans_sent;      ///< scan replies written (MS/MD/GS/GD)
  uint32_t source_misses;   ///< revolutions the source had no scan for
};

/// The emulated URG-04LX.
class Responder {
 public:
  /// A sensor with `config` (valid, see validate()) at its power-on rate, laser off, scans
  /// from `source`, replies to `port`.
  Responder(const ResponderConfig& config, ResponderScanSource& source, ResponderPort& port);

  /// Bytes the host wrote; every LF- or CR-terminated line is answered at once.
  void receive(const uint8_t* data, size_t n, uint32_t now_ms);
  /// Revolutions due by now_ms (scan_period_ms > 0) and a streamed scan waiting for the line.
  void poll(uint32_t now_ms);
  /// One revolution now, stamped stamp_ms (its low 24 bits): the source is read and a running
  /// stream sends it; false (nothing measured) with the laser off.
  bool revolve(uint32_t stamp_ms);
  /// Milliseconds until poll() has something to do (0xFFFFFFFF: nothing pending) [ms].
  uint32_t wait_ms(uint32_t now_ms) const;

  /// The rate the sensor talks at once the bytes written so far have left [bit/s].
  uint32_t baud() const { return baud_; }
  bool laser_on() const { return laser_on_; }
  /// True while an MS/MD stream runs.
  bool streaming() const { return streaming_; }
  /// The running (or last) stream's command.
  const Command& stream() const { return stream_; }
  const ResponderStats& stats() const { return stats_; }
  const ResponderConfig& config() const { return config_; }

 private:
  void on_line(const uint8_t* line, size_t n, uint32_t now_ms);
  void on_scan_command(const Command& c, uint32_t now_ms);
  void reply_status(const Command& echo, uint8_t s0, uint8_t s1);
  void reply_raw_status(const uint8_t* line, size_t n, uint8_t s0, uint8_t s1);
  void reply_params(const Command& echo, const char* const* lines, size_t count);
  void reply_identity(const Command& echo);
  void reply_state(const Command& echo, uint32_t now_ms);
  void reply_scan(const Command& echo, bool to_command);
  void send_stream_scan();
  void start_laser(uint32_t now_ms);
  void stop_laser();
  void change_baud(uint32_t baud);
  void write(size_t n, const ReplyInfo& info);

  ResponderConfig config_;
  ResponderScanSource& source_;
  ResponderPort& port_;
  uint32_t baud_;
  bool laser_on_;
  bool streaming_;
  bool scan_waiting_;
  Command stream_;
  uint32_t remaining_;  // scans left of a counted stream
  uint32_t skip_left_;  // revolutions to skip before the next streamed scan
  uint32_t next_tick_;  // next revolution (scan_period_ms > 0) [ms]
  uint32_t latest_ms_;  // timestamp of the latest revolution [ms]
  uint8_t line_[kResponderMaxLine];
  size_t line_length_;
  bool line_overflow_;
  uint32_t latest_[kUrg04lxMaxStep + 1u];  // the latest revolution, steps first..last
  uint32_t values_[kUrg04lxMaxStep + 1u];  // one reply's values
  uint8_t out_[kResponderMaxReply];
  ResponderStats stats_;
};

}  // namespace scip
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_SCIP_RESPONDER_HPP
