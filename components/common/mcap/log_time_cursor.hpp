// LogTimeCursor: a recording's messages one at a time, in log-time order, for a
// reader that pulls (the viewer's playback, frame by frame) rather than being
// called back. A thread of its own streams McapReader::for_each_message_by_log_time
// into a queue of at most `max_queued` messages, so memory stays bounded by the
// reader's chunk buffers and that queue, whatever the file's length. rewind()
// starts again from the first message (a new pass over the file). A file without
// chunks is read whole (for_each_message_in_log_time).
#ifndef PASILLO_COMPONENTS_COMMON_MCAP_LOG_TIME_CURSOR_HPP
#define PASILLO_COMPONENTS_COMMON_MCAP_LOG_TIME_CURSOR_HPP

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "components/common/mcap/reader.hpp"

namespace pasillo {
namespace mcap {

/// McapReader::for_each_message_by_log_time (streaming, one chunk at a time), except
/// for a file without chunks (rosbag2's unchunked "fastwrite" preset: every message
/// outside chunks, which the merge does not give): its messages are read into
/// memory and sorted, as messages(kLogTime). False when the callback stopped it.
bool for_each_message_in_log_time(McapReader& reader, const MessageCallback& callback);

class LogTimeCursor {
 public:
  /// Which channels' messages are wanted (called from the cursor's thread).
  using ChannelFilter = std::function<bool(uint16_t channel_id)>;

  /// Starts streaming `path` (opened again by the cursor's own reader).
  LogTimeCursor(std::string path, ChannelFilter wanted, std::size_t max_queued = 256);
  ~LogTimeCursor();
  LogTimeCursor(const LogTimeCursor&) = delete;
  LogTimeCursor& operator=(const LogTimeCursor&) = delete;

  /// The next message (waits for it); null at the end of the file. Valid until pop().
  const RecordedMessage* peek();
  /// Drops the message peek() gave.
  void pop();
  /// Starts again from the first message.
  void rewind();
  /// [messages] the most the queue held at once.
  std::size_t peak_queued() const;

 private:
  void start();
  void stop();
  void produce();

  const std::string path_;
  const ChannelFilter wanted_;
  const std::size_t max_queued_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<RecordedMessage> queue_;
  bool done_ = false;      // the pass reached the end of the file
  bool stopping_ = false;  // the pass is to end now
  std::size_t peak_queued_ = 0;
  std::thread thread_;
};

}  // namespace mcap
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_MCAP_LOG_TIME_CURSOR_HPP
