// A sample recording for the MCAP codec tests and the independent reader test:
// three channels as the recorder will write them (ROS 2 profile, ros2msg
// schemas with their dependencies, CDR bytes, offered QoS metadata), with
// deterministic message bytes and some log times out of file order.
#ifndef PASILLO_TESTS_COMPONENTS_MCAP_MCAP_SAMPLE_HPP
#define PASILLO_TESTS_COMPONENTS_MCAP_MCAP_SAMPLE_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "components/common/mcap/writer.hpp"

namespace pasillo {
namespace mcap_test {

using mcap::Bytes;

// ROS 2's convention for a definition and its dependencies (rosbag2's ros2msg).
inline std::string with_dependency(const std::string& text, const std::string& type,
                                   const std::string& dependency) {
  return text + "\n" + std::string(80, '=') + "\nMSG: " + type + "\n" + dependency;
}

inline std::string laser_scan_definition() {
  const std::string scan =
      "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\n"
      "float32 time_increment\nfloat32 scan_time\nfloat32 range_min\nfloat32 range_max\n"
      "float32[] ranges\nfloat32[] intensities\n";
  const std::string header = "builtin_interfaces/Time stamp\nstring frame_id\n";
  const std::string time = "int32 sec\nuint32 nanosec\n";
  return with_dependency(with_dependency(scan, "std_msgs/Header", header),
                         "builtin_interfaces/Time", time);
}

inline const char* offered_qos_yaml() {
  return "- history: 1\n  depth: 10\n  reliability: 2\n  durability: 2\n"
         "  liveliness: 1\n  avoid_ros_namespace_conventions: false\n";
}

struct SampleMessage {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
  Bytes data;
};

struct SampleTopic {
  const char* topic;
  const char* schema;
};

inline const SampleTopic* sample_topics() {
  static const SampleTopic topics[3] = {{"rt/scan", "sensor_msgs/msg/LaserScan"},
                                        {"rt/yaw_cmd", "pasillo/msg/YawCommand"},
                                        {"rt/link_status", "pasillo/msg/LinkStatus"}};
  return topics;
}

// Message i of the sample: channel 1, 2, 3 in turn; CDR encapsulation then
// pseudo-random bytes (scans several hundred bytes); channel 3's log times
// 1.5 steps earlier than its file position.
inline SampleMessage sample_message(uint32_t i) {
  SampleMessage m;
  m.channel_id = static_cast<uint16_t>(1 + i % 3);
  m.sequence = i / 3;
  const uint64_t base = 1766368000000000000ull;
  m.log_time = base + uint64_t{i} * 1000000u;
  if (m.channel_id == 3 && i >= 2) m.log_time -= 1500000u;
  m.publish_time = m.log_time - 250000u;
  const std::size_t size = m.channel_id == 1 ? 300 + (i * 37) % 400 : (m.channel_id == 2 ? 24 : 40);
  m.data = {0x00, 0x01, 0x00, 0x00};
  uint32_t x = 2463534242u ^ (i * 2654435761u);
  while (m.data.size() < size) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    m.data.push_back(static_cast<uint8_t>(m.channel_id == 1 ? (x & 0x0F) : (x & 0xFF)));
  }
  return m;
}

// Writes `count` sample messages to `path`; the messages written, in file order.
// Ends with close() unless `close` is false (the writer is left to the caller).
inline std::vector<SampleMessage> write_sample(mcap::McapWriter& writer, const std::string& path,
                                               mcap::Compression compression, uint64_t chunk_size,
                                               uint32_t count, bool close = true) {
  mcap::WriterOptions options;
  options.compression = compression;
  options.chunk_size = chunk_size;
  options.overwrite = true;
  std::vector<SampleMessage> written;
  if (!writer.open(path, options)) return written;
  const uint16_t scan =
      writer.add_schema(sample_topics()[0].schema, "ros2msg", laser_scan_definition());
  const uint16_t yaw =
      writer.add_schema(sample_topics()[1].schema, "ros2msg",
                        with_dependency("builtin_interfaces/Time stamp\n"
                                        "float32 yaw_rad\nuint8 status\n",
                                        "builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"));
  const uint16_t link = writer.add_schema(sample_topics()[2].schema, "ros2msg",
                                          "uint32 frames_ok\nuint32 frames_bad\nbool up\n");
  const mcap::StringMap qos{{"offered_qos_profiles", offered_qos_yaml()}};
  writer.add_channel(scan, sample_topics()[0].topic, "cdr", qos);
  writer.add_channel(yaw, sample_topics()[1].topic, "cdr", qos);
  writer.add_channel(link, sample_topics()[2].topic, "cdr", qos);
  for (uint32_t i = 0; i < count; ++i) {
    SampleMessage m = sample_message(i);
    if (!writer.write(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data.data(),
                      m.data.size())) {
      return written;
    }
    written.push_back(std::move(m));
  }
  if (close && !writer.close()) written.clear();
  return written;
}

// FNV-1a 64 of some bytes (the independent reader test computes the same).
inline uint64_t fnv1a64(const Bytes& bytes) {
  uint64_t h = 14695981039346656037ull;
  for (uint8_t b : bytes) {
    h ^= b;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace mcap_test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_MCAP_MCAP_SAMPLE_HPP
