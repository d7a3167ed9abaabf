// Nearest reading inside the radius per scan sector.
#include "core/nav/obstacle_sectors.hpp"

#include "core/common/math.hpp"

namespace pasillo {
namespace core {

size_t nearest_per_sector(const ScanView& scan, float radius_m, size_t sectors, Point2* out,
                          size_t capacity) {
  if (out == nullptr || sectors == 0u || scan.count == 0u || scan.range_m == nullptr ||
      !is_finite(radius_m) || !(radius_m > 0.0f)) {
    return 0u;
  }
  size_t written = 0u;
  for (size_t s = 0; s < sectors && written < capacity; ++s) {
    const size_t begin = s * scan.count / sectors;
    const size_t end = (s + 1u) * scan.count / sectors;
    size_t best = end;
    float best_r = radius_m;
    for (size_t i = begin; i < end; ++i) {
      const float r = scan.range_m[i];
      if (r >= scan.range_min_m && r <= scan.range_max_m && r < best_r) {
        best_r = r;
        best = i;
      }
    }
    if (best == end) continue;
    const float a = scan.angle_min_rad + static_cast<float>(best) * scan.angle_increment_rad;
    out[written].x = best_r * cos_f(a);
    out[written].y = best_r * sin_f(a);
    ++written;
  }
  return written;
}

}  // namespace core
}  // namespace pasillo
