// A pasillo recording (MCAP written by `pasillo record`, docs/RECORDING.md) opened
// for the offline tools: its channels found by topic (ROS form "/scan", or the DDS
// name "rt/scan"), its messages in log-time order, and each message's CDR bytes
// (encapsulation header + CDR, as received) decoded with the generated Fast DDS
// type support. No participant is created.
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_RECORDING_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_RECORDING_HPP

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "components/common/mcap/reader.hpp"

namespace pasillo {
namespace cli {

/// True when the file starts with the MCAP magic (0x89 "MCAP0" CR LF).
bool is_mcap_file(const std::string& path);

/// The ROS form of a topic name: "rt/scan" -> "/scan"; "/scan" and "scan" -> "/scan".
/// Inline (stop-gap): pasillo_cli_bag defines the same function, and the two
/// definitions did not link together into `pasillo` (wt-shared removes this one).
inline std::string ros_topic_name(const std::string& topic) {
  if (topic.rfind("rt/", 0) == 0) return topic.substr(2);
  if (!topic.empty() && topic[0] == '/') return topic;
  return "/" + topic;
}

/// The messages of one recording, by ROS topic name, in log-time order.
class Recording {
 public:
  /// Reads the file; false with error() (one line naming the file) when it is not
  /// a readable MCAP file.
  bool open(const std::string& path);
  const std::string& path() const { return path_; }
  const std::string& error() const { return error_; }

  /// The messages recorded on `topic` (any form), in log-time order; empty when none.
  const std::vector<mcap::RecordedMessage>& messages(const std::string& topic) const;
  /// The schema name of `topic`'s channel ("" when the topic was not recorded).
  std::string schema_name(const std::string& topic) const;
  /// The recorded topics (ROS form), comma separated, for error messages.
  std::string topic_list() const;
  /// Bytes at the end of a cut file that could not be read.
  uint64_t unreadable_bytes() const { return unreadable_bytes_; }

 private:
  std::string path_;
  std::string error_;
  std::map<std::string, std::vector<mcap::RecordedMessage>> by_topic_;
  std::map<std::string, std::string> schema_by_topic_;
  uint64_t unreadable_bytes_ = 0;
};

/// Decodes one recorded message with the generated type support `PubSub`
/// (e.g. sensor_msgs::msg::LaserScanPubSubType); false for bytes it cannot read.
template <class PubSub>
bool decode_message(const mcap::RecordedMessage& message, typename PubSub::type* out) {
  if (message.data.size() < 4 || message.data.size() > UINT32_MAX) return false;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(message.data.size()));
  std::memcpy(payload.data, message.data.data(), message.data.size());
  payload.length = static_cast<uint32_t>(message.data.size());
  PubSub type;
  try {
    return type.deserialize(&payload, out);
  } catch (...) {  // fastcdr reports other malformed input (a bad string) by exception
    return false;
  }
}

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_RECORDING_HPP
