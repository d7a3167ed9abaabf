// CounterWindow: how much a monotonic counter grew over a sliding window, from
// the values it had at each diagnostics check (a fixed ring, no allocation).
// For "bad frames in the last 5 s", "heartbeats unanswered in the last 10 s".
#ifndef PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_COUNTER_WINDOW_HPP
#define PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_COUNTER_WINDOW_HPP

#include <array>
#include <cstddef>
#include <cstdint>

namespace pasillo {
namespace diagnostics {

/// The growth of one counter over the last window_s seconds.
class CounterWindow {
 public:
  /// window_s: the window [s].
  explicit CounterWindow(double window_s = 5.0) : window_s_(window_s) {}
  /// Records `value` at now_s [s] and returns its growth since the oldest value kept in
  /// the window (0 on the first call; a counter that went back restarts the window).
  uint64_t update(double now_s, uint64_t value);
  /// Time the last update's growth was measured over [s].
  double span_s() const { return span_s_; }

 private:
  struct Sample {
    double t_s;
    uint64_t value;
  };
  static constexpr std::size_t kCapacity = 256;
  double window_s_;
  std::array<Sample, kCapacity> ring_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  double span_s_ = 0.0;
};

}  // namespace diagnostics
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_COUNTER_WINDOW_HPP
