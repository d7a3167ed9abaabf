// Centred median filter of window 2K+1 over neighbouring scan readings
// (thesis 5.3.1.1), with REP-117 invalid readings resolved by majority vote.
#ifndef PASILLO_CORE_FILTER_MEDIAN_FILTER_HPP
#define PASILLO_CORE_FILTER_MEDIAN_FILTER_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/params.hpp"
#include "core/common/scan.hpp"
#include "core/common/status.hpp"

namespace pasillo {
namespace core {

/// Largest half window K the filter accepts [readings].
constexpr uint16_t kMedianMaxHalfWindow = 15;

/// Median filter parameters.
///
/// Output i is computed from inputs i-K..i+K (centred, no index offset), the
/// window clipped to the scan at both ends. Each window votes among three
/// classes: valid (finite), no return (+/-inf) and error (NaN). The class with
/// most members wins; valid wins every tie, and no return beats error on a
/// tie. When valid wins, the output is the lower median of the window's
/// finite values (rank (n-1)/2 of n sorted values, so always a value that was
/// measured); when no return wins it is +inf (-inf is kept if the centre
/// reading is -inf); when error wins it is NaN. Finite values are not
/// range-checked here: consumers apply range_min_m/range_max_m.
struct MedianFilterConfig {
  uint16_t half_window = 2;  ///< K [readings] (0 copies the scan); range: kMedianFilterParams

  /// Ok, or the offending field and why: kMedianFilterParams' check.
  ConfigCheck validate() const;
};

/// The description of MedianFilterConfig (median_filter.cpp).
extern const ParamTable kMedianFilterParams;

/// Counts of one filter call, for logs and telemetry.
struct MedianFilterStats {
  size_t changed;    ///< outputs that differ from their input reading
  size_t valid;      ///< outputs that are finite
  size_t no_return;  ///< outputs that are +/-inf
  size_t error;      ///< outputs that are NaN
};

/// Filters scan.range_m into out[0..scan.count) (not in place).
/// Returns kInvalidArgument for a bad config, null pointers or out aliasing the
/// input, kBufferTooSmall when out_capacity < scan.count; stats may be null.
Status median_filter(const ScanView& scan, const MedianFilterConfig& config, float* out,
                     size_t out_capacity, MedianFilterStats* stats = nullptr);

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_FILTER_MEDIAN_FILTER_HPP
