// Centred median filter: a sliding sorted window of the valid readings plus
// counts of the invalid classes, O(K) per output.
#include "core/filter/median_filter.hpp"

namespace pasillo {
namespace core {

namespace {

constexpr size_t kMaxWindow = 2u * kMedianMaxHalfWindow + 1u;

// Sorted finite values of the current window and counts of the invalid ones.
struct Window {
  float sorted[kMaxWindow];
  size_t valid;
  size_t no_return;
  size_t error;

  void add(float v) {
    if (is_nan(v)) {
      ++error;
    } else if (is_inf(v)) {
      ++no_return;
    } else {
      size_t i = valid;
      while (i > 0 && sorted[i - 1] > v) {
        sorted[i] = sorted[i - 1];
        --i;
      }
      sorted[i] = v;
      ++valid;
    }
  }

  void remove(float v) {
    if (is_nan(v)) {
      --error;
    } else if (is_inf(v)) {
      --no_return;
    } else {
      size_t i = 0;
      while (i + 1 < valid && sorted[i] != v) ++i;
      for (; i + 1 < valid; ++i) sorted[i] = sorted[i + 1];
      --valid;
    }
  }
};

bool same_reading(float a, float b) {
  if (is_nan(a) || is_nan(b)) return is_nan(a) && is_nan(b);
  return a == b;
}

}  // namespace

namespace {

const ParamEntry kMedianFilterEntries[] = {
    param(PASILLO_PARAM_SLOT(MedianFilterConfig, half_window), "readings",
          counts(0u, kMedianMaxHalfWindow), "K: the median window is 2K+1 neighbouring readings",
          "0 = copy the scan"),
};

}  // namespace

const ParamTable kMedianFilterParams = {"MedianFilterConfig", kMedianFilterEntries, 1u, nullptr};

ConfigCheck MedianFilterConfig::validate() const {
  return params_check(kMedianFilterParams, this);
}

Status median_filter(const ScanView& scan, const MedianFilterConfig& config, float* out,
                     size_t out_capacity, MedianFilterStats* stats) {
  if (!config.validate().is_ok() || out == nullptr || (scan.range_m == nullptr && scan.count > 0)) {
    return Status::kInvalidArgument;
  }
  if (out_capacity < scan.count) return Status::kBufferTooSmall;
  const float* in = scan.range_m;
  const size_t n = scan.count;
  if (n > 0 && out < in + n && in < out + n) return Status::kInvalidArgument;

  const size_t k = config.half_window;
  Window w;
  w.valid = 0;
  w.no_return = 0;
  w.error = 0;
  for (size_t j = 0; j < n && j <= k; ++j) w.add(in[j]);

  MedianFilterStats s{0, 0, 0, 0};
  for (size_t i = 0; i < n; ++i) {
    if (i > 0) {
      // Leave before entering, so the window never holds more than 2K+1.
      if (i > k) w.remove(in[i - k - 1]);
      if (i + k < n) w.add(in[i + k]);
    }
    float v;
    if (w.valid >= w.no_return && w.valid >= w.error) {
      v = w.sorted[(w.valid - 1) / 2];
      ++s.valid;
    } else if (w.no_return >= w.error) {
      v = (is_inf(in[i]) && in[i] < 0.0f) ? in[i] : infinity_f();
      ++s.no_return;
    } else {
      v = quiet_nan_f();
      ++s.error;
    }
    if (!same_reading(v, in[i])) ++s.changed;
    out[i] = v;
  }
  if (stats != nullptr) *stats = s;
  return Status::kOk;
}

}  // namespace core
}  // namespace pasillo
