// A recorded flight for the viewer's --bag tests, from the real URG-04LX log
// exp1.dat (../shared/data/real/urg04lx-breezyslam, BreezySLAM): each scan as
// rt/scan_filtered, the core navigator's (ND) telemetry and yaw command on it,
// at the log's own times. The same steps are written to an MCAP file as
// `pasillo record` writes them (ROS topic names, ros2msg schemas, CDR bytes of
// the generated types, log time = receive time) or published over DDS.
#ifndef PASILLO_TESTS_COMPONENTS_VIEWER_BAG_FLIGHT_HPP
#define PASILLO_TESTS_COMPONENTS_VIEWER_BAG_FLIGHT_HPP

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "components/common/dds/conversions.hpp"
#include "components/common/dds/topics.hpp"
#include "components/common/mcap/writer.hpp"
#include "components/common/scan_log.hpp"
#include "core/nav/navigator.hpp"
#include "tests/components/mcap/mcap_sample.hpp"

namespace pasillo {
namespace bag_test {

inline const std::string kExp1 =
    std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";

constexpr int64_t kTelemetryAfterNs = 3000000;  // the navigator's telemetry, after its scan
constexpr int64_t kYawAfterNs = 4000000;        // and its command

/// One navigator step of the flight: the scan at t_ns [ns from the first], what came of it.
struct FlightStep {
  int64_t t_ns = 0;
  sensor_msgs::msg::LaserScan scan;
  pasillo::msg::NavTelemetry telemetry;
  pasillo::msg::YawCommand yaw;
};

/// The first `scans` scans of exp1.dat navigated by the core (ND, R = 1 m); then the last
/// step again `hold` times, 100 ms apart (a still end, whatever the delivery order).
inline std::vector<FlightStep> real_flight(std::size_t scans, std::size_t hold = 0) {
  std::vector<FlightStep> steps;
  std::string error;
  auto log = logs::ScanLogReader::open(kExp1, logs::LogOptions(), &error);
  if (!log) return steps;
  core::NavigatorConfig config;
  config.method = core::Method::kNd;
  config.safety_radius_m = 1.0f;
  auto workspace = std::make_unique<core::NavigatorWorkspace>();
  core::Navigator navigator(config, *workspace);
  auto result = std::make_unique<core::NavResult>();
  logs::LoggedScan logged;
  double first = 0.0;
  for (uint32_t i = 0; i < scans && log->next(&logged, &error); ++i) {
    if (i == 0) first = logged.stamp_s;
    FlightStep step;
    step.t_ns = std::llround((logged.stamp_s - first) * 1e9);
    dds::to_laser_scan(logged.view(), &step.scan);
    step.scan.header().stamp(dds::time_from_seconds(logged.stamp_s));
    step.scan.header().frame_id("laser");
    core::ScanView view{};
    if (dds::to_scan_view(step.scan, &view) != dds::ScanCheck::kOk) return {};
    navigator.step(view, 0.1f, result.get());
    step.telemetry = dds::to_nav_telemetry(*result, step.scan.header().stamp(), "nav-bag", i, 100);
    step.yaw = dds::to_yaw_command(*result, config, step.scan.header().stamp(), "nav-bag", i);
    steps.push_back(step);
  }
  for (std::size_t k = 0; k < hold && !steps.empty(); ++k) {
    FlightStep again = steps.back();
    again.t_ns += 100000000;
    steps.push_back(again);
  }
  return steps;
}

template <class PubSub>
mcap::Bytes serialise(typename PubSub::type msg) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&msg)());
  if (!type.serialize(&msg, &payload)) return {};
  return mcap::Bytes(payload.data, payload.data + payload.length);
}

/// Where the flight's messages go in the file.
struct BagLayout {
  uint64_t base_ns = 1700000000000000000ull;  ///< log time of the first scan [ns]
  bool with_scans = true;                     ///< /scan_filtered (else only the rest)
  bool with_navigator = true;                 ///< /nav_telemetry and /yaw_cmd
  bool raw_scan_too = false;                  ///< also /scan (a topic the viewer does not draw)
};

/// Writes the flight to path as `pasillo record` would; false when a file op fails.
inline bool write_bag(const std::string& path, const std::vector<FlightStep>& steps,
                      const BagLayout& layout = BagLayout()) {
  mcap::McapWriter writer;
  mcap::WriterOptions options;
  options.overwrite = true;
  options.chunk_size = 128 * 1024;
  if (!writer.open(path, options)) return false;
  const mcap::StringMap qos{{"offered_qos_profiles", mcap_test::offered_qos_yaml()}};
  const uint16_t scan_schema =
      writer.add_schema(dds::ScanTopic::type_name, "ros2msg", mcap_test::laser_scan_definition());
  const uint16_t telemetry_schema =
      writer.add_schema(dds::NavTelemetryTopic::type_name, "ros2msg",
                        "builtin_interfaces/Time stamp\n# (abridged)\n");
  const uint16_t yaw_schema = writer.add_schema(dds::YawCmdTopic::type_name, "ros2msg",
                                                "builtin_interfaces/Time stamp\n# (abridged)\n");
  const uint16_t scan_ch =
      layout.with_scans ? writer.add_channel(scan_schema, "/scan_filtered", "cdr", qos) : 0;
  const uint16_t raw_ch =
      layout.raw_scan_too ? writer.add_channel(scan_schema, "/scan", "cdr", qos) : 0;
  const uint16_t telemetry_ch =
      layout.with_navigator ? writer.add_channel(telemetry_schema, "/nav_telemetry", "cdr", qos)
                            : 0;
  const uint16_t yaw_ch =
      layout.with_navigator ? writer.add_channel(yaw_schema, "/yaw_cmd", "cdr", qos) : 0;
  uint32_t seq = 0;
  for (const FlightStep& s : steps) {
    const uint64_t t = layout.base_ns + static_cast<uint64_t>(s.t_ns);
    const uint64_t stamp = layout.base_ns + static_cast<uint64_t>(s.t_ns);  // source time
    if (raw_ch != 0) {
      const mcap::Bytes b = serialise<dds::ScanTopic::PubSubType>(s.scan);
      writer.write(raw_ch, seq, t - 1000000, stamp, b.data(), b.size());
    }
    if (scan_ch != 0) {
      const mcap::Bytes b = serialise<dds::ScanFilteredTopic::PubSubType>(s.scan);
      writer.write(scan_ch, seq, t, stamp, b.data(), b.size());
    }
    if (telemetry_ch != 0) {
      const mcap::Bytes b = serialise<dds::NavTelemetryTopic::PubSubType>(s.telemetry);
      writer.write(telemetry_ch, seq, t + kTelemetryAfterNs, stamp, b.data(), b.size());
    }
    if (yaw_ch != 0) {
      const mcap::Bytes b = serialise<dds::YawCmdTopic::PubSubType>(s.yaw);
      writer.write(yaw_ch, seq, t + kYawAfterNs, stamp, b.data(), b.size());
    }
    ++seq;
  }
  return writer.close();
}

/// [ns] from the first drawable message of write_bag's file to its last.
inline int64_t bag_duration_ns(const std::vector<FlightStep>& steps, const BagLayout& layout) {
  const int64_t first = layout.with_scans ? 0 : kTelemetryAfterNs;
  const int64_t last = layout.with_navigator ? kYawAfterNs : 0;
  return steps.back().t_ns + last - (steps.front().t_ns + first);
}

}  // namespace bag_test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_VIEWER_BAG_FLIGHT_HPP
