// Recorded messages: topic names, schema names, CDR bytes (see recorded_message.hpp).
#include "components/common/dds/recorded_message.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>

namespace pasillo {
namespace dds {

std::string recorded_topic_name(const std::string& topic) {
  if (topic.rfind("rt/", 0) == 0) return topic.substr(2);
  if (!topic.empty() && topic[0] == '/') return topic;
  return "/" + topic;
}

std::string channel_schema_name(const std::map<uint16_t, mcap::Schema>& schemas,
                                const mcap::Channel& channel) {
  const auto schema = schemas.find(channel.schema_id);
  return schema == schemas.end() ? "" : schema->second.name;
}

const TopicInfo* find_topic_of_type(const std::string& ros_type) {
  for (const TopicInfo& topic : kTopics) {
    if (ros_type == topic.type_name) return &topic;
  }
  return nullptr;
}

bool deserialize_recorded(eprosima::fastdds::dds::TopicDataType& type, const uint8_t* data,
                          std::size_t size, void* out) {
  if (size < 4 || size > UINT32_MAX) return false;  // not even the encapsulation header
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<uint32_t>(size);
  try {
    return type.deserialize(&payload, out);
  } catch (...) {  // fastcdr reports some malformed input (a bad string, a long sequence) so
    return false;
  }
}

}  // namespace dds
}  // namespace pasillo
