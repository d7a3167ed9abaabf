// Look-ups in the topic table (see topics.hpp).
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace dds {

const TopicInfo* find_topic(const std::string& name) {
  for (const TopicInfo& topic : kTopics) {
    if (name == topic.name) return &topic;
  }
  return nullptr;
}

std::string known_topic_names() {
  std::string names;
  for (const TopicInfo& topic : kTopics) {
    if (!names.empty()) names += ", ";
    names += topic.name;
  }
  return names;
}

}  // namespace dds
}  // namespace pasillo
