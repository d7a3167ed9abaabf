// decoder_for(): the topic table's generated type for a ROS type name, to JSON.
#include "components/cli/bag/message_json.hpp"

#include "components/cli/live/topic_json.hpp"
#include "components/common/dds/recorded_message.hpp"

namespace pasillo {
namespace cli {

MessageDecoder decoder_for(const std::string& ros_type_name) {
  const dds::TopicInfo* topic = dds::find_topic_of_type(ros_type_name);
  if (topic == nullptr) return MessageDecoder();
  return dds::with_topic(*topic, [](auto descriptor) -> MessageDecoder {
    using Descriptor = decltype(descriptor);
    return [](const uint8_t* data, std::size_t size, nlohmann::ordered_json& out) {
      typename Descriptor::Type message;
      if (!dds::decode_recorded<typename Descriptor::PubSubType>(data, size, &message)) {
        return false;
      }
      out = to_json(message, NonFinite::kString);
      return true;
    };
  });
}

}  // namespace cli
}  // namespace pasillo
