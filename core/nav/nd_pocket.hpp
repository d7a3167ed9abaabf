// ND when nothing is passable at the safety radius R (docs/ALGORITHMS.md
// section 5, step 11): a dead end ahead, where the pilot must stop, or a
// vehicle inside a closed pocket or before a too-narrow passage, where holding
// the heading helps nobody.
//
// - Pocket horizon: P = Ds + w_req / 2 (security distance plus half the
//   required width; 1.2 m with the defaults), the reach of the low-safety zone.
// - Dead end ahead: the reading along the heading (angle 0) is inside R (the
//   closure lies across the way ahead) and the footprint (radius
//   vehicle_diameter_m / 2) is clear along the heading over P: the closure is
//   still far enough to stop in front of it. ND stays blocked.
// - Otherwise (the heading's footprint meets the closure within P, or the
//   heading sees through a passage narrower than w_req): ND runs again on the
//   horizon P; when no gap fits there either, the heading nearest the goal
//   whose footprint is clear over Ds (within pi/2, the step-10 check).
//   Blocked only when none is.
#ifndef PASILLO_CORE_NAV_ND_POCKET_HPP
#define PASILLO_CORE_NAV_ND_POCKET_HPP

#include "core/common/scan.hpp"
#include "core/common/status.hpp"
#include "core/nav/nd.hpp"

namespace pasillo {
namespace core {

/// The pocket horizon P = security_distance_m + required_width_m / 2 [m].
float nd_pocket_horizon_m(const NdConfig& config);

/// Called after nd_compute reported *out blocked at R = safety_radius_m [m]:
/// unless the scan is a dead end ahead (or Ds is 0), re-runs nd_compute on the
/// pocket horizon into *out, then falls back to the nearest clear heading;
/// sets NdResult::pocket when either gave a direction. Uses (and overwrites)
/// workspace's points.
Status nd_pocket_retry(const NdConfig& config, const ScanView& scan, float safety_radius_m,
                       float goal_rad, NdState* state, NdWorkspace* workspace, NdResult* out);

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_ND_POCKET_HPP
