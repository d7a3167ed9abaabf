// ND's pocket rule: a blocked scan whose heading is not clear over the pocket
// horizon gets a second ND pass on that horizon (nd_pocket.hpp).
#include "core/nav/nd_pocket.hpp"

#include "core/nav/clear_heading.hpp"

namespace pasillo {
namespace core {

float nd_pocket_horizon_m(const NdConfig& config) {
  return config.security_distance_m + 0.5f * config.required_width_m();
}

Status nd_pocket_retry(const NdConfig& config, const ScanView& scan, float goal_rad, NdState* state,
                       NdWorkspace* workspace, NdResult* out) {
  if (out == nullptr || workspace == nullptr || !out->blocked) return Status::kOk;
  if (!(config.security_distance_m > 0.0f)) return Status::kOk;
  const float horizon = nd_pocket_horizon_m(config);
  // ND is done with its points: the blocked intervals replace them.
  const size_t n = blocked_intervals(workspace->angle_rad, workspace->range_m, out->obstacle_points,
                                     0.5f * config.vehicle_diameter_m, horizon);
  const ClearHeading ahead = clear_heading(workspace->angle_rad, workspace->range_m, n, 0.0f, 0.0f);
  if (ahead.was_clear) return Status::kOk;  // a dead end ahead: stop in front of it
  const Status s = nd_compute(config, scan, horizon, goal_rad, state, workspace, out);
  if (s != Status::kOk) return s;
  out->pocket = !out->blocked;
  return Status::kOk;
}

}  // namespace core
}  // namespace pasillo
