// LogTimeCursor: log-time order, pulled one message at a time (see log_time_cursor.hpp).
#include "components/common/mcap/log_time_cursor.hpp"

#include <algorithm>
#include <utility>

namespace pasillo {
namespace mcap {

bool for_each_message_in_log_time(McapReader& reader, const MessageCallback& callback) {
  const bool chunked =
      reader.has_summary() ? !reader.chunk_indexes().empty() : !reader.scanned_chunks().empty();
  if (chunked) return reader.for_each_message_by_log_time(callback);
  const std::map<uint16_t, Channel>& channels = reader.channels();
  const std::map<uint16_t, Schema>& schemas = reader.schemas();
  for (const RecordedMessage& m : reader.messages(MessageOrder::kLogTime)) {
    MessageRef ref;
    ref.message = MessageView{m.channel_id,   m.sequence,    m.log_time,
                              m.publish_time, m.data.data(), m.data.size()};
    const auto channel = channels.find(m.channel_id);
    if (channel != channels.end()) {
      ref.channel = &channel->second;
      const auto schema = schemas.find(channel->second.schema_id);
      if (schema != schemas.end()) ref.schema = &schema->second;
    }
    ref.chunk_offset = m.chunk_offset;
    ref.record_offset = m.record_offset;
    if (!callback(ref)) return false;
  }
  return true;
}

LogTimeCursor::LogTimeCursor(std::string path, ChannelFilter wanted, std::size_t max_queued)
    : path_(std::move(path)),
      wanted_(std::move(wanted)),
      max_queued_(std::max<std::size_t>(1, max_queued)) {
  start();
}

LogTimeCursor::~LogTimeCursor() {
  stop();
}

void LogTimeCursor::start() {
  done_ = false;
  stopping_ = false;
  thread_ = std::thread([this] { produce(); });
}

void LogTimeCursor::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void LogTimeCursor::produce() {
  McapReader reader;
  if (reader.open(path_)) {
    for_each_message_in_log_time(reader, [this](const MessageRef& ref) {
      const MessageView& m = ref.message;
      if (!wanted_(m.channel_id)) return true;
      RecordedMessage copy{m.channel_id,
                           m.sequence,
                           m.log_time,
                           m.publish_time,
                           Bytes(m.data, m.data + m.size),
                           ref.chunk_offset,
                           ref.record_offset};
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return stopping_ || queue_.size() < max_queued_; });
      if (stopping_) return false;
      queue_.push_back(std::move(copy));
      peak_queued_ = std::max(peak_queued_, queue_.size());
      lock.unlock();
      changed_.notify_all();
      return true;
    });
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
}

const RecordedMessage* LogTimeCursor::peek() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !queue_.empty() || done_; });
  return queue_.empty() ? nullptr : &queue_.front();  // deque: push_back keeps it in place
}

void LogTimeCursor::pop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!queue_.empty()) queue_.pop_front();
  }
  changed_.notify_all();
}

void LogTimeCursor::rewind() {
  stop();
  queue_.clear();
  start();
}

std::size_t LogTimeCursor::peak_queued() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return peak_queued_;
}

}  // namespace mcap
}  // namespace pasillo
