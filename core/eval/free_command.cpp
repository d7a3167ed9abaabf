// The free-command share: exact point-to-segment distances, no storage.
#include "core/eval/free_command.hpp"

#include <math.h>

namespace pasillo {
namespace core {

bool ray_is_free(const ScanView& scan, float direction_rad, const FreeCommandConfig& config) {
  const double ux = cos(static_cast<double>(direction_rad));
  const double uy = sin(static_cast<double>(direction_rad));
  const double length = config.ray_length_m;
  const double clearance2 = static_cast<double>(config.clearance_m) * config.clearance_m;
  const double reach = length + config.clearance_m;  // farther readings cannot block
  for (size_t i = 0; i < scan.count; ++i) {
    if (!scan.is_usable(i)) continue;
    const double r = scan.range_m[i];
    if (r > reach) continue;
    const double a = static_cast<double>(scan.angle_at(i));
    const double px = r * cos(a);
    const double py = r * sin(a);
    double t = px * ux + py * uy;  // foot of the point on the ray, clamped to the segment
    t = t < 0.0 ? 0.0 : (t > length ? length : t);
    const double dx = px - t * ux;
    const double dy = py - t * uy;
    if (dx * dx + dy * dy <= clearance2) return false;
  }
  return true;
}

bool scan_counts(const ScanView& scan, const FreeCommandConfig& config) {
  for (size_t i = 0; i < scan.count; ++i) {
    if (scan.is_usable(i) && scan.range_m[i] < config.too_close_m) return false;
  }
  return true;
}

void FreeCommandTally::add(const ScanView& scan, const Command& command,
                           const FreeCommandConfig& config) {
  ++scans;
  if (!scan_counts(scan, config)) return;
  ++counted;
  if (command.blocked) {
    ++blocked;
  } else if (ray_is_free(scan, command.direction_rad, config)) {
    ++free;
  }
}

double FreeCommandTally::share() const {
  return counted == 0 ? 0.0 : static_cast<double>(free) / static_cast<double>(counted);
}

}  // namespace core
}  // namespace pasillo
