// One non-blocking SCIP 2.0 session for every host of the URG-04LX driver
// (the laser process, the firmware): bytes in (receive), bytes and baud-rate
// changes out through a SessionPort (poll), the caller's millisecond clock,
// scans to a ScanSink. No heap, no blocking, fixed capacities.
//
// Init (LaserAction kInit): baud detection -- QT at each rate of the probe
// sequence (baud, power_on_baud, the other URG rates), `attempts` rounds; a
// QT reply (also in SCIP 1.1 form) stops a running stream and shows the rate
// -- then SCIP2.0 (1.1 sensors switch), SS<baud> when the rate found is not
// the operating one (the port follows after the reply), VV (identity) and PP
// (angle model). Start: MS/MD with the 00 reply check. Stop: QT. Every
// command is re-sent after reply_timeout_ms, `attempts` times. While
// sending, no scan for scan_timeout_ms or max_consecutive_errors rejected
// frames in a row end the session (state uninitialised, failure() says why).
#ifndef PASILLO_CORE_SCIP_SESSION_HPP
#define PASILLO_CORE_SCIP_SESSION_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/link/messages.hpp"
#include "core/scip/angle_model.hpp"
#include "core/scip/command.hpp"
#include "core/scip/parser.hpp"
#include "core/scip/session_config.hpp"
#include "core/scip/status_code.hpp"

namespace pasillo {
namespace core {
namespace scip {

/// Wait after an SS reply before talking at the new rate [ms].
constexpr uint32_t kBaudSettleMs = 30u;
/// Characters kept of each identity value [chars].
constexpr size_t kMaxIdentityText = 47u;

/// The byte line to the sensor, as the session drives it.
class SessionPort {
 public:
  /// Queues up to `n` bytes; returns how many were taken [bytes].
  virtual size_t write(const uint8_t* data, size_t n) = 0;
  /// Switches the line to `baud` after the queued bytes have left [bit/s]; false when the port
  /// cannot (the session goes on at the rate the port has).
  virtual bool set_baud(uint32_t baud) = 0;

 protected:
  ~SessionPort() {}
};

/// One scan, valid during ScanSink::on_scan.
struct ScanDelivery {
  const uint32_t* raw;           ///< values as sent: < 20 error codes, else [mm]
  size_t count;                  ///< readings in raw [readings]
  const ScanGeometry* geometry;  ///< angles, ranges and timing of the configured command
  uint32_t sensor_ms;            ///< sensor timestamp, 24 bits, wraps [ms]
  uint32_t received_ms;          ///< caller's clock when the last byte was fed [ms]
};

/// Receives decoded scans.
class ScanSink {
 public:
  /// One good scan of the stream the session started.
  virtual void on_scan(const ScanDelivery& scan) = 0;

 protected:
  ~ScanSink() {}
};

/// The sensor's VV reply, NUL-terminated values (cut to kMaxIdentityText).
struct Identity {
  char vendor[kMaxIdentityText + 1];    ///< VEND
  char product[kMaxIdentityText + 1];   ///< PROD
  char firmware[kMaxIdentityText + 1];  ///< FIRM
  char serial[kMaxIdentityText + 1];    ///< SERI
};

/// Where the session is.
enum class SessionPhase : uint8_t {
  kIdle = 0,   ///< uninitialised: never initialised, or failed
  kProbe,      ///< init: QT sent at the probe rate
  kScip20,     ///< init: SCIP2.0 sent
  kSs,         ///< init: SS<baud> sent
  kSettle,     ///< init: the sensor switches its rate
  kVv,         ///< init: VV sent
  kPp,         ///< init: PP sent
  kReady,      ///< stopped
  kStart,      ///< start: MS/MD sent
  kStreaming,  ///< sending
  kStop,       ///< stop: QT sent
};

/// Why the session failed (kNone while it has not).
enum class SessionFault : uint8_t {
  kNone = 0,
  kNoSensor,        ///< no QT reply at any rate of the probe sequence
  kNoReply,         ///< no reply to `command` after all attempts
  kBadReply,        ///< `command` answered `status`
  kBadAngleModel,   ///< the PP reply lacks a valid angle model for the configured steps
  kBadCommand,      ///< the configured command cannot be built, or exceeds the range storage
  kScanTimeout,     ///< no scan for scan_timeout_ms while sending
  kRejectedFrames,  ///< max_consecutive_errors frames in a row rejected while sending
};

/// Stable lower-case name of a fault, for logs.
const char* session_fault_name(SessionFault fault);
/// Stable lower-case name of a phase, for logs.
const char* session_phase_name(SessionPhase phase);

/// The last failure.
struct SessionFailure {
  SessionFault fault;   ///< what went wrong
  CommandId command;    ///< kNoReply, kBadReply: the command
  StatusCode status;    ///< kBadReply: the status (kUnknown for a reply in another form)
  uint8_t raw[2];       ///< kBadReply: the two status characters
  RejectReason reject;  ///< kRejectedFrames: the last rejection's reason
};

/// Counters since construction [events].
struct SessionStats {
  uint32_t scans;               ///< scans passed to the sink
  uint32_t frames_rejected;     ///< frames the parser rejected while sending
  uint32_t frames_mismatched;   ///< good scan frames not of the started command (steps, count)
  uint32_t consecutive_errors;  ///< rejected or mismatched frames since the last good scan
  uint32_t commands_sent;       ///< command lines queued (retries included)
  uint32_t retries;             ///< of which re-sends after a reply timeout
  uint32_t timeouts;            ///< give-ups: no reply after all attempts, no sensor, no scan
  uint32_t baud_switches;       ///< SS replies that moved the sensor to the operating rate
  uint32_t bad_replies;         ///< replies with an unexpected status or content
  uint32_t failures;            ///< falls back to uninitialised
};

/// The session state machine.
class Session {
 public:
  /// A session with `config` (valid); scan values go to `ranges` of `capacity` readings, VV
  /// values to `identity` (optional).
  Session(const SessionConfig& config, uint32_t* ranges, size_t capacity,
          Identity* identity = nullptr);

  /// kInit (always: restarts the bring-up), kStart (when stopped; sending: nothing to do),
  /// kStop (when sending or starting; stopped: nothing to do); false when not allowed now.
  bool command(link::LaserAction action, uint32_t now_ms);
  /// Feeds received bytes; good scans of the stream go to `sink`.
  void receive(const uint8_t* bytes, size_t n, uint32_t now_ms, ScanSink& sink);
  /// Timeouts and retries; applies a pending rate change, then writes pending bytes.
  void poll(uint32_t now_ms, SessionPort& port);
  /// Milliseconds until poll() has something to do (0: now; 0xFFFFFFFF: nothing pending) [ms].
  uint32_t wait_ms(uint32_t now_ms) const;

  /// The thesis's state: uninitialised, stopped or sending.
  link::LaserStateCode state() const;
  SessionPhase phase() const { return phase_; }
  /// True while an init is in progress (commands wait for it to end).
  bool initialising() const {
    return phase_ >= SessionPhase::kProbe && phase_ <= SessionPhase::kPp;
  }
  /// True while a reply is awaited (init, start, stop).
  bool busy() const;
  /// The rate the port was last asked for (0 before the first init) [bit/s].
  uint32_t baud() const { return baud_; }
  /// The angle model read from PP (kUrg04lxModel until then).
  const AngleModel& angle_model() const { return model_; }
  /// Geometry of the configured scan under angle_model().
  const ScanGeometry& geometry() const { return geometry_; }
  const SessionStats& stats() const { return stats_; }
  const SessionFailure& failure() const { return failure_; }
  /// The parser's counters (every phase) and last rejection.
  const ParserStats& parser_stats() const { return parser_.stats(); }
  const Rejection& last_rejection() const { return parser_.rejection(); }
  const SessionConfig& config() const { return config_; }

 private:
  uint32_t probe_rate(size_t index) const;
  size_t probe_rate_count() const;
  void send(CommandId id, SessionPhase phase, uint8_t attempt, uint32_t now_ms);
  void after_probe(uint32_t now_ms);
  void start_probe(size_t index, uint32_t now_ms);
  void fail(SessionFault fault, CommandId command);
  void bad_reply(const Frame& frame);
  void on_frame(const Frame& frame, uint32_t now_ms, ScanSink& sink);
  void on_rejected(const Rejection& rejection, uint32_t now_ms);
  CommandId stream_command() const;
  void on_scan_frame(const Frame& frame, uint32_t now_ms, ScanSink& sink);
  void on_stream_error();
  void on_timeout(uint32_t now_ms);
  void keep_identity(const Frame& frame);

  SessionConfig config_;
  Identity* identity_;
  size_t capacity_;
  ScipParser parser_;
  AngleModel model_;
  ScanGeometry geometry_;
  SessionPhase phase_;
  CommandId awaited_;      // the command whose reply is awaited
  uint8_t attempt_;        // sends of the awaited command so far
  uint8_t probe_round_;    // rounds of the probe sequence so far
  uint8_t probe_index_;    // rate of the probe sequence in use
  uint32_t sent_ms_;       // when the awaited command was queued [ms]
  uint32_t last_scan_ms_;  // last good scan (or the start) [ms]
  uint32_t baud_;          // rate asked of the port [bit/s]
  uint32_t pending_baud_;  // rate to set before the next bytes (0 = none) [bit/s]
  uint8_t tx_[kMaxCommandLength + 1u];
  uint8_t tx_length_;
  uint8_t tx_sent_;
  SessionStats stats_;
  SessionFailure failure_;
};

}  // namespace scip
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_SCIP_SESSION_HPP
