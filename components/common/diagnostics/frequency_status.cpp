// FrequencyStatus (see frequency_status.hpp).
#include "components/common/diagnostics/frequency_status.hpp"

#include <cstdio>
#include <string>

namespace pasillo {
namespace diagnostics {

FrequencyStatus::FrequencyStatus(const FrequencyExpectation& expected) : expected_(expected) {}

void FrequencyStatus::expect(const FrequencyExpectation& expected) {
  std::lock_guard<std::mutex> lock(mutex_);
  expected_ = expected;
}

void FrequencyStatus::run(double now_s, StatusBuilder* status) {
  std::lock_guard<std::mutex> lock(mutex_);
  const uint64_t events = events_.load(std::memory_order_relaxed);
  // Drop snapshots older than the window, keeping one at or before its start.
  while (size_ >= 2 && now_s - ring_[(head_ + 1) % kCapacity].t_s >= expected_.window_s) {
    head_ = (head_ + 1) % kCapacity;
    --size_;
  }
  // At most kCapacity / 2 snapshots per window, so a long window still spans its length.
  const bool keep = size_ == 0 || now_s - ring_[(head_ + size_ - 1) % kCapacity].t_s >=
                                      expected_.window_s / (kCapacity / 2);
  if (keep) {
    if (size_ == kCapacity) {
      head_ = (head_ + 1) % kCapacity;
      --size_;
    }
    ring_[(head_ + size_) % kCapacity] = Snapshot{now_s, events};
    ++size_;
  }
  const Snapshot& oldest = ring_[head_];
  const double span_s = now_s - oldest.t_s;
  const uint64_t in_window = events - oldest.events;
  rate_hz_ = span_s > 0.0 ? static_cast<double>(in_window) / span_s : 0.0;
  const double lo = expected_.min_hz * (1.0 - expected_.tolerance);
  const double hi = expected_.max_hz * (1.0 + expected_.tolerance);
  char text[128];
  if (span_s >= expected_.window_s * 0.999 && in_window == 0) {
    std::snprintf(text, sizeof text, "no events for %.1f s", span_s);
    status->summary(Level::kError, text);
  } else if (span_s < expected_.window_s * 0.5) {
    // Too little history to judge a rate: only a silent start is an error (above).
    status->summary(Level::kOk, "measuring");
  } else if (rate_hz_ < lo) {
    std::snprintf(text, sizeof text, "rate too low: %.2f Hz (expected %.2f-%.2f Hz)", rate_hz_,
                  expected_.min_hz, expected_.max_hz);
    status->summary(Level::kWarn, text);
  } else if (rate_hz_ > hi) {
    std::snprintf(text, sizeof text, "rate too high: %.2f Hz (expected %.2f-%.2f Hz)", rate_hz_,
                  expected_.min_hz, expected_.max_hz);
    status->summary(Level::kWarn, text);
  } else {
    std::snprintf(text, sizeof text, "%.2f Hz", rate_hz_);
    status->summary(Level::kOk, text);
  }
  status->add("rate_hz", rate_hz_, 2);
  status->add("expected_min_hz", expected_.min_hz, 2);
  status->add("expected_max_hz", expected_.max_hz, 2);
  status->add("tolerance", expected_.tolerance, 2);
  status->add("window_s", span_s, 1);
  status->add("events_in_window", in_window);
  status->add("events_total", events);
}

}  // namespace diagnostics
}  // namespace pasillo
