// FrequencyStatus (ROS diagnostic_updater's FrequencyStatus): events counted
// with one atomic add in the hot path; each check snapshots the count into a
// fixed ring, and the rate over a sliding window is judged against an expected
// range with a tolerance: inside OK, outside WARN, no event in the window ERROR.
#ifndef PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_FREQUENCY_STATUS_HPP
#define PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_FREQUENCY_STATUS_HPP

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>

#include "components/common/diagnostics/status_builder.hpp"

namespace pasillo {
namespace diagnostics {

/// The rate a FrequencyStatus expects.
struct FrequencyExpectation {
  double min_hz = 0.0;     ///< lowest OK rate [Hz]
  double max_hz = 1e9;     ///< highest OK rate [Hz]
  double tolerance = 0.1;  ///< OK down to min*(1-tol) and up to max*(1+tol) [-]
  double window_s = 5.0;   ///< sliding window [s]
};

/// A rate judged over a sliding window.
class FrequencyStatus {
 public:
  explicit FrequencyStatus(const FrequencyExpectation& expected = FrequencyExpectation());
  /// One event (any thread, no lock, no allocation).
  void tick() { events_.fetch_add(1, std::memory_order_relaxed); }
  /// Changes the expected range (the laser learns it after connecting).
  void expect(const FrequencyExpectation& expected);
  /// Snapshots the count at now_s [s] and fills level, message and values
  /// ("rate_hz", "expected_min_hz", "expected_max_hz", "events_in_window", "events_total").
  void run(double now_s, StatusBuilder* status);
  /// The last rate measured [Hz] (0 before two snapshots).
  double rate_hz() const { return rate_hz_; }
  /// Events since construction.
  uint64_t total() const { return events_.load(std::memory_order_relaxed); }

 private:
  struct Snapshot {
    double t_s;
    uint64_t events;
  };
  static constexpr std::size_t kCapacity = 256;  // snapshots (25 s at 10 checks a second)

  std::atomic<uint64_t> events_{0};
  std::mutex mutex_;
  FrequencyExpectation expected_;
  std::array<Snapshot, kCapacity> ring_{};
  std::size_t head_ = 0;  // oldest
  std::size_t size_ = 0;
  double rate_hz_ = 0.0;
};

}  // namespace diagnostics
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_FREQUENCY_STATUS_HPP
