// Playing a recording (pasillo-viewer --bag): the keys (pause, one message
// forward, seek -5 / +5 s, rate halved / doubled) and the playback clock they
// act on: a position in the recording [ns from its first message], a rate and
// a pause. Free of DDS and OpenCV, so that it is unit-tested.
#ifndef PASILLO_COMPONENTS_VIEWER_BAG_CONTROL_HPP
#define PASILLO_COMPONENTS_VIEWER_BAG_CONTROL_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace pasillo {
namespace viewer {

/// What a key does to the playback of a recording.
enum class BagKey : uint8_t {
  kNone = 0,     ///< not a playback key (the viewer's other keys may take it)
  kPause,        ///< space: pause / resume
  kStep,         ///< '.': pause and apply the next message
  kSeekBack,     ///< '[' or ',': kSeekStepS back
  kSeekForward,  ///< ']': kSeekStepS forward
  kSlower,       ///< '-': rate halved
  kFaster,       ///< '+' or '=': rate doubled
};

constexpr double kSeekStepS = 5.0;        ///< [s] a seek key's jump
constexpr double kMinBagRate = 1.0 / 64;  ///< [-] slowest rate the keys and --bag-rate give
constexpr double kMaxBagRate = 64.0;      ///< [-] fastest

/// The playback key of a key code as cv::waitKey returns it (-1: none).
BagKey bag_key(int key);
/// One line per key of a recording's window (the playback keys, snapshot, quit).
std::vector<std::string> bag_key_help();

/// Position, rate and pause of a recording's playback.
class PlaybackClock {
 public:
  /// duration_ns: first to last message; start_ns and rate are clamped into range.
  PlaybackClock(int64_t duration_ns, int64_t start_ns, double rate);

  int64_t position_ns() const { return position_ns_; }
  int64_t duration_ns() const { return duration_ns_; }
  double rate() const { return rate_; }
  bool paused() const { return paused_; }
  bool at_end() const { return position_ns_ >= duration_ns_; }

  /// Moves on by wall_ns of playing time times the rate (nothing when paused); stops at
  /// the end.
  void advance(int64_t wall_ns);
  /// Moves to position_ns, clamped to the recording.
  void seek_to(int64_t position_ns);
  /// What a playback key does (kStep only pauses: the caller applies the next message).
  void apply(BagKey key);
  void set_paused(bool paused) { paused_ = paused; }

 private:
  int64_t duration_ns_;
  int64_t position_ns_;
  double rate_;
  bool paused_ = false;
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_BAG_CONTROL_HPP
