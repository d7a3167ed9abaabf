// The obstacles a ground station shows when it has no scan (thesis 3.3: the
// ground PC displayed "the obstacles being detected"): the nearest usable
// reading inside the safety radius in each of a few equal sectors of the
// scan, so a handful of points outline every obstacle near the vehicle.
#ifndef PASILLO_CORE_NAV_OBSTACLE_SECTORS_HPP
#define PASILLO_CORE_NAV_OBSTACLE_SECTORS_HPP

#include <stddef.h>

#include "core/common/scan.hpp"

namespace pasillo {
namespace core {

/// Splits the scan's readings into `sectors` equal index ranges and writes, in scan
/// order, the point of the nearest usable reading nearer than `radius_m` of each
/// sector that has one (REP-103, robot frame [m]). Returns the points written
/// (<= min(sectors, capacity)); 0 for bad input.
size_t nearest_per_sector(const ScanView& scan, float radius_m, size_t sectors, Point2* out,
                          size_t capacity);

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_OBSTACLE_SECTORS_HPP
