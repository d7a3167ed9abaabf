// ND when nothing is passable at the safety radius R (docs/ALGORITHMS.md
// section 5, step 11): a dead end seen ahead, or a vehicle already inside a
// closed pocket.
//
// - Pocket horizon: P = Ds + w_req / 2 (security distance plus the half
//   required width; 1.2 m with the defaults), the reach of the low-safety push.
// - Dead end ahead: the heading (0) leaves the footprint (radius
//   vehicle_diameter_m / 2) clear over P. The closure is still far enough ahead
//   for the pilot to stop in front of it: ND stays blocked.
// - Inside a pocket: the heading is not clear over P (the vehicle was driven
//   or drifted in, or turned in place): holding it flies into the closure, so
//   ND runs again on the horizon P and its direction is used when a gap fits.
#ifndef PASILLO_CORE_NAV_ND_POCKET_HPP
#define PASILLO_CORE_NAV_ND_POCKET_HPP

#include "core/common/scan.hpp"
#include "core/common/status.hpp"
#include "core/nav/nd.hpp"

namespace pasillo {
namespace core {

/// The pocket horizon P = security_distance_m + required_width_m / 2 [m].
float nd_pocket_horizon_m(const NdConfig& config);

/// Called after nd_compute reported *out blocked at R: when the heading is not
/// clear over the pocket horizon and the config has a security distance,
/// re-runs nd_compute on that horizon into *out (NdResult::pocket set when it
/// found a gap). Leaves *out blocked otherwise. Uses workspace's points.
Status nd_pocket_retry(const NdConfig& config, const ScanView& scan, float goal_rad, NdState* state,
                       NdWorkspace* workspace, NdResult* out);

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_ND_POCKET_HPP
