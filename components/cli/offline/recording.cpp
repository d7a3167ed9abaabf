// Recording: an MCAP file's messages grouped by ROS topic name (see recording.hpp).
#include "components/cli/offline/recording.hpp"

#include <fstream>

namespace pasillo {
namespace cli {

bool is_mcap_file(const std::string& path) {
  static const char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  return in.read(head, sizeof head) && std::memcmp(head, kMagic, sizeof head) == 0;
}

bool Recording::open(const std::string& path) {
  path_ = path;
  mcap::McapReader reader;
  if (!reader.open(path)) {
    error_ = reader.error();
    return false;
  }
  std::map<uint16_t, std::string> topic_of;
  const std::map<uint16_t, mcap::Schema>& schemas = reader.schemas();
  for (const auto& [id, channel] : reader.channels()) {
    const std::string topic = ros_topic_name(channel.topic);
    topic_of[id] = topic;
    const auto schema = schemas.find(channel.schema_id);
    schema_by_topic_[topic] = schema == schemas.end() ? "" : schema->second.name;
  }
  for (mcap::RecordedMessage& m : reader.messages(mcap::MessageOrder::kLogTime)) {
    const auto topic = topic_of.find(m.channel_id);
    if (topic != topic_of.end()) by_topic_[topic->second].push_back(std::move(m));
  }
  unreadable_bytes_ = reader.unreadable_bytes();
  return true;
}

const std::vector<mcap::RecordedMessage>& Recording::messages(const std::string& topic) const {
  static const std::vector<mcap::RecordedMessage> kNone;
  const auto it = by_topic_.find(ros_topic_name(topic));
  return it == by_topic_.end() ? kNone : it->second;
}

std::string Recording::schema_name(const std::string& topic) const {
  const auto it = schema_by_topic_.find(ros_topic_name(topic));
  return it == schema_by_topic_.end() ? "" : it->second;
}

std::string Recording::topic_list() const {
  std::string list;
  for (const auto& [topic, schema] : schema_by_topic_) list += (list.empty() ? "" : ", ") + topic;
  return list.empty() ? "none" : list;
}

}  // namespace cli
}  // namespace pasillo
