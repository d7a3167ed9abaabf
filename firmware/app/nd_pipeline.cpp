// ND pipeline: core::Navigator::step's kNd path, step for step.
#include "firmware/app/nd_pipeline.hpp"

#include "core/common/math.hpp"

namespace pasillo {
namespace firmware {

NdPipeline::NdPipeline(const core::NavigatorConfig& config, core::NdWorkspace& workspace)
    : config_(config),
      config_ok_(config.validate().is_ok() && config.method == core::Method::kNd),
      ws_(&workspace),
      yaw_(config.yaw),
      nd_state_() {
  nd_state_.reset();
}

void NdPipeline::reset() {
  yaw_.reset();
  nd_state_.reset();
}

core::Status NdPipeline::step(const core::ScanView& scan, float dt_s, NdStepResult* out) {
  using core::Situation;
  if (out == nullptr) return core::Status::kInvalidArgument;
  out->yaw_rad = 0.0f;
  out->target_yaw_rad = 0.0f;
  out->situation = Situation::kNoValidData;
  out->obstacle_in_safety_radius = false;
  out->nearest_m = core::infinity_f();
  out->nd.gap_count = 0;
  out->nd.chosen = -1;
  out->nd.obstacle_in_radius = false;
  out->nd.blocked = false;
  if (!config_ok_ || !core::is_finite(dt_s) || dt_s <= 0.0f ||
      scan.count > core::kMaxScanReadings || (scan.range_m == nullptr && scan.count > 0)) {
    return core::Status::kInvalidArgument;
  }
  const core::Status axis_status =
      core::compute_principal_axis(config_.axis, scan, 0.0f, &out->axis);
  if (axis_status == core::Status::kInvalidArgument) return axis_status;

  const float radius = config_.safety_radius_m;
  float nearest = core::infinity_f();
  for (size_t i = 0; i < scan.count; ++i) {
    const float r = scan.range_m[i];
    if (r >= scan.range_min_m && r <= scan.range_max_m && r < nearest) nearest = r;
  }
  out->nearest_m = nearest;
  out->obstacle_in_safety_radius = nearest < radius;
  if (!out->axis.valid) {
    nd_state_.reset();
    out->situation = Situation::kNoValidData;
    out->yaw_rad = yaw_.hold();
    return core::Status::kOk;
  }
  const float goal = out->axis.angle_rad;
  float target = goal;
  Situation situation = Situation::kFree;
  const core::Status s =
      core::nd_compute(config_.nd, scan, radius, goal, &nd_state_, ws_, &out->nd);
  if (s != core::Status::kOk) return s;
  if (out->nd.blocked) {
    situation = Situation::kBlocked;
  } else if (out->nd.obstacle_in_radius) {
    situation = Situation::kGap;
    target = out->nd.direction_rad;
  }
  out->situation = situation;
  if (situation == Situation::kBlocked) {
    out->target_yaw_rad = 0.0f;
    out->yaw_rad = yaw_.hold();
  } else {
    out->target_yaw_rad = target;
    out->yaw_rad = yaw_.update(target, dt_s);
  }
  return core::Status::kOk;
}

}  // namespace firmware
}  // namespace pasillo
