// `pasillo`: host command line over the portable core (offline tools) and over DDS
// (live tools); this file only declares the subcommands and dispatches.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "components/cli/bag/bag_command.hpp"
#include "components/cli/chaos/chaos_command.hpp"
#include "components/cli/commands.hpp"
#include "components/cli/config/config_command.hpp"
#include "components/cli/doctor/doctor_command.hpp"
#include "components/cli/launch/launch_command.hpp"
#include "components/cli/param/param_command.hpp"
#include "components/cli/play/play_command.hpp"
#include "components/cli/record/record_command.hpp"
#include "components/common/cli_checks.hpp"

namespace {

// --domain, --profile and --profiles-dir, shared by every live subcommand.
void add_dds_options(CLI::App* cmd, pasillo::cli::DdsOptions* dds) {
  cmd->add_option("--domain", dds->domain_id, "DDS domain id (default: $ROS_DOMAIN_ID, else 0)")
      ->check(CLI::Range(0, 232));
  cmd->add_option("--profile", dds->profile,
                  "participant profile (default $PASILLO_DDS_PROFILE or loopback)");
  cmd->add_option("--identity", dds->identity,
                  "secure profile identity (default $PASILLO_IDENTITY or operator)");
  cmd->add_option("--profiles-dir", dds->profiles_dir,
                  "folder of qos.xml and <profile>.xml (default: $PASILLO_PROFILES_DIR, else the "
                  "source tree's deploy/profiles)");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pasillo::cli;
  CLI::App app{"pasillo: corridor-following yaw control from a 2D laser (offline and live tools)"};
  app.require_subcommand(1);

  ScipDecodeOptions decode;
  CLI::App* scip = app.add_subcommand("scip", "SCIP 2.0 tools");
  scip->require_subcommand(1);
  CLI::App* scip_decode = scip->add_subcommand("decode", "decode a captured SCIP 2.0 byte stream");
  scip_decode->add_option("FILE", decode.path, "captured bytes (MS/MD/GS/GD replies)")->required();
  scip_decode->add_option("--format", decode.format, "output format")
      ->check(CLI::IsMember({"json", "csv"}));

  NavOfflineOptions nav;
  CLI::App* nav_cmd = app.add_subcommand("nav", "navigation tools");
  nav_cmd->require_subcommand(1);
  CLI::App* nav_offline = nav_cmd->add_subcommand(
      "offline", "run the median filter and a navigator over a recorded log");
  nav_offline
      ->add_option("LOG", nav.path,
                   "BreezySLAM .dat, CARMEN (plain or .gz), CSV log or MCAP recording")
      ->required();
  nav_offline->add_option("--method", nav.method, "navigation method")
      ->check(CLI::IsMember({"axis", "potential", "nd"}));
  nav_offline
      ->add_option("--format", nav.format,
                   "summary (readable, stdout), json (the summary as one object, stdout) or csv "
                   "(rows on stdout, summary on stderr)")
      ->check(CLI::IsMember({"summary", "json", "csv"}));
  nav_offline
      ->add_option("--fov-deg", nav.fov_deg,
                   "CARMEN FLASER field of view [deg] (default: from the beam count)")
      ->check(CLI::Range(1.0, 360.0));
  nav_offline
      ->add_option("--median-k", nav.median_half_window,
                   "median filter half window K (window 2K+1)")
      ->check(CLI::Range(0, 15));

  nav_offline->add_option("--svg", nav.svg_path,
                          "write an SVG picture of one scan and what the navigator computed");
  nav_offline->add_option("--svg-scan", nav.svg_scan, "index of the scan the SVG shows (default 0)")
      ->check(pasillo::cli_checks::unsigned_integer());
  nav_offline
      ->add_option("--scan-topic", nav.scan_topic,
                   "MCAP: /scan (filter + navigator, default) or /scan_filtered (navigator only)")
      ->check(CLI::IsMember({"/scan", "/scan_filtered"}));

  NavReplayOptions replay;
  CLI::App* nav_replay = nav_cmd->add_subcommand(
      "replay", "re-run the navigator over a recording and compare with its recorded /yaw_cmd");
  nav_replay->add_option("FILE", replay.path, "MCAP recording (pasillo record)")->required();
  nav_replay
      ->add_option("--method", replay.method,
                   "fix the method (default: the config's, then the recorded /nav_select)")
      ->check(CLI::IsMember({"axis", "potential", "nd"}));
  nav_replay->add_option("--config", replay.config_path,
                         "navigator YAML (default: the recorded one, else built-in defaults)");
  nav_replay->add_option("--source", replay.source,
                         "navigator id on /yaw_cmd to compare with (default: the only one)");
  nav_replay
      ->add_option("--tolerance", replay.tolerance_rad,
                   "|recorded - replayed| that still agrees [rad] (default 0: bit-identical)")
      ->check(pasillo::cli_checks::non_negative());
  nav_replay
      ->add_option("--feed", replay.feed,
                   "consumed (the scans the recorded navigator navigated, default) or all")
      ->check(CLI::IsMember({"consumed", "all"}));
  nav_replay->add_option("--svg", replay.svg_path, "picture of recorded vs replayed yaw (SVG)");
  nav_replay->add_option("--png", replay.png_path, "the same picture as PNG");
  nav_replay->add_option("--format", replay.format, "summary (default), json or csv")
      ->check(CLI::IsMember({"summary", "json", "csv"}));

  NavSelectOptions select;
  CLI::App* nav_select = nav_cmd->add_subcommand(
      "select", "select a navigator (NAME) or change every navigator's method (axis|potential|nd)");
  nav_select->add_option("NAME", select.name, "navigator id, or a method name for all navigators")
      ->required();
  nav_select->add_option("--method", select.method, "method of the named navigator (default: keep)")
      ->check(CLI::IsMember({"axis", "potential", "nd"}));
  nav_select->add_flag("--inactive", select.inactive,
                       "the named navigator stops writing rt/yaw_cmd (telemetry only)");
  nav_select
      ->add_option("--strength", select.strength,
                   "ownership strength on rt/yaw_cmd for the named navigator (default: its own)")
      ->check(pasillo::cli_checks::non_negative());
  nav_select
      ->add_option("--timeout-s", select.timeout_s,
                   "wait this long for a navigator, then for acknowledgments [s]")
      ->check(pasillo::cli_checks::positive());
  nav_select
      ->add_option("--linger-s", select.linger_s,
                   "keep the selection this long for navigators starting late [s]")
      ->check(pasillo::cli_checks::non_negative());
  add_dds_options(nav_select, &select.dds);

  LaserCommandOptions laser;
  CLI::App* laser_cmd = app.add_subcommand("laser", "send a command to the laser process");
  laser_cmd->add_option("COMMAND", laser.command, "init | start | stop")
      ->required()
      ->check(CLI::IsMember({"init", "start", "stop"}));
  laser_cmd
      ->add_option("--timeout-s", laser.timeout_s,
                   "wait this long for the laser, then for its acknowledgment [s]")
      ->check(pasillo::cli_checks::positive());
  add_dds_options(laser_cmd, &laser.dds);

  LaunchOptions launch;
  CLI::App* launch_cmd = app.add_subcommand(
      "launch", "start the processes of a launch file; Ctrl-C stops them all (docs/LAUNCH.md)");
  launch_cmd->add_option("FILE", launch.path, "launch file (YAML)")->required();
  launch_cmd->add_option("--arg", launch.args,
                         "override a launch argument: name=value (repeatable)");
  launch_cmd->add_option("--domain", launch.domain_id, "ROS_DOMAIN_ID for every process")
      ->check(CLI::Range(0, 232));
  launch_cmd->add_flag("--dry-run", launch.dry_run, "print the expanded processes and exit");

  RtaOptions rta;
  CLI::App* rta_cmd = app.add_subcommand(
      "rta", "response-time analysis of a fixed-priority task table (thesis eq. 5.2, 5.7)");
  rta_cmd->add_option("TABLE", rta.path, "CSV: name,priority,C_ms,T_ms,D_ms,B_ms")->required();
  rta_cmd->add_option("--format", rta.format, "output format (default table)")
      ->check(CLI::IsMember({"table", "json", "csv"}));

  CLI::App* topic = app.add_subcommand("topic", "DDS topic tools (like ros2 topic)");
  topic->require_subcommand(1);

  TopicListOptions list;
  CLI::App* topic_list = topic->add_subcommand("list", "topics seen on the domain, with types");
  topic_list->add_option("--wait-s", list.wait_s, "how long to gather discovery [s]")
      ->check(pasillo::cli_checks::positive());
  add_dds_options(topic_list, &list.dds);

  TopicEchoOptions echo;
  CLI::App* topic_echo = topic->add_subcommand("echo", "print samples as JSON, one per line");
  topic_echo->add_option("TOPIC", echo.topic, "topic name (rt/scan, ...)")->required();
  topic_echo->add_option("--count", echo.count, "stop after N samples (default: until SIGINT)")
      ->check(pasillo::cli_checks::unsigned_integer());
  topic_echo
      ->add_option("--timeout-s", echo.timeout_s,
                   "give up after T s (exit 1 if --count was not reached)")
      ->check(pasillo::cli_checks::non_negative());
  topic_echo->add_flag("--nonfinite-strings", echo.non_finite_strings,
                       "print NaN/inf as \"nan\", \"inf\", \"-inf\" instead of null");
  add_dds_options(topic_echo, &echo.dds);

  TopicHzOptions hz;
  CLI::App* topic_hz = topic->add_subcommand("hz", "measure the rate of a topic");
  topic_hz->add_option("TOPIC", hz.topic, "topic name")->required();
  topic_hz->add_option("--window", hz.window, "periods in the per-second figures")
      ->check(CLI::Range(static_cast<std::size_t>(1), static_cast<std::size_t>(100000)));
  topic_hz->add_option("--duration-s", hz.duration_s, "stop after T s (default: until SIGINT)")
      ->check(pasillo::cli_checks::non_negative());
  add_dds_options(topic_hz, &hz.dds);

  TopicPubOptions pub;
  CLI::App* topic_pub = topic->add_subcommand("pub", "publish a JSON message");
  topic_pub->add_option("TOPIC", pub.topic, "topic name")->required();
  topic_pub->add_option("JSON", pub.json, "the message; IDL field names, missing ones default")
      ->required();
  topic_pub->add_option("--count", pub.count, "samples to write, 0 = until SIGINT (default 1)")
      ->check(pasillo::cli_checks::unsigned_integer());
  topic_pub->add_option("--rate-hz", pub.rate_hz, "write rate [Hz] (default 1)")
      ->check(pasillo::cli_checks::positive());
  topic_pub
      ->add_option("--timeout-s", pub.timeout_s,
                   "wait for a reader, and for acknowledgments, at most T s (default 5)")
      ->check(pasillo::cli_checks::non_negative());
  topic_pub->add_option("--linger-s", pub.linger_s, "keep the writer T s after the last sample")
      ->check(pasillo::cli_checks::non_negative());
  add_dds_options(topic_pub, &pub.dds);

  SimBatchOptions sim_batch;
  CLI::App* sim_cmd = app.add_subcommand("sim", "simulation tools");
  sim_cmd->require_subcommand(1);
  CLI::App* sim_batch_cmd = sim_cmd->add_subcommand(
      "batch", "fly a scenario family's variants in closed loop, faster than real time");
  sim_batch_cmd->add_option("--method", sim_batch.method, "navigation method (default nd)")
      ->check(CLI::IsMember({"axis", "potential", "nd"}));
  sim_batch_cmd
      ->add_option("--navigator", sim_batch.navigator,
                   "who navigates: pipeline (core in process, default) or firmware (the app in "
                   "standalone mode on a simulated URG)")
      ->check(CLI::IsMember({"pipeline", "firmware"}));
  sim_batch_cmd->add_option("--family", sim_batch.family,
                            "scenario family (sim/scenarios/NAME.yaml)");
  sim_batch_cmd->add_option("--scenario", sim_batch.scenario, "a single scenario file");
  sim_batch_cmd
      ->add_option("--runs", sim_batch.runs, "variants (or noise seeds) to fly (default 20)")
      ->check(CLI::Range(static_cast<std::size_t>(1), static_cast<std::size_t>(100000)));
  sim_batch_cmd->add_option("--seed", sim_batch.seed, "first seed (default 1)")
      ->check(pasillo::cli_checks::unsigned_integer());
  sim_batch_cmd->add_option("--format", sim_batch.format, "summary (default) or json")
      ->check(CLI::IsMember({"summary", "json"}));
  sim_batch_cmd->add_option("--trajectory", sim_batch.trajectory, "write the first run as CSV");
  sim_batch_cmd->add_option("--scenarios-dir", sim_batch.scenarios_dir,
                            "folder of family files (default: $PASILLO_SIM_SCENARIOS_DIR, else "
                            "the source tree's sim/scenarios)");
  sim_batch_cmd->add_option("--navigator-config", sim_batch.navigator_config,
                            "navigator YAML (default: deploy/config/navigator.yaml)");
  sim_batch_cmd->add_option("--filter-config", sim_batch.filter_config,
                            "filter YAML (default: deploy/config/filter.yaml)");
  // Their ranges: the vehicle's table (sim/sim_params.cpp), checked by run_sim_batch.
  sim_batch_cmd->add_option("--speed-m-s", sim_batch.speed_m_s,
                            "forward speed override [m/s] (the vehicle's speed_m_s)");
  sim_batch_cmd->add_option("--max-yaw-rate-rad-s", sim_batch.max_yaw_rate_rad_s,
                            "yaw rate at full pulse override [rad/s] (max_yaw_rate_rad_s)");

  ConfigDescribeOptions config_describe;
  CLI::App* config_describe_cmd = add_config_command(app, &config_describe);

  ChaosOptions chaos;
  CLI::App* chaos_cmd = add_chaos_command(app, &chaos);

  BagOptions bag;
  CLI::App* bag_cmd = add_bag_command(app, &bag);
  RecordOptions record;
  CLI::App* record_cmd = add_record_command(app, &record);
  add_dds_options(record_cmd, &record.dds);
  DoctorOptions doctor;
  CLI::App* doctor_cmd = add_doctor_command(app, &doctor);
  add_dds_options(doctor_cmd, &doctor.dds);
  PlayOptions play;
  CLI::App* play_cmd = add_play_command(app, &play);
  add_dds_options(play_cmd, &play.dds);
  ParamOptions param;
  CLI::App* param_cmd = add_param_command(app, &param);
  add_dds_options(param_cmd, &param.dds);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "pasillo: error: %s (see --help)\n", e.what());
    return kExitBadInput;
  }

  if (*scip_decode) return run_scip_decode(decode);
  if (*nav_offline) return run_nav_offline(nav);
  if (*nav_replay) return run_nav_replay(replay);
  if (*nav_select) return run_nav_select(select);
  if (*sim_batch_cmd) return run_sim_batch(sim_batch);
  if (*laser_cmd) return run_laser_command(laser);
  if (*rta_cmd) return run_rta(rta);
  if (*launch_cmd) return run_launch(launch);
  if (*topic_list) return run_topic_list(list);
  if (*topic_echo) return run_topic_echo(echo);
  if (*topic_hz) return run_topic_hz(hz);
  if (*topic_pub) return run_topic_pub(pub);
  if (*config_describe_cmd) return run_config_describe(config_describe);
  if (*chaos_cmd) return run_chaos(chaos);
  if (*bag_cmd) return run_bag(bag);
  if (*record_cmd) return run_record(record);
  if (*play_cmd) return run_play(play);
  if (*param_cmd) return run_param(param);
  if (*doctor_cmd) return run_doctor(doctor);
  return kExitBadInput;
}
