// LaserDiagnostics: pasillo-laser's rt/diagnostics tasks (docs/DIAGNOSTICS.md):
// "laser: scan rate" (against the rate the session's command, line rate and
// the sensor's PP SCAN give, with diagnostics.rate_tolerance), "laser: device"
// (the VV identity, state, open failures), "laser: frames" (rejected frames
// and reconnects in the window) and "laser: clock" (the sensor-to-host offset
// the stamps use). The driver thread reports; the publisher's thread reads.
#ifndef PASILLO_COMPONENTS_LASER_LASER_DIAGNOSTICS_HPP
#define PASILLO_COMPONENTS_LASER_LASER_DIAGNOSTICS_HPP

#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "components/common/dds/node.hpp"
#include "components/common/diagnostics/counter_window.hpp"
#include "components/common/diagnostics/diagnostics_params.hpp"
#include "components/common/diagnostics/diagnostics_publisher.hpp"
#include "components/common/diagnostics/frequency_status.hpp"
#include "core/link/messages.hpp"
#include "core/scip/angle_model.hpp"
#include "core/scip/session.hpp"
#include "core/scip/session_config.hpp"

namespace pasillo {
namespace laser {

/// The driver's counters as the diagnostics read them.
struct LaserHealthCounters {
  uint64_t published;                ///< scans written [scans]
  uint64_t rejected;                 ///< frames rejected [frames]
  uint64_t reconnects;               ///< reconnections [-]
  uint64_t open_failures;            ///< failed opens [-]
  core::link::LaserStateCode state;  ///< session state
};

/// The expected scan rate range of a session [Hz]: min from the arrival period (the
/// line's wire time or the motor, whichever is slower), max from the motor (PP SCAN).
/// "uninitialised", "stopped" or "sending" (logs and statuses).
const char* laser_state_name(core::link::LaserStateCode state);

/// False when the settings give no timing.
bool expected_scan_rate(const core::scip::SessionConfig& session, uint32_t baud,
                        const core::scip::AngleModel& model, double* min_hz, double* max_hz);

class LaserDiagnostics {
 public:
  /// Reads the counters through `counters` (any thread); makes the writer on `node`.
  LaserDiagnostics(dds::Node& node, const std::string& node_name, const std::string& device,
                   const diagnostics::LaserDiagnosticsConfig& config,
                   std::function<LaserHealthCounters()> counters);
  /// Stops the publisher.
  ~LaserDiagnostics();

  /// After a successful INIT: identity, line rate and the expected scan rate.
  void on_connected(const core::scip::Identity& identity, uint32_t baud,
                    const core::scip::SessionConfig& session, const core::scip::AngleModel& model);
  /// One scan published; offset_s: host time minus sensor time in use [s].
  void on_scan(double offset_s);
  /// The last error text (device state).
  void on_error(const std::string& error);
  /// Stops the publisher's thread (before the node goes).
  void stop() { publisher_->stop(); }

 private:
  void rate_task(diagnostics::StatusBuilder& b);
  void device_task(diagnostics::StatusBuilder& b);
  void frames_task(diagnostics::StatusBuilder& b);
  void clock_task(diagnostics::StatusBuilder& b);

  diagnostics::LaserDiagnosticsConfig config_;
  std::string device_;
  std::function<LaserHealthCounters()> counters_;
  diagnostics::FrequencyStatus rate_;
  diagnostics::CounterWindow bad_window_;
  diagnostics::CounterWindow reconnect_window_;
  std::mutex mutex_;
  bool connected_once_ = false;
  core::scip::Identity identity_{};
  uint32_t baud_ = 0;
  double min_hz_ = 0.0;
  double max_hz_ = 0.0;
  bool has_offset_ = false;
  double offset_s_ = 0.0;
  double first_offset_s_ = 0.0;
  double first_offset_at_s_ = 0.0;
  double offset_at_s_ = 0.0;
  std::string error_;
  std::unique_ptr<diagnostics::DiagnosticsPublisher> publisher_;
};

}  // namespace laser
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_LASER_LASER_DIAGNOSTICS_HPP
