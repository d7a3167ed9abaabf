// decoder_for(): the topic table's generated type for a ROS type name.
#include "components/cli/bag/message_json.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <exception>

#include "components/cli/live/topic_json.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace cli {

MessageDecoder decoder_for(const std::string& ros_type_name) {
  for (const dds::TopicInfo& topic : dds::kTopics) {
    if (ros_type_name != topic.type_name) continue;
    return dds::with_topic(topic, [](auto descriptor) -> MessageDecoder {
      using Descriptor = decltype(descriptor);
      return [](const uint8_t* data, std::size_t size, nlohmann::ordered_json& out) {
        if (size == 0 || size > 0xFFFFFFFFu) return false;
        eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
        std::memcpy(payload.data, data, size);
        payload.length = static_cast<uint32_t>(size);
        typename Descriptor::PubSubType type;
        typename Descriptor::Type message;
        try {
          if (!type.deserialize(&payload, &message)) return false;
        } catch (const std::exception&) {
          return false;  // a sequence longer than the bytes, an allocation refused
        }
        out = to_json(message, NonFinite::kString);
        return true;
      };
    });
  }
  return MessageDecoder();
}

}  // namespace cli
}  // namespace pasillo
