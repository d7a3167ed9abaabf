// BagPlayer: a recording (MCAP written by `pasillo record`, docs/RECORDING.md)
// as the viewer's source instead of DDS. The channels of the topics the viewer
// draws (viewed_topics.hpp, ROS names "/scan_filtered", ...; schema = the ROS type)
// are streamed in log-time order (mcap::LogTimeCursor: memory bounded by a chunk and
// a short queue, whatever the flight's length); playing to a position decodes each
// message's CDR bytes (dds::decode_recorded) and hands it, stamped with its log
// time, to the same LatestSamples handler the live DDS reader calls. Going back
// replays from the first message. No participant.
#ifndef PASILLO_COMPONENTS_VIEWER_BAG_PLAYER_HPP
#define PASILLO_COMPONENTS_VIEWER_BAG_PLAYER_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "components/common/mcap/log_time_cursor.hpp"
#include "components/common/mcap/reader.hpp"
#include "components/viewer/latest_samples.hpp"

namespace pasillo {
namespace viewer {

class BagPlayer {
 public:
  BagPlayer() = default;
  BagPlayer(const BagPlayer&) = delete;  // its cursor's thread calls back into it: never moved
  BagPlayer& operator=(const BagPlayer&) = delete;

  /// Reads the file through once (counts, time range); false with *error (one line naming the file)
  /// when it is missing, not MCAP, or holds no message of a drawable topic.
  bool open(const std::string& path, std::string* error);

  /// [ns] from the first drawable message to the last.
  int64_t duration_ns() const;
  /// Drawable messages [messages], and how many are applied now.
  std::size_t size() const { return size_; }
  std::size_t applied() const { return next_; }
  /// Messages whose bytes did not decode (skipped) so far.
  uint64_t undecodable() const { return undecodable_; }
  /// Bytes at the end of a cut file that could not be read (what precedes them plays).
  uint64_t unreadable_bytes() const { return unreadable_bytes_; }
  /// "/scan_filtered=756 /yaw_cmd=1400 ..." (drawn) and the topics not drawn, for the log.
  const std::string& topic_summary() const { return summary_; }

  /// Applies to *samples every message at or before position_ns [ns from the first
  /// message]; a position before the last applied message starts again from nothing
  /// (samples cleared), so any position shows what playing up to it shows. Returns
  /// the number of messages applied.
  std::size_t play_to(int64_t position_ns, LatestSamples* samples);
  /// Applies the next message; its position [ns], none at the end.
  std::optional<int64_t> step(LatestSamples* samples);

 private:
  // Decodes one message and hands it to its handler; false when the bytes are bad.
  using Apply = std::function<bool(const mcap::RecordedMessage&, SampleTime, LatestSamples*)>;
  // The next message's position [ns], none at the end.
  std::optional<int64_t> next_position();
  void apply_next(LatestSamples* samples);

  std::map<uint16_t, Apply> by_channel_;  // read by the cursor's thread: fixed after open()
  std::unique_ptr<mcap::LogTimeCursor> cursor_;
  uint64_t first_log_time_ = 0;
  int64_t duration_ns_ = 0;
  std::size_t size_ = 0;
  std::size_t next_ = 0;
  int64_t last_applied_ns_ = 0;  // position of the last applied message (next_ > 0)
  uint64_t undecodable_ = 0;
  uint64_t unreadable_bytes_ = 0;
  std::string summary_;
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_BAG_PLAYER_HPP
