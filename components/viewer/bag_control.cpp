// Playback keys and clock of a recording (see bag_control.hpp).
#include "components/viewer/bag_control.hpp"

#include <algorithm>
#include <cmath>

namespace pasillo {
namespace viewer {

BagKey bag_key(int key) {
  if (key < 0) return BagKey::kNone;
  switch (key & 0xFF) {
    case ' ': return BagKey::kPause;
    case '.': return BagKey::kStep;
    case '[':
    case ',': return BagKey::kSeekBack;
    case ']': return BagKey::kSeekForward;
    case '-': return BagKey::kSlower;
    case '+':
    case '=': return BagKey::kFaster;
    default: return BagKey::kNone;
  }
}

std::vector<std::string> bag_key_help() {
  return {"space      pause / resume",
          ".          one message forward",
          "[ / ]      seek 5 s back / forward",
          "- / +      rate halved / doubled",
          "p          snapshot now (--snapshot)",
          "q, Esc     quit"};
}

PlaybackClock::PlaybackClock(int64_t duration_ns, int64_t start_ns, double rate)
    : duration_ns_(std::max<int64_t>(0, duration_ns)),
      position_ns_(std::clamp<int64_t>(start_ns, 0, duration_ns_)),
      rate_(std::clamp(rate, kMinBagRate, kMaxBagRate)) {}

void PlaybackClock::advance(int64_t wall_ns) {
  if (paused_ || wall_ns <= 0) return;
  seek_to(position_ns_ + std::llround(static_cast<double>(wall_ns) * rate_));
}

void PlaybackClock::seek_to(int64_t position_ns) {
  position_ns_ = std::clamp<int64_t>(position_ns, 0, duration_ns_);
}

void PlaybackClock::apply(BagKey key) {
  const int64_t step = std::llround(kSeekStepS * 1e9);
  switch (key) {
    case BagKey::kNone: break;
    case BagKey::kPause: paused_ = !paused_; break;
    case BagKey::kStep: paused_ = true; break;
    case BagKey::kSeekBack: seek_to(position_ns_ - step); break;
    case BagKey::kSeekForward: seek_to(position_ns_ + step); break;
    case BagKey::kSlower: rate_ = std::max(kMinBagRate, rate_ / 2.0); break;
    case BagKey::kFaster: rate_ = std::min(kMaxBagRate, rate_ * 2.0); break;
  }
}

}  // namespace viewer
}  // namespace pasillo
