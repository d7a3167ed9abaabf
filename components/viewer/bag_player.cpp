// BagPlayer: a recording's drawable messages through the live handlers (see bag_player.hpp).
#include "components/viewer/bag_player.hpp"

#include <filesystem>

#include "components/common/dds/recorded_message.hpp"
#include "components/viewer/viewed_topics.hpp"

namespace pasillo {
namespace viewer {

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
    drawable[dds::recorded_topic_name(Topic::name)] = {
        Topic::type_name,
        [handler](const mcap::RecordedMessage& m, SampleTime at, LatestSamples* samples) {
          typename Topic::Type msg;
          if (!dds::decode_recorded<typename Topic::PubSubType>(m, &msg)) return false;
          (samples->*handler)(msg, at);
          return true;
        }};
  });
  const std::map<uint16_t, mcap::Schema>& schemas = reader.schemas();
  std::map<uint16_t, std::string> topic_of;
  std::string not_drawn;
  for (const auto& [id, channel] : reader.channels()) {
    const std::string topic = dds::recorded_topic_name(channel.topic);
    const auto it = drawable.find(topic);
    if (it != drawable.end() && it->second.first == dds::channel_schema_name(schemas, channel)) {
      by_channel_[id] = it->second.second;
      topic_of[id] = topic;
    } else {
      not_drawn += (not_drawn.empty() ? "" : ",") + topic;
    }
  }
  // One pass for the counts and the time range; playing streams the file again.
  std::map<std::string, std::size_t> counts;
  uint64_t last_log_time = 0;
  mcap::for_each_message_in_log_time(reader, [&](const mcap::MessageRef& ref) {
    const uint16_t channel = ref.message.channel_id;
    if (by_channel_.count(channel) == 0) return true;
    ++counts[topic_of[channel]];
    if (size_++ == 0) first_log_time_ = ref.message.log_time;
    last_log_time = ref.message.log_time;
    return true;
  });
  unreadable_bytes_ = reader.unreadable_bytes();
  if (size_ == 0) {
    std::string viewed;
    for (const auto& entry : drawable) viewed += (viewed.empty() ? "" : ",") + entry.first;
    *error = path + ": no messages of a topic the viewer draws (recorded: " +
             (not_drawn.empty() ? std::string("none") : not_drawn) + "; drawn: " + viewed + ")";
    return false;
  }
  duration_ns_ = static_cast<int64_t>(last_log_time - first_log_time_);
  for (const auto& [topic, n] : counts) {
    summary_ += (summary_.empty() ? "" : " ") + topic + "=" + std::to_string(n);
  }
  if (!not_drawn.empty()) summary_ += " not_drawn=" + not_drawn;
  cursor_ = std::make_unique<mcap::LogTimeCursor>(
      path, [this](uint16_t channel) { return by_channel_.count(channel) > 0; });
  return true;
}

int64_t BagPlayer::duration_ns() const {
  return duration_ns_;
}

std::optional<int64_t> BagPlayer::next_position() {
  const mcap::RecordedMessage* m = cursor_ ? cursor_->peek() : nullptr;
  if (m == nullptr) return std::nullopt;
  return static_cast<int64_t>(m->log_time - first_log_time_);
}

void BagPlayer::apply_next(LatestSamples* samples) {
  const mcap::RecordedMessage* m = cursor_->peek();
  last_applied_ns_ = static_cast<int64_t>(m->log_time - first_log_time_);
  if (!by_channel_.at(m->channel_id)(*m, SampleTime(last_applied_ns_), samples)) ++undecodable_;
  cursor_->pop();
  ++next_;
}

std::size_t BagPlayer::play_to(int64_t position_ns, LatestSamples* samples) {
  std::size_t applied = 0;
  if (next_ > 0 && last_applied_ns_ > position_ns) {
    samples->clear();
    cursor_->rewind();
    next_ = 0;
    undecodable_ = 0;
  }
  for (auto at = next_position(); at && *at <= position_ns; at = next_position()) {
    apply_next(samples);
    ++applied;
  }
  return applied;
}

std::optional<int64_t> BagPlayer::step(LatestSamples* samples) {
  const std::optional<int64_t> at = next_position();
  if (at) apply_next(samples);
  return at;
}

}  // namespace viewer
}  // namespace pasillo
