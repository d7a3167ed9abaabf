// The F28335 application (thesis chapter 5): four tasks over three servers,
// with deadline-monotonic priorities (firmware/app/task_set.hpp):
//   Laser reception (prio 4, 10 ms): SCI bytes -> SCIP session -> Data server (raw)
//   XBee            (prio 3, 10 ms): link frames -> set-points / heartbeats /
//                   laser commands; failsafe check; telemetry at 5 Hz, NavSummary per scan
//   Decode          (prio 2, per scan): raw -> metres -> pipeline's median filter -> Data server
//   Navigation      (prio 1, per scan): core::ScanPipeline (axis + method) -> Navigation server ->
//   PWM
// A port runs each *_task() from its own task (SYS/BIOS: after a semaphore
// or a clock tick) or calls step() from one loop (host, simulator). A task
// with nothing to do returns false at once.
#ifndef PASILLO_FIRMWARE_APP_APP_HPP
#define PASILLO_FIRMWARE_APP_APP_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/status.hpp"
#include "core/nav/nd.hpp"
#include "core/nav/scan_pipeline.hpp"
#include "core/scip/session.hpp"
#include "core/scip/timestamp.hpp"
#include "firmware/app/failsafe.hpp"
#include "firmware/app/firmware_config.hpp"
#include "firmware/app/link_endpoint.hpp"
#include "firmware/app/servers.hpp"
#include "firmware/app/task_set.hpp"
#include "firmware/app/yaw_pwm.hpp"
#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace firmware {

/// A snapshot of the app for tests, logs and simulators.
struct AppStatus {
  core::link::FirmwareMode mode;
  core::link::LaserStateCode laser_state;
  uint16_t pulse_us;         ///< pulse being generated [us]
  uint16_t cmpa;             ///< CMPA [ticks]
  uint8_t flags;             ///< kTelemetryFailsafe / kTelemetryBadState
  uint16_t setpoint_age_ms;  ///< [ms]
  uint16_t watchdog_trips;   ///< failsafe entries
  float yaw_rad;             ///< set-point the output follows [rad]
  uint32_t scans_received;   ///< standalone
  uint32_t scans_navigated;  ///< standalone
  uint32_t commands_rejected;
  uint32_t setpoints_ignored;
  uint32_t uptime_ms;  ///< [ms]
};

/// The application. Holds all its memory (about 30 KB with the ND
/// workspace, the only navigation storage of every method): make it a static (or heap object on a
/// host), not a local.
class App final : private core::scip::ScanSink {
 public:
  /// Keeps copies of config and hal; nothing runs before start().
  App(const FirmwareConfig& config, const hal::Hal& hal);

  /// Validates the config and the HAL, programs the ePWM with the neutral
  /// pulse and enters the initial state; on failure the app stays inert.
  core::ConfigCheck start();
  /// True after a successful start().
  bool started() const { return started_; }

  bool laser_task();       ///< prio 4; true if it handled bytes
  bool decode_task();      ///< prio 3; true if it filtered a scan
  bool navigation_task();  ///< prio 2; true if it navigated a scan
  bool xbee_task();        ///< prio 1; true if it handled bytes or sent something
  /// Every task once, in pipeline order (laser, decode, navigation, xbee: a scan's
  /// NavSummary leaves in the same step), for ports without preemption.
  void step();

  /// A snapshot (takes the gate).
  AppStatus status();
  /// Link counters (XBee task's).
  const LinkStats& link_stats() const { return link_.stats(); }
  /// Why the last link message was rejected (valid once link_stats() counts one).
  core::link::MessageReject last_message_reject() const { return link_.last_message_reject(); }
  /// Laser counters (laser task's).
  const core::scip::SessionStats& laser_stats() const { return laser_.stats(); }
  /// The ePWM time base in use.
  const PwmTiming& pwm_timing() const { return timing_; }
  /// Task periods, deadlines and priorities (valid after a successful start()).
  const TaskSet& task_set() const { return tasks_; }
  /// The configuration.
  const FirmwareConfig& config() const { return config_; }
  /// Last on-chip navigation result (standalone; navigation task's storage).
  const core::NavResult& last_navigation() const { return nav_result_; }
  /// dt of the last on-chip navigation step (the pipeline's scan interval) [s].
  float last_navigation_dt_s() const { return pipeline_.last_dt_s(); }

 private:
  void on_scan(const core::scip::ScanDelivery& scan) override;
  void handle_message(const core::link::Message& msg, uint32_t now_ms);
  void apply_companion_action(core::link::LaserAction action);
  void push_action(core::link::LaserAction action);  // caller holds the gate
  void update_output(uint32_t now_ms);               // caller holds the gate
  void send_telemetry(uint32_t now_ms);
  uint32_t uptime_ms(uint32_t now_ms) const { return now_ms - boot_ms_; }

  FirmwareConfig config_;
  hal::Hal hal_;
  bool started_;
  PwmTiming timing_;
  TaskSet tasks_;
  uint32_t boot_ms_;

  // Servers (gate-protected).
  StateServer state_;
  DataServer data_;
  NavigationServer navigation_;
  Failsafe failsafe_;

  // Laser task: the SCIP session and the storage its parser decodes into.
  uint32_t laser_ranges_[kMaxReadings];
  core::scip::Session laser_;
  // Decode task.
  float metres_[kMaxReadings];
  uint32_t decoded_seq_;
  core::scip::TimestampUnwrapper unwrapper_;  // 24-bit sensor ms -> 64-bit
  // Navigation task (the pipeline's filter stage runs in the decode task).
  core::NdWorkspace nd_workspace_;  // every method steers with it (no potential grid)
  core::ScanPipeline pipeline_;
  core::NavResult nav_result_;
  uint32_t navigated_seq_;
  // XBee task.
  LinkEndpoint link_;
  uint32_t last_telemetry_ms_;
  uint32_t sent_summary_seq_;
};

}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_APP_APP_HPP
