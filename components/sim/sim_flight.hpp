// pasillo-sim's flight in real time: the virtual URG-04LX on a pty (scans of
// the world at the vehicle's pose), the firmware app in companion mode (or, with
// standalone, flying on its own: its SCIP session on the emulator's pty, its
// median filter and navigator) with its link UART on a pty and its yaw ePWM flying the vehicle
// (integrated at a fixed step in wall-clock time), judged per scenario, published as rt/sim_state
// (and the world once as rt/sim_world), logged as a trajectory.
#ifndef PASILLO_COMPONENTS_SIM_SIM_FLIGHT_HPP
#define PASILLO_COMPONENTS_SIM_SIM_FLIGHT_HPP

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "components/common/dds/node.hpp"
#include "components/common/diagnostics/counter_window.hpp"
#include "components/common/diagnostics/diagnostics_params.hpp"
#include "components/common/diagnostics/diagnostics_publisher.hpp"
#include "components/common/params/param_server.hpp"
#include "components/common/serial/pseudo_terminal.hpp"
#include "components/common/serial/serial_port.hpp"
#include "components/sim/chaos_control.hpp"
#include "components/sim/chaos_monitor.hpp"
#include "components/sim/external_firmware.hpp"
#include "components/sim/flight_judge.hpp"
#include "components/sim/link_faults.hpp"
#include "components/sim/pilot_model.hpp"
#include "components/sim/shared_pose.hpp"
#include "components/sim/sim_live_params.hpp"
#include "components/sim/sim_scan_source.hpp"
#include "components/urg_emulator/urg_emulator.hpp"
#include "firmware/app/app.hpp"
#include "firmware/port/host/host_hal.hpp"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/SimStatePubSubTypes.h"
#include "pasillo/msg/SimWorldPubSubTypes.h"
#include "sim/pulse_epwm.hpp"
#include "sim/scenario.hpp"
#include "sim/vehicle.hpp"

namespace pasillo {
namespace simproc {

/// A set-up failure naming the option or file (a pty link that cannot be made, an
/// unwritable trajectory file); one line.
class SetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How the flight runs.
struct SimFlightOptions {
  std::string label;            ///< scenario name in messages and logs
  uint64_t seed = 1;            ///< variant seed (world) and noise seed
  std::string laser_link;       ///< symlink to the URG-04LX pty; empty: none
  std::string link;             ///< symlink to the firmware link pty; empty: none
  std::string trajectory_path;  ///< CSV of the flight; empty: none
  double time_limit_s = -1.0;   ///< [s] < 0: the scenario's
  double speed_m_s = -1.0;      ///< [m/s] forward speed, < 0: the scenario's
  /// [s] > 0: hold still (at most this) until the firmware drives with a valid set-point and a
  /// navigator publishes rt/nav_telemetry (the gateway's neutral set-points come before any
  /// navigator command); then the flight clock starts.
  double wait_for_link_s = 0.0;
  double step_s = 0.01;            ///< [s] vehicle integration step (100 Hz)
  double publish_period_s = 0.05;  ///< [s] rt/sim_state and trajectory rows (20 Hz)
  uint32_t link_baud = 115200;     ///< [bit/s] link pty rate (as the gateway's default)
  /// The firmware in standalone mode: it opens the emulated URG-04LX's pty itself (laser
  /// autostart) and navigates on-chip; no host navigator is waited for.
  bool standalone = false;
  /// Issue 16: the debug log of a firmware outside the simulator (the Cortex-M4 image in qemu,
  /// scripts/firmware_qemu.sh --debug-log) whose pulse flies the vehicle; the in-process app
  /// then only serves --link (nobody needs to connect). Empty: the in-process app flies.
  std::string external_firmware_log;
  /// Chaos flights (docs/RELIABILITY.md): the FIFO of the harness's fault lines; empty: none.
  std::string chaos_fifo;
  /// Chaos flights: the monitor's findings written here at the end; empty: none. Either
  /// chaos option puts the link behind the fault injector and its set-point tap.
  std::string chaos_report;
  /// The simulated pilot takes over when the chain stops steering (chaos flights).
  bool pilot = false;
  PilotConfig pilot_config;  ///< its reaction time, braking and hand-back
};

/// What the run measured.
struct FlightReport {
  FlightStatus status;           ///< outcome, time, clearance
  bool interrupted = false;      ///< a signal ended it
  double wait_s = 0.0;           ///< [s] wall time until the first set-point
  double wall_s = 0.0;           ///< [s] wall time of the flight (after the wait)
  double realtime_factor = 0.0;  ///< flight time / wall time [-]
  uint64_t steps = 0;            ///< vehicle steps integrated
  uint64_t late_skips = 0;       ///< times the loop fell > 0.5 s behind and skipped ahead
  uint64_t scans = 0;            ///< scans served by the emulated laser
  uint64_t pwm_writes = 0;       ///< CMPA writes by the firmware
  uint32_t setpoints = 0;        ///< link messages the firmware accepted
  uint16_t watchdog_trips = 0;   ///< firmware failsafe entries
  uint32_t pilot_takeovers = 0;  ///< times the simulated pilot took over
  double pilot_s = 0.0;          ///< [s] run time flown by the pilot
};

/// One flight; open() then run().
class SimFlight {
 public:
  /// firmware: the app's configuration (the mode is options.standalone's). Throws
  /// std::invalid_argument for a bad vehicle or sensor configuration.
  SimFlight(sim::Scenario scenario, const firmware::FirmwareConfig& firmware,
            SimFlightOptions options, dds::NodeOptions node_options,
            std::shared_ptr<spdlog::logger> log);
  ~SimFlight();
  SimFlight(const SimFlight&) = delete;
  SimFlight& operator=(const SimFlight&) = delete;

  /// Link pty, DDS participant (rt/sim_world published), firmware start, then the laser pty
  /// (so its link appearing means everything is up). Throws SetupError or dds::DdsError.
  void open();
  /// Flies until the run is judged finished or stop_fd becomes readable.
  FlightReport run(int stop_fd);

 private:
  void publish_state(bool flying);
  /// The pulse the vehicle flies: the external firmware's, else the in-process app's [us].
  double flown_pulse_us() const;
  /// The failsafe flag of the firmware that flies (external or in-process).
  bool firmware_failsafe() const;
  void write_row();
  void take_navigation();
  void start_emulator();
  void stop_emulator();
  bool chaos() const { return !options_.chaos_fifo.empty() || !options_.chaos_report.empty(); }
  double since_start_s() const;
  void apply_chaos(const ChaosCommand& c, double t_s);
  void lift_chaos(double t_s);
  void write_chaos_report(const FlightReport& report) const;
  void start_param_server();
  void apply_live_params(const SimLiveParams& next);
  void take_live_params();

  sim::Scenario scenario_;
  firmware::FirmwareConfig firmware_config_;
  SimFlightOptions options_;
  dds::NodeOptions node_options_;
  std::shared_ptr<spdlog::logger> log_;
  sim::VehicleConfig vehicle_config_;
  sim::Vehicle vehicle_;
  FlightJudge judge_;
  std::shared_ptr<SharedPose> pose_;

  serial::PseudoTerminal link_pty_;
  std::unique_ptr<firmware::host::FdSciPort> link_sci_;
  std::unique_ptr<FaultyLinkPort> faulty_link_;  // chaos: link_sci_ behind the injector
  serial::SerialPort laser_port_;                // standalone: the firmware's end of the URG pty
  std::unique_ptr<firmware::host::FdSciPort> laser_sci_;
  uint32_t navigated_seen_ = 0;  // standalone: app scans_navigated already judged
  firmware::host::MonotonicClock clock_;
  firmware::host::NoGate gate_;
  std::unique_ptr<sim::PulseEpwm> pwm_;
  std::unique_ptr<firmware::App> app_;
  std::unique_ptr<ExternalFirmwarePulse> external_;  // set: its pulse flies the vehicle
  std::unique_ptr<urg::UrgEmulator> emulator_;
  SimScanSource* scan_source_ = nullptr;  // owned by the emulator
  int emulator_stop_fd_ = -1;
  std::thread emulator_thread_;
  std::atomic<bool> emulator_done_{false};
  std::atomic<int> emulator_code_{0};
  uint64_t scans_before_ = 0;  // scans of emulators stopped by a hang-up

  // Chaos flights.
  std::chrono::steady_clock::time_point chaos_epoch_;
  ChaosControl control_;
  std::unique_ptr<ChaosMonitor> monitor_;
  std::unique_ptr<PilotModel> pilot_;
  bool laser_down_ = false;
  double laser_back_s_ = 0.0;
  double noise_end_s_ = -1.0;
  double link_fault_end_s_ = -1.0;

  // Live parameters ("sim"): a set hands its values to the flight loop, which takes them
  // at the top of its next pass (every 2 ms at most) before the reply goes out. The
  // server is declared before node_, which goes first.
  std::mutex live_mutex_;
  std::condition_variable live_cv_;
  std::optional<SimLiveParams> live_pending_;
  std::unique_ptr<params::ParamServer> params_;

  std::unique_ptr<dds::Node> node_;
  dds::Writer<pasillo::msg::SimStatePubSubType>* state_writer_ = nullptr;
  dds::Writer<pasillo::msg::SimWorldPubSubType>* world_writer_ = nullptr;
  // rt/diagnostics "sim: real-time factor": steps flown, read by the publisher's thread
  // (declared after node_: it goes first).
  std::atomic<uint64_t> steps_flown_{0};
  std::atomic<bool> flying_{false};
  diagnostics::CounterWindow steps_window_{5.0};
  std::unique_ptr<diagnostics::DiagnosticsPublisher> diagnostics_;
  void add_diagnostics();
  pasillo::msg::SimState state_msg_;
  std::mutex nav_mutex_;
  std::atomic<bool> navigator_seen_{false};  // a rt/nav_telemetry sample arrived
  bool blocked_pending_ = false;
  double blocked_yaw_rad_ = 0.0;

  std::FILE* trajectory_ = nullptr;
};

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_SIM_FLIGHT_HPP
