// A "recorded flight" for the replay tests, made from the real URG-04LX log
// exp1.dat: each scan as pasillo-laser would publish it (/scan), median-filtered
// as pasillo-filter does (/scan_filtered), and steered by the core pipeline as
// pasillo-navigator does with configuration A (/yaw_cmd, source "nav_a"); a
// second navigator "nav_b" writes too. The navigator misses some filtered scans
// (as best-effort delivery can), re-sends some commands (the hold's copies) and
// may be switched to another method mid-flight on /nav_select. Every sample is
// serialised with the generated types and written with McapWriter as the
// recorder writes it: ROS topic names, ros2msg schemas, log time = receive time,
// publish time = source time.
#ifndef PASILLO_TESTS_COMPONENTS_REPLAY_FLIGHT_RECORDING_HPP
#define PASILLO_TESTS_COMPONENTS_REPLAY_FLIGHT_RECORDING_HPP

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "components/common/dds/conversions.hpp"
#include "components/common/dds/topics.hpp"
#include "components/common/mcap/writer.hpp"
#include "components/common/scan_log.hpp"
#include "core/nav/scan_pipeline.hpp"
#include "tests/components/mcap/mcap_sample.hpp"

namespace pasillo {
namespace replay_test {

inline const std::string kExp1 =
    std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";

/// How the flight goes.
struct FlightPlan {
  core::NavigatorConfig config;          ///< navigator A's configuration
  std::size_t miss_every = 37;           ///< nav_a misses filtered scan i when i % miss_every == 5
  std::size_t hold_copy_every = 100;     ///< a re-sent copy after command i when i % this == 0
  std::optional<std::size_t> switch_at;  ///< /nav_select nav_a to potential before this scan
  std::size_t telemetry_only_every = 0;  ///< nav_a writes only /nav_telemetry for scan i
                                         ///< when i % this == 7 (0: never)
  bool with_scans = true;                ///< write /scan and /scan_filtered
  bool with_second_navigator = true;     ///< nav_b (axis) writes /yaw_cmd too
};

/// What the flight was, for the tests to check the replay against.
struct Flight {
  std::vector<std::size_t> consumed;  ///< filtered scan indexes nav_a navigated
  std::vector<float> yaw;             ///< nav_a's set-point per consumed scan
  std::size_t scans = 0;              ///< scans in the log
  std::size_t commands = 0;           ///< nav_a's fresh commands
  std::size_t held_copies = 0;
  std::size_t telemetry_only = 0;  ///< consumed scans with telemetry and no command
};

template <class PubSub>
mcap::Bytes serialise(typename PubSub::type msg) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&msg)());
  if (!type.serialize(&msg, &payload)) return {};
  return mcap::Bytes(payload.data, payload.data + payload.length);
}

inline std::string yaw_command_definition() {
  return mcap_test::with_dependency(
      "builtin_interfaces/Time stamp\nfloat32 yaw_rad\nfloat32 yaw_rate_limit_rad_s\n"
      "uint8 method\nuint8 situation\nstring source\nuint32 sequence_number\n",
      "builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n");
}

inline uint64_t ns_of(double seconds) {
  return static_cast<uint64_t>(seconds * 1e9 + 0.5);
}

/// Writes the flight to `path`; *flight says what happened. False when a file op fails.
inline bool write_flight(const std::string& path, const FlightPlan& plan, Flight* flight) {
  std::string error;
  auto log = logs::ScanLogReader::open(kExp1, logs::LogOptions(), &error);
  if (!log) return false;
  mcap::McapWriter writer;
  mcap::WriterOptions options;
  options.overwrite = true;
  options.chunk_size = 256 * 1024;
  if (!writer.open(path, options)) return false;
  const uint16_t scan_schema =
      writer.add_schema(dds::ScanTopic::type_name, "ros2msg", mcap_test::laser_scan_definition());
  const uint16_t yaw_schema =
      writer.add_schema(dds::YawCmdTopic::type_name, "ros2msg", yaw_command_definition());
  const uint16_t select_schema =
      writer.add_schema(dds::NavSelectTopic::type_name, "ros2msg",
                        "string target\nuint8 method\nbool active\nint32 strength\n");
  const mcap::StringMap qos{{"offered_qos_profiles", mcap_test::offered_qos_yaml()}};
  const uint16_t scan_ch = writer.add_channel(scan_schema, "/scan", "cdr", qos);
  const uint16_t filtered_ch = writer.add_channel(scan_schema, "/scan_filtered", "cdr", qos);
  const uint16_t yaw_ch = writer.add_channel(yaw_schema, "/yaw_cmd", "cdr", qos);
  const uint16_t select_ch = writer.add_channel(select_schema, "/nav_select", "cdr", qos);
  const uint16_t telemetry_schema = writer.add_schema(
      dds::NavTelemetryTopic::type_name, "ros2msg",
      "builtin_interfaces/Time stamp\nstring source\n# (abridged)\nuint32 sequence_number\n");
  const uint16_t telemetry_ch = writer.add_channel(telemetry_schema, "/nav_telemetry", "cdr", qos);

  // The navigators: the core pipeline as NavigatorNode builds and calls it.
  auto workspace_a = std::make_unique<core::NavigatorWorkspace>();
  auto workspace_b = std::make_unique<core::NavigatorWorkspace>();
  const core::PipelineConfig config_a{core::MedianFilterConfig(), plan.config,
                                      core::ScanIntervalConfig()};
  core::NavigatorConfig axis = plan.config;
  axis.method = core::Method::kAxis;
  core::ScanPipeline nav_a(config_a, workspace_a->nd, &workspace_a->potential);
  core::ScanPipeline nav_b({core::MedianFilterConfig(), axis, core::ScanIntervalConfig()},
                           workspace_b->nd, &workspace_b->potential);
  std::vector<float> filtered(core::kMaxScanReadings);
  uint32_t seq_a = 0, seq_b = 0, seq_scan = 0, seq_select = 0;
  logs::LoggedScan logged;
  *flight = Flight();
  for (std::size_t i = 0; log->next(&logged, &error); ++i) {
    ++flight->scans;
    const double t = logged.stamp_s;
    sensor_msgs::msg::LaserScan raw;
    dds::to_laser_scan(logged.view(), &raw);
    raw.header().stamp(dds::time_from_seconds(t));
    raw.header().frame_id("laser");
    // pasillo-filter's step.
    core::ScanView view{};
    if (dds::to_scan_view(raw, &view) != dds::ScanCheck::kOk) return false;
    if (core::median_filter(view, core::MedianFilterConfig(), filtered.data(), filtered.size(),
                            nullptr) != core::Status::kOk) {
      return false;
    }
    sensor_msgs::msg::LaserScan out = raw;
    core::ScanView filtered_view = view;
    filtered_view.range_m = filtered.data();
    dds::to_laser_scan(filtered_view, &out);
    out.angle_max(raw.angle_max());
    if (plan.with_scans) {
      const mcap::Bytes raw_bytes = serialise<dds::ScanTopic::PubSubType>(raw);
      const mcap::Bytes out_bytes = serialise<dds::ScanFilteredTopic::PubSubType>(out);
      writer.write(scan_ch, seq_scan, ns_of(t + 0.002), ns_of(t), raw_bytes.data(),
                   raw_bytes.size());
      writer.write(filtered_ch, seq_scan++, ns_of(t + 0.004), ns_of(t + 0.003), out_bytes.data(),
                   out_bytes.size());
    }
    if (plan.switch_at && *plan.switch_at == i) {
      pasillo::msg::NavigatorSelect select;
      select.target("nav_a");
      select.method(static_cast<uint8_t>(core::Method::kPotential));
      select.active(true);
      select.strength(-1);
      const mcap::Bytes bytes = serialise<dds::NavSelectTopic::PubSubType>(select);
      writer.write(select_ch, seq_select++, ns_of(t + 0.0035), ns_of(t + 0.0035), bytes.data(),
                   bytes.size());
      nav_a.navigator().set_method(core::Method::kPotential);
    }
    // pasillo-navigator's step (NavigatorNode::on_scan) for both navigators.
    core::ScanView filtered_scan{};
    if (dds::to_scan_view(out, &filtered_scan) != dds::ScanCheck::kOk) return false;
    const int64_t stamp_ms = dds::to_stamp_ms(out.header().stamp());
    core::NavResult result{};
    if (nav_b.navigate(filtered_scan, stamp_ms, &result) == core::Status::kOk &&
        plan.with_second_navigator) {
      const mcap::Bytes bytes = serialise<dds::YawCmdTopic::PubSubType>(
          dds::to_yaw_command(result, axis, out.header().stamp(), "nav_b", seq_b++));
      writer.write(yaw_ch, 0, ns_of(t + 0.0055), ns_of(t + 0.0052), bytes.data(), bytes.size());
    }
    if (i % plan.miss_every == 5) continue;  // nav_a never got this scan
    if (nav_a.navigate(filtered_scan, stamp_ms, &result) != core::Status::kOk) return false;
    flight->consumed.push_back(i);
    flight->yaw.push_back(result.yaw_rad);
    const uint32_t sequence = seq_a++;
    if (plan.telemetry_only_every > 0 && i % plan.telemetry_only_every == 7) {
      // Telemetry-only (nav select --inactive): navigated, no command written.
      const mcap::Bytes bytes = serialise<dds::NavTelemetryTopic::PubSubType>(
          dds::to_nav_telemetry(result, out.header().stamp(), "nav_a", sequence, 100));
      writer.write(telemetry_ch, 0, ns_of(t + 0.006), ns_of(t + 0.0058), bytes.data(),
                   bytes.size());
      ++flight->telemetry_only;
      continue;
    }
    pasillo::msg::YawCommand cmd =
        dds::to_yaw_command(result, plan.config, out.header().stamp(), "nav_a", sequence);
    const mcap::Bytes bytes = serialise<dds::YawCmdTopic::PubSubType>(cmd);
    writer.write(yaw_ch, 0, ns_of(t + 0.006), ns_of(t + 0.0058), bytes.data(), bytes.size());
    if (flight->commands++ % plan.hold_copy_every == 0) {  // the hold re-sends it, faded
      cmd.yaw_rad(0.5f * cmd.yaw_rad());
      const mcap::Bytes copy = serialise<dds::YawCmdTopic::PubSubType>(cmd);
      writer.write(yaw_ch, 0, ns_of(t + 0.05), ns_of(t + 0.05), copy.data(), copy.size());
      ++flight->held_copies;
    }
  }
  return error.empty() && writer.close();
}

/// nav_a's set-points with another configuration over the same consumed scans
/// (the core pipeline directly): what the replay with that configuration must give.
inline std::vector<float> steer_consumed(const std::string& recording_log,
                                         const std::vector<std::size_t>& consumed,
                                         const core::NavigatorConfig& config) {
  std::string error;
  auto log = logs::ScanLogReader::open(recording_log, logs::LogOptions(), &error);
  auto workspace = std::make_unique<core::NavigatorWorkspace>();
  core::ScanPipeline nav({core::MedianFilterConfig(), config, core::ScanIntervalConfig()},
                         workspace->nd, &workspace->potential);
  std::vector<float> filtered(core::kMaxScanReadings), yaw;
  logs::LoggedScan logged;
  std::size_t next = 0;
  for (std::size_t i = 0; log && log->next(&logged, &error) && next < consumed.size(); ++i) {
    if (consumed[next] != i) continue;
    ++next;
    sensor_msgs::msg::LaserScan raw;
    dds::to_laser_scan(logged.view(), &raw);
    raw.header().stamp(dds::time_from_seconds(logged.stamp_s));
    core::ScanView view{};
    dds::to_scan_view(raw, &view);
    core::NavResult result{};
    nav.step(view, dds::to_stamp_ms(raw.header().stamp()), filtered.data(), filtered.size(),
             &result);
    yaw.push_back(result.yaw_rad);
  }
  return yaw;
}

}  // namespace replay_test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_REPLAY_FLIGHT_RECORDING_HPP
