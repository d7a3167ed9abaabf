// The scan as every core algorithm sees it: ranges in metres with REP-117
// invalid values (+inf no return, NaN sensor error), equally spaced angles.
#ifndef PASILLO_CORE_COMMON_SCAN_HPP
#define PASILLO_CORE_COMMON_SCAN_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/math.hpp"

namespace pasillo {
namespace core {

/// Largest scan the fixed-capacity workspaces hold [readings]; a build for one
/// sensor may define PASILLO_MAX_SCAN_READINGS smaller (the firmware: 682).
#ifndef PASILLO_MAX_SCAN_READINGS
#define PASILLO_MAX_SCAN_READINGS 2880
#endif
constexpr size_t kMaxScanReadings = PASILLO_MAX_SCAN_READINGS;

/// A planar point in the robot frame (REP-103: x forward, y left) [m].
struct Point2 {
  float x;
  float y;
};

/// What a single reading means.
enum class ReadingKind : uint8_t { kValid = 0, kNoReturn = 1, kError = 2 };

/// Classifies a range per REP-117: NaN error, +inf no return, else valid.
inline ReadingKind classify_range(float range_m) {
  if (is_nan(range_m)) return ReadingKind::kError;
  if (is_inf(range_m)) return ReadingKind::kNoReturn;
  return ReadingKind::kValid;
}

/// Non-owning view of one scan; the caller owns `range_m`.
struct ScanView {
  const float* range_m;       ///< [m] count readings, REP-117 invalid values
  size_t count;               ///< number of readings
  float angle_min_rad;        ///< angle of reading 0 [rad], CCW positive
  float angle_increment_rad;  ///< angle between readings [rad]
  float range_min_m;          ///< smallest valid range [m]
  float range_max_m;          ///< largest valid range [m]

  /// Angle of reading i [rad].
  float angle_at(size_t i) const {
    return angle_min_rad + static_cast<float>(i) * angle_increment_rad;
  }
  /// Angle of the last reading [rad].
  float angle_max_rad() const { return count == 0 ? angle_min_rad : angle_at(count - 1); }
  /// True when reading i is a usable distance inside [range_min_m, range_max_m].
  bool is_usable(size_t i) const {
    const float r = range_m[i];
    return classify_range(r) == ReadingKind::kValid && r >= range_min_m && r <= range_max_m;
  }
};

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_COMMON_SCAN_HPP
