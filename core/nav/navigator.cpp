// Navigator facade: axis, then the method's direction when an obstacle is
// inside the safety radius, then the yaw set-point shaping.
#include "core/nav/navigator.hpp"

#include "core/common/math.hpp"
#include "core/nav/clear_heading.hpp"
#include "core/nav/nd_pocket.hpp"

namespace pasillo {
namespace core {

namespace {

bool equals(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

bool method_known(Method m) {
  return m == Method::kAxis || m == Method::kPotential || m == Method::kNd;
}

}  // namespace

const char* situation_name(Situation situation) {
  switch (situation) {
    case Situation::kFree: return "free";
    case Situation::kAvoiding: return "avoiding";
    case Situation::kGap: return "gap";
    case Situation::kBlocked: return "blocked";
    case Situation::kLocalMinimum: return "local_minimum";
    case Situation::kNoValidData: return "no_valid_data";
  }
  return "unknown";
}

// The names are the choices of kNavigatorParams' method (nav_params.cpp), written once.
const char* method_name(Method method) {
  const ParamEntry* e = param_find(kNavigatorParams, "method", nullptr);
  const char* name = e != nullptr ? param_choice_name(*e, static_cast<uint32_t>(method)) : nullptr;
  return name != nullptr ? name : "unknown";
}

bool parse_method(const char* text, Method* method) {
  if (text == nullptr || method == nullptr) return false;
  const ParamEntry* e = param_find(kNavigatorParams, "method", nullptr);
  for (uint8_t i = 0; e != nullptr && i < e->choice_count; ++i) {
    if (equals(text, e->choices[i].name)) {
      *method = static_cast<Method>(e->choices[i].value);
      return true;
    }
  }
  return false;
}

ConfigCheck NavigatorConfig::validate() const {
  return params_check(kNavigatorParams, this);
}

Navigator::Navigator(const NavigatorConfig& config, NavigatorWorkspace& workspace)
    : Navigator(config, workspace.nd, &workspace.potential) {}

Navigator::Navigator(const NavigatorConfig& config, NdWorkspace& nd, PotentialWorkspace* field)
    : config_(config),
      config_ok_(config.validate().is_ok()),
      nd_ws_(&nd),
      field_(config.potential, field),
      yaw_(config.yaw),
      nd_state_{false, 0.0f},
      drift_(config.drift) {
  nd.drift.count = 0;
}

Status Navigator::set_method(Method method) {
  if (!method_known(method)) return Status::kInvalidArgument;
  config_.method = method;
  nd_state_.reset();
  return Status::kOk;
}

Status Navigator::set_config(const NavigatorConfig& config) {
  if (!config.validate().is_ok()) return Status::kInvalidArgument;
  if (field_.set_config(config.potential) != Status::kOk) return Status::kInvalidArgument;
  if (yaw_.set_config(config.yaw) != Status::kOk) return Status::kInvalidArgument;
  if (config.method != config_.method) nd_state_.reset();
  drift_.configure(config.drift);  // keeps the velocity estimate
  config_ = config;
  config_ok_ = true;
  return Status::kOk;
}

void Navigator::reset() {
  yaw_.reset();
  nd_state_.reset();
  drift_.reset();
}

Status Navigator::step(const ScanView& scan, float dt_s, NavResult* out) {
  if (out == nullptr) return Status::kInvalidArgument;
  out->yaw_rad = 0.0f;
  out->target_yaw_rad = 0.0f;
  out->situation = Situation::kNoValidData;
  out->method = config_.method;
  out->obstacle_in_safety_radius = false;
  out->nearest_m = infinity_f();
  out->nd.gap_count = 0;
  out->nd.chosen = -1;
  out->nd.obstacle_in_radius = false;
  out->nd.blocked = false;
  out->nd.pocket = false;
  out->nd.safety_push_rad = 0.0f;
  out->clear_turn_rad = 0.0f;
  out->drift = DriftEstimate{false, 0u, 0.0f, 0.0f, 0.0f, 0.0f};
  out->potential.valid = false;
  out->potential.path_count = 0;
  out->potential.local_minimum = false;
  if (!config_ok_ || !is_finite(dt_s) || dt_s <= 0.0f || scan.count > kMaxScanReadings ||
      (scan.range_m == nullptr && scan.count > 0)) {
    return Status::kInvalidArgument;
  }

  // The drift estimate sees every scan, whatever the method and the situation.
  const Status drift_status = drift_.update(scan, dt_s, &nd_ws_->drift, &out->drift);
  if (drift_status != Status::kOk) return drift_status;

  const Status axis_status = compute_principal_axis(config_.axis, scan, 0.0f, &out->axis);
  if (axis_status == Status::kInvalidArgument) return axis_status;

  const float radius = config_.safety_radius_m;
  float nearest = infinity_f();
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
    return Status::kOk;
  }
  const float goal = out->axis.angle_rad;
  float target = goal;
  Situation situation = Situation::kFree;

  if (config_.method == Method::kNd) {
    const Status s = nd_compute(config_.nd, scan, radius, goal, &nd_state_, nd_ws_, &out->nd);
    if (s != Status::kOk) return s;
    if (out->nd.blocked) {
      // Nothing passable at R: stop before a dead end, or steer out of a pocket.
      const Status p =
          nd_pocket_retry(config_.nd, scan, radius, goal, &nd_state_, nd_ws_, &out->nd);
      if (p != Status::kOk) return p;
    }
    if (out->nd.blocked) {
      situation = Situation::kBlocked;
    } else if (out->nd.obstacle_in_radius) {
      situation = Situation::kGap;
      target = out->nd.direction_rad;
    }
  } else {
    nd_state_.reset();
    if (config_.method == Method::kPotential && out->obstacle_in_safety_radius) {
      // The command sums over the readings (no storage); the field for viewers after.
      Status s = potential_command(config_.potential, scan, goal, &out->potential);
      if (s == Status::kOk && field_.has_workspace()) s = field_.build(scan, goal);
      if (s != Status::kOk) return s;
      if (out->potential.local_minimum) {
        situation = Situation::kLocalMinimum;
      } else {
        situation = Situation::kAvoiding;
        target = out->potential.direction_rad;
      }
    }
  }

  out->situation = situation;
  if (situation == Situation::kBlocked || situation == Situation::kLocalMinimum) {
    out->target_yaw_rad = 0.0f;
    out->yaw_rad = yaw_.hold();
  } else {
    // Steer the track, not the nose: take the sideslip off the direction.
    target = wrap_angle(target - out->drift.crab_rad);
    // ND's final check: the heading commanded keeps the footprint clear over Ds.
    const float ds = config_.nd.security_distance_m;
    if (situation == Situation::kGap && ds > 0.0f) {
      // ND is done with its scratch: the blocked intervals replace its points.
      const size_t n =
          blocked_intervals(nd_ws_->angle_rad, nd_ws_->range_m, out->nd.obstacle_points,
                            0.5f * config_.nd.vehicle_diameter_m, ds);
      const ClearHeading check =
          clear_heading(nd_ws_->angle_rad, nd_ws_->range_m, n, target, 0.5f * kPi);
      out->clear_turn_rad = wrap_angle(check.direction_rad - target);
      target = check.direction_rad;
    }
    out->target_yaw_rad = target;
    out->yaw_rad = yaw_.update(target, dt_s);
  }
  return Status::kOk;
}

}  // namespace core
}  // namespace pasillo
