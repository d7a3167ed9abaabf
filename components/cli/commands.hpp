// The subcommands of the `pasillo` host command line: offline tools over the core, and
// live DDS tools (topic list/echo/hz/pub, laser commands, navigator selection).
#ifndef PASILLO_COMPONENTS_CLI_COMMANDS_HPP
#define PASILLO_COMPONENTS_CLI_COMMANDS_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace pasillo {
namespace cli {

/// Exit status for bad input (option, file, line): a one-line error was printed.
constexpr int kExitBadInput = 2;

struct ScipDecodeOptions {
  std::string path;             ///< captured SCIP byte stream
  std::string format = "json";  ///< json | csv
};

struct NavOfflineOptions {
  std::string path;                  ///< recorded log (format detected)
  std::string method = "nd";         ///< axis | potential | nd
  std::string format = "summary";    ///< summary | json | csv
  double fov_deg = 0.0;              ///< [deg] CARMEN field of view override, 0 = from beams
  int median_half_window = 2;        ///< K of the median filter (window 2K+1)
  std::string svg_path;              ///< write an SVG picture of one scan here ("" = none)
  std::size_t svg_scan = 0;          ///< index of the scan to draw
  std::string scan_topic = "/scan";  ///< MCAP recordings: /scan (filter + navigator) or
                                     ///< /scan_filtered (the navigator stage alone)
};

/// Options of `pasillo nav replay` (docs/RECORDING.md, "What-if replay").
struct NavReplayOptions {
  std::string path;                ///< MCAP recording
  std::string method;              ///< axis | potential | nd; empty: the config's and the
                                   ///< recorded rt/nav_select changes
  std::string config_path;         ///< navigator YAML; empty: the recorded one, else defaults
  std::string source;              ///< navigator id on /yaw_cmd; empty: the only one
  double tolerance_rad = 0.0;      ///< [rad] |recorded - replayed| up to this agrees
  std::string feed = "consumed";   ///< consumed (scans the recorded navigator had) | all
  std::string svg_path;            ///< recorded vs replayed yaw over time ("" = none)
  std::string png_path;            ///< the same picture as PNG ("" = none)
  std::string format = "summary";  ///< summary | json | csv
};

/// Where a live command joins DDS (shared by every live subcommand).
struct DdsOptions {
  int domain_id = -1;        ///< DDS domain 0..232; < 0: $ROS_DOMAIN_ID, else 0
  std::string profile;       ///< participant profile; empty: $PASILLO_DDS_PROFILE or loopback
  std::string identity;      ///< secure profile identity; empty: $PASILLO_IDENTITY or "operator"
  std::string profiles_dir;  ///< empty: $PASILLO_PROFILES_DIR, else the source tree's
};

/// Options of `pasillo topic list`.
struct TopicListOptions {
  DdsOptions dds;       ///< where to join DDS
  double wait_s = 1.5;  ///< [s] how long to gather discovery information
};

/// Options of `pasillo topic echo`.
struct TopicEchoOptions {
  DdsOptions dds;                   ///< where to join DDS
  std::string topic;                ///< a known topic name (rt/scan, ...)
  std::size_t count = 0;            ///< samples to print, 0 = until SIGINT
  double timeout_s = 0.0;           ///< [s] give up (exit 1) after this long, 0 = never
  bool non_finite_strings = false;  ///< NaN/inf as "nan"/"inf"/"-inf" instead of null
};

/// Options of `pasillo topic hz`.
struct TopicHzOptions {
  DdsOptions dds;            ///< where to join DDS
  std::string topic;         ///< a known topic name (rt/scan, ...)
  std::size_t window = 100;  ///< [periods] the per-second figures cover at most this many
  double duration_s = 0.0;   ///< [s] stop after this long, 0 = until SIGINT
};

/// Options of `pasillo topic pub`.
struct TopicPubOptions {
  DdsOptions dds;          ///< where to join DDS
  std::string topic;       ///< a known topic name (rt/scan, ...)
  std::string json;        ///< the message, field names as in the IDL
  std::size_t count = 1;   ///< samples to write, 0 = until SIGINT
  double rate_hz = 1.0;    ///< [Hz] write rate when count != 1
  double timeout_s = 5.0;  ///< [s] wait for a matched reader (and for acknowledgments)
  double linger_s = 0.0;   ///< [s] keep the writer after the last sample (transient local)
};

/// Options of `pasillo laser`.
struct LaserCommandOptions {
  DdsOptions dds;          ///< where to join DDS
  std::string command;     ///< init | start | stop
  double timeout_s = 5.0;  ///< [s] wait for the laser's reader, then for its acknowledgment
};

/// Options of `pasillo nav select`.
struct NavSelectOptions {
  DdsOptions dds;          ///< where to join DDS
  std::string name;        ///< a navigator id, or a method name (axis|potential|nd) for all
  std::string method;      ///< with a navigator id: axis|potential|nd, empty keeps its method
  bool inactive = false;   ///< the named navigator stops writing rt/yaw_cmd
  int32_t strength = -1;   ///< ownership strength for the named navigator, < 0 its default
  double timeout_s = 5.0;  ///< [s] wait for a navigator's reader, then for acknowledgments
  double linger_s = 1.0;   ///< [s] keep the transient-local selection for late navigators
};

/// Options of `pasillo rta`.
struct RtaOptions {
  std::string path;              ///< task table CSV (name,priority,C_ms,T_ms,D_ms,B_ms)
  std::string format = "table";  ///< table | json | csv
};

/// Options of `pasillo sim batch`.
struct SimBatchOptions {
  std::string method = "nd";  ///< axis | potential | nd (overrides the config's method)
  std::string navigator =
      "pipeline";                   ///< pipeline (core in process) | firmware (the app, standalone)
  std::string family;               ///< family name: <scenarios_dir>/<family>.yaml
  std::string scenario;             ///< or a single scenario file
  std::size_t runs = 20;            ///< variants (family) or noise seeds (scenario)
  std::uint64_t seed = 1;           ///< first seed
  std::string format = "summary";   ///< summary | json
  std::string trajectory;           ///< write the first run as CSV here ("" = none)
  std::string scenarios_dir;        ///< "": $PASILLO_SIM_SCENARIOS_DIR, else sim/scenarios
  std::string navigator_config;     ///< "": deploy/config/navigator.yaml of the source tree
  std::string filter_config;        ///< "": deploy/config/filter.yaml of the source tree
  double speed_m_s = std::nan("");  ///< [m/s] forward speed override, NaN keeps the scenario's
  double max_yaw_rate_rad_s = std::nan("");  ///< [rad/s] full-pulse yaw rate override, NaN keeps it
};

/// `pasillo scip decode`: returns the process exit status.
int run_scip_decode(const ScipDecodeOptions& options);
/// `pasillo nav offline`: returns the process exit status.
int run_nav_offline(const NavOfflineOptions& options);
/// `pasillo nav replay`: 0 every paired set-point agrees, 1 some diverge, 2 bad input.
int run_nav_replay(const NavReplayOptions& options);
/// `pasillo topic list`: returns the process exit status.
int run_topic_list(const TopicListOptions& options);
/// `pasillo topic echo`: returns the process exit status.
int run_topic_echo(const TopicEchoOptions& options);
/// `pasillo topic hz`: returns the process exit status.
int run_topic_hz(const TopicHzOptions& options);
/// `pasillo topic pub`: returns the process exit status.
int run_topic_pub(const TopicPubOptions& options);
/// `pasillo laser init|start|stop`: returns the process exit status.
int run_laser_command(const LaserCommandOptions& options);
/// `pasillo nav select`: returns the process exit status.
int run_nav_select(const NavSelectOptions& options);
/// `pasillo rta`: 0 all tasks meet their deadlines, 1 some miss, 2 bad input.
int run_rta(const RtaOptions& options);
/// `pasillo sim batch`: returns the process exit status.
int run_sim_batch(const SimBatchOptions& options);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_COMMANDS_HPP
