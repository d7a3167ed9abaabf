// Standalone mode's URG-04LX driver on the F28335's own SCI port: a
// non-blocking SCIP 2.0 session (QT, SCIP2.0, PP on init; MS streaming on
// start; QT on stop) with reply timeouts and retries, feeding scans to a sink.
#ifndef PASILLO_FIRMWARE_APP_LASER_DRIVER_HPP
#define PASILLO_FIRMWARE_APP_LASER_DRIVER_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/status.hpp"
#include "core/link/messages.hpp"
#include "core/scip/angle_model.hpp"
#include "core/scip/command.hpp"
#include "core/scip/parser.hpp"
#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace firmware {

/// Largest scan the firmware holds: URG-04LX steps 44..725 [readings].
constexpr size_t kMaxReadings = 682u;

/// Laser session parameters (standalone mode).
struct LaserConfig {
  uint16_t start_step = 44u;         ///< MS first step [step], 0..768
  uint16_t end_step = 725u;          ///< MS last step [step], start..768, <= kMaxReadings steps
  uint32_t reply_timeout_ms = 400u;  ///< [ms] wait for a command reply, [10, 10000]
  uint8_t attempts = 3u;             ///< sends of a command before giving up, [1, 10]
  uint32_t scan_timeout_ms = 1000u;  ///< [ms] no scan while streaming: session lost, [100, 60000]
  bool autostart = false;            ///< standalone: init and start at boot without a command
  uint32_t baud = 115200u;           ///< [bit/s] operating rate of the laser SCI
  /// [bit/s] the URG-04LX's rate after power-on: when QT gets no reply at `baud`, init
  /// retries at this rate and switches the sensor with SS (0 = never switch).
  uint32_t power_on_baud = 19200u;

  /// Ok, or the offending field and why.
  core::ConfigCheck validate() const;
};

/// Receives each decoded scan (valid during the call).
class ScanSink {
 public:
  /// raw: values as sent (< 20 error codes, else mm); sensor_ms: 24-bit timestamp [ms].
  virtual void on_scan(const uint32_t* raw, size_t count, const core::scip::ScanGeometry& geometry,
                       uint32_t sensor_ms, uint32_t now_ms) = 0;

 protected:
  ~ScanSink() {}
};

/// Counters since boot.
struct LaserStats {
  uint32_t scans;            ///< scan frames passed to the sink
  uint32_t frames_rejected;  ///< frames the SCIP parser rejected
  uint32_t commands_sent;    ///< command lines written (with retries)
  uint32_t timeouts;         ///< replies that never came (after all attempts) or scan timeouts
  uint32_t baud_switches;    ///< SS commands that moved the sensor to the operating rate
  uint32_t bad_replies;      ///< replies with an unexpected status
};

/// The session state machine.
class LaserDriver {
 public:
  explicit LaserDriver(const LaserConfig& config);

  /// Asks for kInit (QT, SCIP2.0, PP), kStart (MS) or kStop (QT); false if the
  /// action is not allowed in the current state (e.g. start before init).
  bool command(core::link::LaserAction action, uint32_t now_ms);
  /// Feeds received bytes; scans go to sink.
  void receive(const uint8_t* bytes, size_t n, uint32_t now_ms, ScanSink& sink);
  /// Timeouts and retries; writes pending command bytes into the port.
  void poll(uint32_t now_ms, hal::SciPort& port);

  /// The thesis's state: uninitialised, stopped or sending.
  core::link::LaserStateCode state() const;
  /// True while an init (QT, SCIP2.0, PP) is in progress.
  bool initialising() const {
    return phase_ == Phase::kAwaitQt || phase_ == Phase::kAwaitQtSlow ||
           phase_ == Phase::kAwaitSs || phase_ == Phase::kAwaitScip || phase_ == Phase::kAwaitPp;
  }
  /// The angle model read from PP (kUrg04lxModel until then).
  const core::scip::AngleModel& angle_model() const { return model_; }
  /// Counters.
  const LaserStats& stats() const { return stats_; }

 private:
  enum class Phase : uint8_t {
    kIdle,         // uninitialised
    kAwaitQt,      // init: QT sent at the operating rate
    kAwaitQtSlow,  // init: QT sent at the power-on rate
    kAwaitSs,      // init: SS<baud> sent at the power-on rate
    kAwaitScip,    // init: SCIP2.0 sent
    kAwaitPp,      // init: PP sent
    kReady,        // stopped
    kAwaitMs,      // start: MS sent
    kStreaming,    // sending
    kAwaitStop,    // stop: QT sent
  };
  void send_for(Phase phase, uint32_t now_ms);
  void on_frame(const core::scip::Frame& frame, uint32_t now_ms, ScanSink& sink);
  void fail(uint32_t now_ms);

  LaserConfig config_;
  uint32_t ranges_[kMaxReadings];
  core::scip::ScipParser parser_;
  core::scip::AngleModel model_;
  core::scip::ScanGeometry geometry_;
  Phase phase_;
  uint8_t attempt_;
  uint32_t sent_ms_;
  uint32_t last_scan_ms_;
  uint32_t rejected_seen_;
  uint8_t tx_[core::scip::kMaxCommandLength + 1u];
  size_t tx_length_;
  size_t tx_sent_;
  uint32_t pending_baud_;  // rate to set on the port before the next bytes (0 = none)
  LaserStats stats_;
};

}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_APP_LASER_DRIVER_HPP
