// BagPlayer: a recording's drawable messages through the live handlers (see bag_player.hpp).
#include "components/viewer/bag_player.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <filesystem>

#include "components/viewer/viewed_topics.hpp"

namespace pasillo {
namespace viewer {
namespace {

// The ROS form of a DDS topic name, as `pasillo record` names channels: "rt/scan" -> "/scan".
// (The same rule as cli::ros_topic_name, components/cli/offline/recording.hpp.)
std::string ros_name(const std::string& topic) {
  if (topic.rfind("rt/", 0) == 0) return topic.substr(2);
  return !topic.empty() && topic[0] == '/' ? topic : "/" + topic;
}

// Decodes the recorded CDR bytes (encapsulation header + CDR) with the generated type
// support, as cli::decode_message does; false for bytes it cannot read.
template <class PubSub>
bool decode(const mcap::RecordedMessage& message, typename PubSub::type* out) {
  if (message.data.size() < 4 || message.data.size() > UINT32_MAX) return false;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(message.data.size()));
  std::memcpy(payload.data, message.data.data(), message.data.size());
  payload.length = static_cast<uint32_t>(message.data.size());
  PubSub type;
  try {
    return type.deserialize(&payload, out);
  } catch (...) {  // fastcdr reports some malformed input by exception
    return false;
  }
}

}  // namespace

bool BagPlayer::open(const std::string& path, std::string* error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *error = path + ": no such file";
    return false;
  }
  mcap::McapReader reader;
  if (!reader.open(path)) {
    *error = reader.error();
    return false;
  }
  // The drawable topics: ROS name -> (schema, how a message of it is applied).
  std::map<std::string, std::pair<std::string, Apply>> drawable;
  visit_viewed_topics([&](auto topic, auto handler, bool) {
    using Topic = decltype(topic);
    drawable[ros_name(Topic::name)] = {
        Topic::type_name,
        [handler](const mcap::RecordedMessage& m, SampleTime at, LatestSamples* samples) {
          typename Topic::Type msg;
          if (!decode<typename Topic::PubSubType>(m, &msg)) return false;
          (samples->*handler)(msg, at);
          return true;
        }};
  });
  const std::map<uint16_t, mcap::Schema>& schemas = reader.schemas();
  std::map<uint16_t, std::string> topic_of;
  std::string not_drawn;
  for (const auto& [id, channel] : reader.channels()) {
    const std::string topic = ros_name(channel.topic);
    const auto schema = schemas.find(channel.schema_id);
    const std::string schema_name = schema == schemas.end() ? "" : schema->second.name;
    const auto it = drawable.find(topic);
    if (it != drawable.end() && it->second.first == schema_name) {
      by_channel_[id] = it->second.second;
      topic_of[id] = topic;
    } else {
      not_drawn += (not_drawn.empty() ? "" : ",") + topic;
    }
  }
  std::map<std::string, std::size_t> counts;
  for (mcap::RecordedMessage& m : reader.messages(mcap::MessageOrder::kLogTime)) {
    const auto apply = by_channel_.find(m.channel_id);
    if (apply == by_channel_.end()) continue;
    ++counts[topic_of[m.channel_id]];
    messages_.push_back(Entry{static_cast<int64_t>(m.log_time), &apply->second, std::move(m)});
  }
  unreadable_bytes_ = reader.unreadable_bytes();
  if (messages_.empty()) {
    std::string viewed;
    for (const auto& entry : drawable) viewed += (viewed.empty() ? "" : ",") + entry.first;
    *error = path + ": no messages of a topic the viewer draws (recorded: " +
             (not_drawn.empty() ? std::string("none") : not_drawn) + "; drawn: " + viewed + ")";
    return false;
  }
  const int64_t first = messages_.front().position_ns;
  for (Entry& e : messages_) e.position_ns -= first;
  for (const auto& [topic, n] : counts) {
    summary_ += (summary_.empty() ? "" : " ") + topic + "=" + std::to_string(n);
  }
  if (!not_drawn.empty()) summary_ += " not_drawn=" + not_drawn;
  return true;
}

int64_t BagPlayer::duration_ns() const {
  return messages_.empty() ? 0 : messages_.back().position_ns;
}

void BagPlayer::apply_next(LatestSamples* samples) {
  const Entry& e = messages_[next_++];
  if (!(*e.apply)(e.message, SampleTime(e.position_ns), samples)) ++undecodable_;
}

std::size_t BagPlayer::play_to(int64_t position_ns, LatestSamples* samples) {
  std::size_t applied = 0;
  if (next_ > 0 && messages_[next_ - 1].position_ns > position_ns) {
    samples->clear();
    next_ = 0;
    undecodable_ = 0;
  }
  while (next_ < messages_.size() && messages_[next_].position_ns <= position_ns) {
    apply_next(samples);
    ++applied;
  }
  return applied;
}

std::optional<int64_t> BagPlayer::step(LatestSamples* samples) {
  if (next_ >= messages_.size()) return std::nullopt;
  const int64_t at = messages_[next_].position_ns;
  apply_next(samples);
  return at;
}

}  // namespace viewer
}  // namespace pasillo
