// pasillo-laser: the Hokuyo URG-04LX driver. SCIP 2.0 over a serial device,
// rt/scan (sensor_msgs/LaserScan), rt/laser_state and, once, the mount on rt/tf_static
// (tf2_msgs/TFMessage, from the config file's mount:) out, rt/laser_cmd in,
// until SIGINT/SIGTERM. Exit status: 0 after a signal, 2 for a bad option or
// profile, 1 otherwise.
#include <algorithm>
#include <memory>
#include <string>

#include "components/common/dds/component_main.hpp"
#include "components/common/dds/logging.hpp"
#include "components/common/serial/serial_port.hpp"
#include "components/laser/laser_node.hpp"

namespace {
constexpr const char* kName = "pasillo-laser";
int usage_error(const std::string& message, bool hint) {
  return pasillo::dds::usage_error(kName, message, hint);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Hokuyo URG-04LX driver (SCIP 2.0): rt/scan, rt/laser_state; obeys rt/laser_cmd.",
               kName};
  pasillo::laser::LaserOptions options;
  pasillo::core::scip::SessionConfig session;
  pasillo::dds::NodeOptions node;
  node.name = kName;
  bool wait_for_commands = false;
  std::string config_path;
  app.add_option("--config", config_path,
                 "YAML file (deploy/config/laser.yaml); options given on the command line win");
  app.add_option("--port", options.device, "serial device of the sensor (or the emulator's pty)")
      ->required();
  app.add_option("--baud", session.baud, "operating baud rate, set with SS after detection");
  app.add_flag("--three-char", session.three_char, "MD (3-character, to 5.6 m) instead of MS");
  app.add_option("--start-step", session.start_step, "first step (default 44)");
  app.add_option("--end-step", session.end_step, "last step (default 725)");
  app.add_option("--cluster", session.cluster, "steps merged per reading (default 1)")
      ->check(CLI::Range(0, 99));
  app.add_option("--frame-id", options.frame_id, "LaserScan frame id (default laser)");
  app.add_flag("--wait-for-commands", wait_for_commands,
               "stay uninitialised until rt/laser_cmd INIT/START (default: start at once)");
  pasillo::dds::add_dds_options(app, node);
  if (auto status = pasillo::dds::parse_options(app, argc, argv, kName)) return *status;
  if (!config_path.empty()) {
    try {
      const pasillo::config::LaserSettings file = pasillo::config::load_laser_config(config_path);
      // The file gives the whole session; options given on the command line win.
      const pasillo::core::scip::SessionConfig cli = session;
      session = file.session;
      if (app.count("--baud") != 0) session.baud = cli.baud;
      if (app.count("--start-step") != 0) session.start_step = cli.start_step;
      if (app.count("--end-step") != 0) session.end_step = cli.end_step;
      if (app.count("--cluster") != 0) session.cluster = cli.cluster;
      if (app.count("--three-char") != 0) session.three_char = cli.three_char;
      if (app.count("--frame-id") == 0) options.frame_id = file.frame_id;
      options.parent_frame_id = file.parent_frame_id;
      options.mount = file.mount;
      options.diagnostics = file.diagnostics;
    } catch (const pasillo::config::ConfigError& e) {
      return usage_error(e.what(), false);
    }
  }
  if (!pasillo::serial::is_supported_baud(session.baud)) {
    return usage_error("--baud " + std::to_string(session.baud) + ": not a URG rate (" +
                           pasillo::serial::supported_bauds_text() + ")",
                       false);
  }
  if (session.end_step < session.start_step) {
    return usage_error("--end-step must not be below --start-step", false);
  }
  session.autostart = !wait_for_commands;
  // The options end where the file's keys do: one check, the laser table's
  // ("session.start_step" -> --start-step, "frame_id" -> --frame-id).
  pasillo::config::LaserSettings settings{session, options.frame_id, options.parent_frame_id,
                                          options.mount, options.diagnostics};
  const pasillo::core::ConfigCheck check =
      pasillo::core::params_check(pasillo::config::kLaserSettingsParams, &settings);
  if (!check.is_ok()) {
    std::string option = check.field;
    if (option.rfind("session.", 0) == 0) option = option.substr(8);
    std::replace(option.begin(), option.end(), '_', '-');
    return usage_error("--" + option + ": " + check.reason, false);
  }

  auto log = pasillo::dds::make_logger("laser");
  return pasillo::dds::run_until_signal(kName, log, [&] {
    return std::make_unique<pasillo::laser::LaserNode>(options, session, node, log);
  });
}
