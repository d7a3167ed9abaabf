// The laser process' SCIP session: core::scip::Session (the one state machine
// of the protocol, shared with the firmware) driven over a ByteLink with the
// host's clock, blocking until each step ends. This layer adds only the
// host's parts: termios rates (ByteLink::set_baud), reads with timeouts,
// error texts, REP-117 ranges and host-time stamps (the sensor clock's
// offset, a lower envelope). No DDS here: the laser node publishes.
#ifndef PASILLO_COMPONENTS_LASER_SCIP_SESSION_HPP
#define PASILLO_COMPONENTS_LASER_SCIP_SESSION_HPP

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "components/laser/byte_link.hpp"
#include "core/scip/angle_model.hpp"
#include "core/scip/session.hpp"
#include "core/scip/timestamp.hpp"

namespace pasillo {
namespace laser {

/// One decoded scan, valid during the callback.
struct ScanSample {
  uint64_t sensor_time_ms;            ///< unwrapped sensor timestamp [ms]
  double stamp_s;                     ///< scan start mapped to host time [s]
  core::scip::ScanGeometry geometry;  ///< angles, ranges, timing
  const uint32_t* raw;                ///< values as sent (< 20 are codes) [mm]
  const float* range_m;               ///< REP-117 ranges (+inf no return, NaN error) [m]
  std::size_t count;                  ///< readings
};

/// Counters since construction.
struct SessionStats {
  uint64_t frames_good = 0;         ///< scans decoded [frames]
  uint64_t frames_rejected = 0;     ///< frames rejected while streaming (parser or shape) [frames]
  uint32_t consecutive_errors = 0;  ///< rejections since the last good scan [frames]
  uint32_t baud = 0;                ///< rate in use after connect() [bit/s]
};

/// A SCIP 2.0 conversation over one link.
class ScipSession : private core::scip::SessionPort, private core::scip::ScanSink {
 public:
  /// Host clock for stamps [s]; defaults to the system clock.
  using Clock = std::function<double()>;

  ScipSession(ByteLink& link, const core::scip::SessionConfig& config, Clock clock = Clock());

  /// Runs the session's init (baud detection with QT, SCIP2.0, SS, VV, PP). False with a
  /// one-line *error when the config is invalid, no rate answers or a reply is wrong.
  bool connect(std::string* error);
  /// Sends MS/MD for continuous scans and checks the 00 reply.
  bool start_streaming(std::string* error);
  /// Sends QT and waits for its reply (scans still in flight are dropped).
  bool stop_streaming(std::string* error);
  /// Reads for up to `timeout_ms` [ms], calling `on_scan` per good scan. False when the
  /// link is lost, no scan came within scan_timeout_ms, or max_consecutive_errors frames in
  /// a row were rejected: reconnect then.
  bool poll(int timeout_ms, const std::function<void(const ScanSample&)>& on_scan,
            std::string* error);

  /// The angle model read from PP.
  const core::scip::AngleModel& angle_model() const { return session_.angle_model(); }
  /// The VV identity (vendor, product, firmware, serial).
  const core::scip::Identity& identity() const { return identity_; }
  /// True between start_streaming() and stop_streaming() or an error.
  bool streaming() const { return session_.phase() == core::scip::SessionPhase::kStreaming; }
  SessionStats stats() const;
  /// The last rejection, for logs.
  const core::scip::Rejection& last_rejection() const { return session_.last_rejection(); }
  /// The core session (state, counters, failure).
  const core::scip::Session& core() const { return session_; }

 private:
  size_t write(const uint8_t* data, size_t n) override;
  bool set_baud(uint32_t baud) override;
  void on_scan(const core::scip::ScanDelivery& scan) override;
  uint32_t now_ms() const;
  // Polls and reads until `done` holds or the link fails.
  bool drive(const std::function<bool()>& done, std::string* error);
  bool link_ok(std::string* error);
  std::string failure_text() const;

  ByteLink& link_;
  core::scip::SessionConfig config_;
  Clock clock_;
  std::chrono::steady_clock::time_point epoch_;
  std::vector<uint32_t> storage_;
  std::vector<float> metres_;
  core::scip::Identity identity_;
  core::scip::Session session_;
  core::scip::TimestampUnwrapper unwrapper_;
  const std::function<void(const ScanSample&)>* on_scan_ = nullptr;
  std::string link_error_;
  bool has_offset_ = false;
  double offset_s_ = 0.0;  // host time minus sensor time, lower envelope [s]
  std::vector<uint8_t> read_buffer_ = std::vector<uint8_t>(4096);
};

}  // namespace laser
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_LASER_SCIP_SESSION_HPP
