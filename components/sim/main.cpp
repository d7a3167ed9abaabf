// pasillo-sim: flies a simulated quadcopter through a scenario in real time,
// serving a virtual URG-04LX and the firmware's link on ptys so that the real
// laser, filter, navigator and gateway processes fly it. Ends by itself when
// the run is judged: exit 0 on success, 1 on failure; 0 after SIGINT/SIGTERM;
// 2 with one line for a bad option, scenario or configuration.
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cmath>
#include <memory>
#include <string>

#include "components/common/cli_checks.hpp"
#include "components/common/config/config.hpp"
#include "components/common/dds/component_main.hpp"
#include "components/common/dds/logging.hpp"
#include "components/common/link_key_file.hpp"
#include "components/sim/sim_flight.hpp"
#include "firmware/port/host/firmware_config_loader.hpp"
#include "sim/scenario.hpp"

namespace {

constexpr const char* kName = "pasillo-sim";

int usage_error(const std::string& message, bool hint) {
  return pasillo::dds::usage_error(kName, message, hint);
}

// The file name without folder and extension, for a scenario without a family name.
std::string label_of(const pasillo::sim::Scenario& scenario, const std::string& path) {
  if (!scenario.family.empty()) return scenario.family;
  std::string name = path.substr(path.find_last_of('/') + 1);
  return name.substr(0, name.find_last_of('.'));
}

}  // namespace

int main(int argc, char** argv) {
  namespace dds = pasillo::dds;
  namespace sim = pasillo::sim;
  namespace simproc = pasillo::simproc;
  namespace firmware = pasillo::firmware;
  namespace core = pasillo::core;
  CLI::App app{
      "Flies a simulated quadcopter in real time: a virtual URG-04LX and the firmware's link "
      "on ptys, rt/sim_state and rt/sim_world, a trajectory CSV.",
      kName};
  std::string scenario_path;
  std::string config_path;
  uint64_t seed = 1;
  simproc::SimFlightOptions options;
  dds::NodeOptions node_options;
  node_options.name = kName;
  app.add_option("--scenario", scenario_path, "scenario file (sim/scenarios/*.yaml)")->required();
  app.add_option("--seed", seed, "variant seed (world) and noise seed (default 1)")
      ->check(pasillo::cli_checks::unsigned_integer());
  app.add_option("--laser-link", options.laser_link, "symlink made to the URG-04LX pty");
  app.add_option("--link", options.link, "symlink made to the firmware's link UART pty");
  app.add_option("--trajectory", options.trajectory_path, "CSV of the flight (20 rows/s)");
  app.add_option("--external-firmware-log", options.external_firmware_log,
                 "fly the pulse of a firmware outside the simulator: the debug log of "
                 "scripts/firmware_qemu.sh (the Cortex-M4 image in qemu); companion mode");
  app.add_option("--config", config_path, "firmware YAML (deploy/config/firmware.yaml)");
  std::string link_key;
  app.add_option("--link-key", link_key,
                 "sign the firmware's link with the per-vehicle key in FILE (64 hex digits, "
                 "chmod 600), as pasillo-firmware-host --link-key; overrides signing.key_file");
  app.add_option("--time-limit-s", options.time_limit_s,
                 "time limit of the flight [s] (0 or none: the scenario's)")
      ->check(pasillo::cli_checks::non_negative());
  app.add_option("--speed-m-s", options.speed_m_s,
                 "forward speed the pilot holds [m/s] (< 0 or none: the scenario's)")
      ->check(CLI::Range(-1.0, 5.0));
  app.add_option("--wait-for-link-s", options.wait_for_link_s,
                 "hold still until the firmware's first valid set-point, at most this [s] "
                 "(0: fly at once)")
      ->check(CLI::Range(0.0, 3600.0));
  std::string navigator_config_path;
  std::string filter_config_path;
  app.add_flag("--standalone", options.standalone,
               "the firmware flies on its own: its SCIP session on the URG pty, its median "
               "filter and navigator (no laser, filter or navigator process)");
  app.add_option("--navigator-config", navigator_config_path,
                 "standalone: the navigator YAML the firmware flies with "
                 "(deploy/config/navigator.yaml, the host's tuned one)");
  app.add_option("--filter-config", filter_config_path,
                 "standalone: the filter YAML (deploy/config/filter.yaml)");
  app.add_option("--chaos-fifo", options.chaos_fifo,
                 "chaos flights: FIFO of the harness's \"fault ID KIND DURATION_MS\" lines "
                 "(docs/RELIABILITY.md)");
  app.add_option("--chaos-report", options.chaos_report,
                 "chaos flights: file for the monitor's findings at the end");
  app.add_flag("--pilot", options.pilot,
               "chaos flights: a simulated pilot takes over when the chain stops steering");
  app.add_option("--pilot-reaction-s", options.pilot_config.reaction_s,
                 "the pilot's reaction time [s] (default 1)")
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--pilot-handback-s", options.pilot_config.handback_s,
                 "steering this long before the pilot hands back [s] (default 1)")
      ->check(CLI::Range(0.0, 30.0));
  dds::add_dds_options(app, node_options);
  if (auto status = dds::parse_options(app, argc, argv, kName)) return *status;
  options.seed = seed;
  if (options.pilot && options.chaos_fifo.empty() && options.chaos_report.empty()) {
    return usage_error("--pilot: needs --chaos-fifo or --chaos-report (the chaos monitor)", true);
  }
  if (!(options.time_limit_s > 0.0)) options.time_limit_s = -1.0;

  sim::Scenario scenario;
  try {
    scenario = sim::ScenarioFamily::load(scenario_path).instantiate(seed);
  } catch (const std::exception& e) {  // ScenarioError, or a file yaml-cpp cannot read
    return usage_error(std::string("--scenario: ") + e.what(), false);
  }
  options.label = label_of(scenario, scenario_path);
  firmware::FirmwareConfig firmware_config;
  if (!config_path.empty()) {
    try {
      firmware_config = firmware::host::load_firmware_config(config_path);
    } catch (const firmware::host::FirmwareConfigError& e) {
      return usage_error(std::string("--config: ") + e.what(), false);
    }
  }
  try {
    // The host's navigator and filter, in full: one configuration for both modes.
    if (!navigator_config_path.empty()) {
      firmware_config.nav = pasillo::config::load_navigator_config(navigator_config_path);
    }
    if (!filter_config_path.empty()) {
      firmware_config.median = pasillo::config::load_filter_config(filter_config_path);
    }
  } catch (const pasillo::config::ConfigError& e) {
    return usage_error(e.what(), false);
  }
  if (!link_key.empty()) {
    std::string error;
    if (!pasillo::load_link_key(link_key, firmware_config.signing.key, &error)) {
      return usage_error("--link-key " + error, false);
    }
    firmware_config.signing.enabled = true;
  }
  firmware_config.mode = options.standalone ? core::link::FirmwareMode::kStandalone
                                            : core::link::FirmwareMode::kCompanion;
  const core::ConfigCheck check = firmware_config.validate();
  if (!check.is_ok()) {
    return usage_error(std::string("--config: ") + check.field + ": " + check.reason, false);
  }

  // Signals are taken from a signalfd: block them before any thread (DDS, emulator) starts.
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  if (sigprocmask(SIG_BLOCK, &mask, nullptr) != 0) {
    std::fprintf(stderr, "%s: cannot block signals\n", kName);
    return 1;
  }
  signal(SIGPIPE, SIG_IGN);
  const int stop_fd = signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
  if (stop_fd < 0) {
    std::fprintf(stderr, "%s: cannot create a signalfd\n", kName);
    return 1;
  }

  auto log = dds::make_logger("sim");
  int code = 1;
  try {
    simproc::SimFlight flight(scenario, firmware_config, options, node_options, log);
    flight.open();
    const simproc::FlightReport r = flight.run(stop_fd);
    if (r.interrupted) {
      log->info("stopping on a signal at t_s={:.2f}", r.status.time_s);
      code = 0;
    } else {
      log->info(
          "summary outcome={} success={} time_s={:.2f} distance_m={:.2f} min_clearance_m={:.3f} "
          "collisions={} progress={:.2f} "
          "realtime_factor={:.3f} wait_s={:.2f} scans={} setpoints={} pwm_writes={} "
          "watchdog_trips={} late_skips={} pilot_takeovers={} pilot_s={:.2f} trajectory={}",
          r.status.outcome, r.status.success, r.status.time_s, r.status.distance_m,
          r.status.min_clearance_m, r.status.collision ? 1 : 0, r.status.progress,
          r.realtime_factor, r.wait_s, r.scans, r.setpoints, r.pwm_writes, r.watchdog_trips,
          r.late_skips, r.pilot_takeovers, r.pilot_s,
          options.trajectory_path.empty() ? "-" : options.trajectory_path);
      code = r.status.success ? 0 : 1;
    }
  } catch (const simproc::SetupError& e) {
    code = usage_error(e.what(), false);
  } catch (const dds::DdsError& e) {
    code = usage_error(e.what(), false);
  } catch (const std::invalid_argument& e) {
    code = usage_error(std::string("--scenario: ") + e.what(), false);
  } catch (const std::exception& e) {
    log->error("failed error=\"{}\"", e.what());
    code = 1;
  }
  ::close(stop_fd);
  return code;
}
