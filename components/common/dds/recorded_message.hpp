// A message of a recording (MCAP written by `pasillo record`, docs/RECORDING.md)
// back as a generated message: the one place that knows how a recording names its
// topics (ROS form, "/scan", whichever form is asked for), how a channel's schema
// name finds the topic table's generated type (topics.hpp), and how the recorded
// bytes (4-byte encapsulation header then CDR, as received) are deserialised.
// Used by `pasillo nav offline|replay`, `pasillo bag export`, `pasillo play` and
// `pasillo-viewer --bag`. No participant is created.
#ifndef PASILLO_COMPONENTS_COMMON_DDS_RECORDED_MESSAGE_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_RECORDED_MESSAGE_HPP

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "components/common/dds/topics.hpp"
#include "components/common/mcap/reader.hpp"

namespace pasillo {
namespace dds {

/// A recording's topic name in ROS form, whichever form is given:
/// "rt/scan", "/scan" and "scan" -> "/scan".
std::string recorded_topic_name(const std::string& topic);

/// The name of `channel`'s schema ("sensor_msgs/msg/LaserScan"); "" when it has none
/// (schema id 0) or the file does not define it.
std::string channel_schema_name(const std::map<uint16_t, mcap::Schema>& schemas,
                                const mcap::Channel& channel);

/// The topic table's first topic of ROS type `ros_type`; nullptr when pasillo has none.
const TopicInfo* find_topic_of_type(const std::string& ros_type);

/// Deserialises recorded bytes with `type` into `out` (of `type`'s message type);
/// false for bytes it cannot read (too short, malformed: never throws).
bool deserialize_recorded(eprosima::fastdds::dds::TopicDataType& type, const uint8_t* data,
                          std::size_t size, void* out);

/// The same with the generated type support `PubSub` (sensor_msgs::msg::LaserScanPubSubType).
template <class PubSub>
bool decode_recorded(const uint8_t* data, std::size_t size, typename PubSub::type* out) {
  PubSub type;
  return deserialize_recorded(type, data, size, out);
}
template <class PubSub>
bool decode_recorded(const mcap::RecordedMessage& message, typename PubSub::type* out) {
  return decode_recorded<PubSub>(message.data.data(), message.data.size(), out);
}

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_RECORDED_MESSAGE_HPP
