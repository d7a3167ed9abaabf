// LatencyWindow (see latency_window.hpp).
#include "components/common/diagnostics/latency_window.hpp"

#include <algorithm>
#include <cmath>

namespace pasillo {
namespace diagnostics {

void LatencyWindow::record(uint32_t us) {
  std::lock_guard<std::mutex> lock(mutex_);
  ring_[next_] = us;
  next_ = (next_ + 1) % kCapacity;
  if (size_ < kCapacity) ++size_;
}

LatencyPercentiles LatencyWindow::percentiles() const {
  std::array<uint32_t, kCapacity> copy;
  std::size_t n = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    n = size_;
    std::copy(ring_.begin(), ring_.begin() + static_cast<std::ptrdiff_t>(n), copy.begin());
  }
  LatencyPercentiles p;
  p.samples = n;
  if (n == 0) return p;
  auto rank = [&](double q) {
    const auto r = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
    const std::size_t k = std::min(n - 1, r > 0 ? r - 1 : 0);
    std::nth_element(copy.begin(), copy.begin() + static_cast<std::ptrdiff_t>(k),
                     copy.begin() + static_cast<std::ptrdiff_t>(n));
    return copy[k];
  };
  p.p50_us = rank(0.5);
  p.p99_us = rank(0.99);
  p.max_us = *std::max_element(copy.begin(), copy.begin() + static_cast<std::ptrdiff_t>(n));
  return p;
}

}  // namespace diagnostics
}  // namespace pasillo
