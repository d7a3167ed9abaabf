// A recording as `pasillo record` writes it, for the bag tests: ROS topic names
// ("/scan"), ROS type names as schema names, `offered_qos_profiles` metadata,
// and the CDR bytes of the generated Fast DDS type support (encapsulation
// header included, as a DataReader hands them over), plus configuration files
// as attachments. LaserScan: 1081 ranges at 40 Hz with +inf (no return), NaN
// and values no short decimal can hold.
#ifndef PASILLO_TESTS_COMPONENTS_BAG_BAG_RECORDING_HPP
#define PASILLO_TESTS_COMPONENTS_BAG_BAG_RECORDING_HPP

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "components/common/dds/topics.hpp"
#include "components/common/mcap/writer.hpp"
#include "tests/components/mcap/mcap_sample.hpp"

namespace pasillo {
namespace bag_test {

constexpr uint64_t kStartNs = 1766383139000000000ull;  // 2025-12-22T05:58:59Z
constexpr uint64_t kScanPeriodNs = 25000000;           // 40 Hz
constexpr uint32_t kBeams = 1081;

template <class PubSub, class Message>
mcap::Bytes cdr_of(const Message& message) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      type.getSerializedSizeProvider(const_cast<void*>(static_cast<const void*>(&message)))());
  type.serialize(const_cast<void*>(static_cast<const void*>(&message)), &payload);
  return mcap::Bytes(payload.data, payload.data + payload.length);
}

inline sensor_msgs::msg::LaserScan scan_message(uint32_t i) {
  sensor_msgs::msg::LaserScan scan;
  const uint64_t t = kStartNs + uint64_t{i} * kScanPeriodNs;
  scan.header().stamp().sec(static_cast<int32_t>(t / 1000000000u));
  scan.header().stamp().nanosec(static_cast<uint32_t>(t % 1000000000u));
  scan.header().frame_id("laser");
  scan.angle_min(-2.35619449f);
  scan.angle_max(2.35619449f);
  scan.angle_increment(0.00436332313f);
  scan.scan_time(0.025f);
  scan.range_min(0.023f);
  scan.range_max(30.0f);
  std::vector<float> ranges(kBeams);
  uint32_t x = 0x9E3779B9u ^ i;
  for (uint32_t k = 0; k < kBeams; ++k) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    ranges[k] = 0.5f + static_cast<float>(x % 2900000u) * 1e-5f;  // no short decimal
    if (k % 97 == 5) ranges[k] = std::numeric_limits<float>::infinity();
    if (k % 131 == 7) ranges[k] = std::numeric_limits<float>::quiet_NaN();
  }
  scan.ranges(ranges);
  return scan;
}

inline pasillo::msg::YawCommand yaw_message(uint32_t i) {
  pasillo::msg::YawCommand yaw;
  yaw.yaw_rad(0.01f * static_cast<float>(i % 50) - 0.25f);
  yaw.method(2);
  yaw.source("nav-a");
  yaw.sequence_number(i);
  return yaw;
}

struct Recording {
  std::string path;
  uint32_t scans = 0;
  uint32_t yaws = 0;
  std::vector<std::string> attachments;
};

/// The channels a recording writes on.
struct RecordingChannels {
  uint16_t scan = 0;
  uint16_t yaw = 0;
};

/// Opens `path` (overwriting) and writes the schemas, channels (the scans on
/// `scan_topic`), two configuration attachments and a metadata record, as the
/// recorder does at its start.
inline bool begin_recording(mcap::McapWriter& writer, const std::string& path,
                            mcap::Compression compression, uint64_t chunk_size,
                            RecordingChannels& channels, const std::string& scan_topic = "/scan") {
  mcap::WriterOptions options;
  options.compression = compression;
  options.chunk_size = chunk_size;
  options.overwrite = true;
  if (!writer.open(path, options)) return false;
  const mcap::StringMap qos{{"offered_qos_profiles", mcap_test::offered_qos_yaml()}};
  const uint16_t scan_schema =
      writer.add_schema(dds::ScanTopic::type_name, "ros2msg", mcap_test::laser_scan_definition());
  const uint16_t yaw_schema = writer.add_schema(dds::YawCmdTopic::type_name, "ros2msg",
                                                "builtin_interfaces/Time stamp\nfloat32 yaw_rad\n");
  channels.scan = writer.add_channel(scan_schema, scan_topic, "cdr", qos);
  channels.yaw = writer.add_channel(yaw_schema, "/yaw_cmd", "cdr", qos);
  const std::string navigator = "navigator:\n  method: nd\n";
  writer.add_attachment("config/navigator.yaml", "application/yaml", kStartNs, kStartNs,
                        mcap::Bytes(navigator.begin(), navigator.end()));
  writer.add_attachment("config/filter.yaml", "application/yaml", kStartNs, kStartNs,
                        mcap::Bytes{'k', ':', ' ', '2', '\n'});
  return writer.add_metadata("pasillo", {{"version", "0.14"}});
}

/// Scan i at its time and, after every second scan, a yaw command; false on a write error.
inline bool write_step(mcap::McapWriter& writer, const RecordingChannels& channels, uint32_t i,
                       Recording& r) {
  const uint64_t t = kStartNs + uint64_t{i} * kScanPeriodNs;
  const mcap::Bytes scan = cdr_of<sensor_msgs::msg::LaserScanPubSubType>(scan_message(i));
  if (!writer.write(channels.scan, i, t, t, scan.data(), scan.size())) return false;
  ++r.scans;
  if (i % 2 == 1) {
    const mcap::Bytes yaw = cdr_of<pasillo::msg::YawCommandPubSubType>(yaw_message(r.yaws));
    if (!writer.write(channels.yaw, r.yaws, t + 1000000, t + 1000000, yaw.data(), yaw.size())) {
      return false;
    }
    ++r.yaws;
  }
  return true;
}

/// `scans` scans at 40 Hz and a yaw command after every second scan, two
/// configuration files attached, one metadata record; closed unless `close` is false.
inline Recording write_recording(mcap::McapWriter& writer, const std::string& path,
                                 mcap::Compression compression, uint32_t scans,
                                 uint64_t chunk_size = 256 * 1024, bool close = true,
                                 const std::string& scan_topic = "/scan") {
  Recording r;
  r.path = path;
  RecordingChannels channels;
  if (!begin_recording(writer, path, compression, chunk_size, channels, scan_topic)) return r;
  r.attachments = {"config/navigator.yaml", "config/filter.yaml"};
  for (uint32_t i = 0; i < scans; ++i) {
    if (!write_step(writer, channels, i, r)) return r;
  }
  if (close) writer.close();
  return r;
}

}  // namespace bag_test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_BAG_BAG_RECORDING_HPP
