// LatencyWindow: the last kCapacity compute times in a fixed ring (one lock and
// one store per sample, no allocation), and their percentiles for the
// diagnostics task (which copies the ring and partially sorts the copy).
#ifndef PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_LATENCY_WINDOW_HPP
#define PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_LATENCY_WINDOW_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>

namespace pasillo {
namespace diagnostics {

/// Percentiles of the latest samples [us].
struct LatencyPercentiles {
  std::size_t samples = 0;  ///< samples they are taken over
  uint32_t p50_us = 0;      ///< median [us]
  uint32_t p99_us = 0;      ///< 99th percentile [us]
  uint32_t max_us = 0;      ///< largest [us]
};

/// The latest compute times.
class LatencyWindow {
 public:
  /// Samples kept: 25.6 s of scans at 10 Hz.
  static constexpr std::size_t kCapacity = 256;
  /// Records one duration [us] (any thread).
  void record(uint32_t us);
  /// Percentiles over the samples kept (nearest rank).
  LatencyPercentiles percentiles() const;

 private:
  mutable std::mutex mutex_;
  std::array<uint32_t, kCapacity> ring_{};
  std::size_t next_ = 0;
  std::size_t size_ = 0;
};

}  // namespace diagnostics
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_LATENCY_WINDOW_HPP
