// ND's pocket rule: a blocked scan that is no dead end ahead gets a second ND
// pass on the pocket horizon, then the clear heading nearest the goal
// (nd_pocket.hpp).
#include "core/nav/nd_pocket.hpp"

#include "core/common/math.hpp"
#include "core/nav/clear_heading.hpp"

namespace pasillo {
namespace core {

namespace {

// The reading nearest the heading (angle 0) is inside R, or an error, or the
// heading is unseen: the closure lies across the way ahead. A no-return or a
// reading at or beyond R sees through (a passage narrower than w_req).
bool heading_ray_closed(const ScanView& scan, float radius_m) {
  const float at = -scan.angle_min_rad / scan.angle_increment_rad + 0.5f;
  if (!(at >= 0.0f) || at >= static_cast<float>(scan.count)) return true;
  const float r = scan.range_m[static_cast<size_t>(at)];
  return !(is_inf(r) || r >= radius_m);
}

// The footprint is clear along heading over length_m of the points in
// workspace (ND's obstacle points, which the blocked intervals replace).
bool footprint_clear(const NdConfig& config, NdWorkspace* workspace, size_t points, float heading,
                     float length_m, float max_turn_rad, float* direction) {
  const size_t n = blocked_intervals(workspace->angle_rad, workspace->range_m, points,
                                     0.5f * config.vehicle_diameter_m, length_m);
  const ClearHeading way =
      clear_heading(workspace->angle_rad, workspace->range_m, n, heading, max_turn_rad);
  *direction = way.direction_rad;
  return way.found;
}

}  // namespace

float nd_pocket_horizon_m(const NdConfig& config) {
  return config.security_distance_m + 0.5f * config.required_width_m();
}

Status nd_pocket_retry(const NdConfig& config, const ScanView& scan, float safety_radius_m,
                       float goal_rad, NdState* state, NdWorkspace* workspace, NdResult* out) {
  if (out == nullptr || workspace == nullptr || !out->blocked) return Status::kOk;
  if (!(config.security_distance_m > 0.0f)) return Status::kOk;
  const float horizon = nd_pocket_horizon_m(config);
  float direction = 0.0f;
  if (heading_ray_closed(scan, safety_radius_m) &&
      footprint_clear(config, workspace, out->obstacle_points, 0.0f, horizon, 0.0f, &direction)) {
    return Status::kOk;  // a dead end ahead: stop in front of it
  }
  const Status s = nd_compute(config, scan, horizon, goal_rad, state, workspace, out);
  if (s != Status::kOk) return s;
  out->pocket = !out->blocked;
  if (!out->blocked) return Status::kOk;
  // No gap on the pocket horizon either: the clear heading nearest the goal.
  if (!footprint_clear(config, workspace, out->obstacle_points, out->goal_rad,
                       config.security_distance_m, 0.5f * kPi, &direction)) {
    return Status::kOk;
  }
  out->blocked = false;
  out->pocket = true;
  out->direction_rad = direction;
  out->chosen_point_m = Point2{config.security_distance_m * cos_f(direction),
                               config.security_distance_m * sin_f(direction)};
  return Status::kOk;
}

}  // namespace core
}  // namespace pasillo
