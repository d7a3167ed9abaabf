// CounterWindow (see counter_window.hpp).
#include "components/common/diagnostics/counter_window.hpp"

namespace pasillo {
namespace diagnostics {

uint64_t CounterWindow::update(double now_s, uint64_t value) {
  if (size_ > 0 && value < ring_[(head_ + size_ - 1) % kCapacity].value) size_ = 0;  // reset
  while (size_ >= 2 && now_s - ring_[(head_ + 1) % kCapacity].t_s >= window_s_) {
    head_ = (head_ + 1) % kCapacity;
    --size_;
  }
  // At most kCapacity / 2 samples per window, so a long window still spans its length.
  const bool keep = size_ == 0 || now_s - ring_[(head_ + size_ - 1) % kCapacity].t_s >=
                                      window_s_ / (kCapacity / 2);
  if (keep) {
    if (size_ == kCapacity) {
      head_ = (head_ + 1) % kCapacity;
      --size_;
    }
    ring_[(head_ + size_) % kCapacity] = Sample{now_s, value};
    ++size_;
  }
  span_s_ = now_s - ring_[head_].t_s;
  return value - ring_[head_].value;
}

}  // namespace diagnostics
}  // namespace pasillo
