// The parameter tables of the navigation configs (core/common/params.hpp):
// principal axis, potential field, ND, yaw set-point and the navigator that
// nests them, with their cross-field rules. Defaults: the member initialisers.
#include <stddef.h>

#include "core/common/math.hpp"
#include "core/common/params.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace core {

namespace {

ConfigCheck axis_rules(const void* object) {
  const PrincipalAxisConfig& c = *static_cast<const PrincipalAxisConfig*>(object);
  if (!(c.max_range_m > c.min_range_m)) {
    return ConfigCheck::fail("max_range_m", "must be > min_range_m");
  }
  return ConfigCheck::ok();
}

ConfigCheck potential_rules(const void* object) {
  const PotentialFieldConfig& c = *static_cast<const PotentialFieldConfig*>(object);
  if (!(c.goal_tolerance_m >= c.descent_step_m)) {
    return ConfigCheck::fail("goal_tolerance_m", "must be >= descent_step_m");
  }
  return ConfigCheck::ok();
}

ConfigCheck navigator_rules(const void* object) {
  const NavigatorConfig& c = *static_cast<const NavigatorConfig*>(object);
  if (c.safety_radius_m <= 0.5f * c.nd.required_width_m()) {
    return ConfigCheck::fail("safety_radius_m",
                             "must exceed half of nd.vehicle_diameter_m + nd.margin_m");
  }
  return ConfigCheck::ok();
}

const ParamChoice kOriginChoices[] = {{"sensor", static_cast<uint32_t>(AxisOrigin::kSensor)},
                                      {"centroid", static_cast<uint32_t>(AxisOrigin::kCentroid)}};

const ParamChoice kNormalisationChoices[] = {
    {"none", static_cast<uint32_t>(DensityNormalisation::kNone)},
    {"arc_length", static_cast<uint32_t>(DensityNormalisation::kArcLength)}};

const ParamChoice kMethodChoices[] = {{"axis", static_cast<uint32_t>(Method::kAxis)},
                                      {"potential", static_cast<uint32_t>(Method::kPotential)},
                                      {"nd", static_cast<uint32_t>(Method::kNd)}};

const ParamEntry kAxisEntries[] = {
    param(PASILLO_PARAM_SLOT(PrincipalAxisConfig, min_range_m), "m", closed(0.0f, 100.0f),
          "readings nearer are excluded (below max_range_m)"),
    param(PASILLO_PARAM_SLOT(PrincipalAxisConfig, max_range_m), "m", open_closed(0.0f, 100.0f),
          "readings farther are excluded (above min_range_m)"),
    param(PASILLO_PARAM_SLOT(PrincipalAxisConfig, density_weighting), "", unranged(),
          "weight each point by its arc r*|dtheta| (false: unweighted, as the thesis)"),
    param_enum(PASILLO_PARAM_SLOT(PrincipalAxisConfig, origin), kOriginChoices, "",
               "inertia tensor about the sensor (thesis) or the points' centroid"),
    param(PASILLO_PARAM_SLOT(PrincipalAxisConfig, min_points), "points", counts(2u, 65535u),
          "fewer usable points: no axis"),
};

const ParamEntry kPotentialEntries[] = {
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, amplitude), "", open_closed(0.0f, 1000.0f),
          "A: peak repulsive potential of a wall"),
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, sigma_x_m), "m", closed(0.01f, 5.0f),
          "Gaussian deviation along x"),
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, sigma_y_m), "m", closed(0.01f, 5.0f),
          "Gaussian deviation along y"),
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, cutoff_sigmas), "sigma", closed(2.0f, 10.0f),
          "Gaussians are dropped beyond this many deviations"),
    param_enum(PASILLO_PARAM_SLOT(PotentialFieldConfig, normalisation), kNormalisationChoices, "",
               "point weighting: none (thesis) or by the arc each reading samples"),
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, max_range_m), "m", open_closed(0.0f, 100.0f),
          "farther readings are not sources"),
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, goal_distance_m), "m", open_closed(0.0f, 20.0f),
          "goal distance along the goal angle"),
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, attractive_gain), "1/m",
          open_closed(0.0f, 100.0f), "k: slope of the attractive cone"),
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, conic_radius_m), "m", open_closed(0.0f, 20.0f),
          "d*: quadratic well inside, cone outside"),
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, min_gradient), "1/m", closed(0.0f, 100.0f),
          "a flatter field is a stall (local minimum)"),
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, descent_steps), "steps",
          counts(0u, static_cast<uint32_t>(kPotentialMaxDescentSteps)),
          "steps of the local-minimum descent", "0 = no descent check"),
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, descent_step_m), "m", open_closed(0.0f, 2.0f),
          "descent step length"),
    param(PASILLO_PARAM_SLOT(PotentialFieldConfig, goal_tolerance_m), "m", closed(0.0f, 20.0f),
          "the descent reached the goal within this (>= descent_step_m)"),
};

const ParamEntry kNdEntries[] = {
    param(PASILLO_PARAM_SLOT(NdConfig, vehicle_diameter_m), "m", open_closed(0.0f, 5.0f),
          "overall vehicle diameter with propellers"),
    param(PASILLO_PARAM_SLOT(NdConfig, margin_m), "m", closed(0.0f, 2.0f),
          "extra width a gap must have"),
    param(PASILLO_PARAM_SLOT(NdConfig, width_gain_rad_per_m), "rad/m", closed(0.0f, 10.0f),
          "gap score per metre of spare width"),
    param(PASILLO_PARAM_SLOT(NdConfig, width_cap_m), "m", open_closed(0.0f, 10.0f),
          "spare width beyond this earns nothing"),
    param(PASILLO_PARAM_SLOT(NdConfig, hysteresis_margin_rad), "rad", closed(0.0f, kPi),
          "score a new gap needs over the kept one"),
    param(PASILLO_PARAM_SLOT(NdConfig, hysteresis_match_rad), "rad", closed(0.0f, kPi),
          "largest direction change that is still the same gap"),
    param(PASILLO_PARAM_SLOT(NdConfig, security_distance_m), "m", closed(0.0f, 5.0f),
          "Ds: nearer points push the direction away (ND low safety)", "0 = off"),
    param(PASILLO_PARAM_SLOT(NdConfig, axis_lookahead_m), "m", closed(0.0f, 5.0f),
          "narrow gaps: aim at the gap's centre line this far ahead", "0 = off"),
};

const ParamEntry kDriftEntries[] = {
    param(PASILLO_PARAM_SLOT(DriftConfig, enabled), "", unranged(),
          "estimate the sideways drift from the scans and steer the track, not the nose"),
    param(PASILLO_PARAM_SLOT(DriftConfig, gain), "", closed(0.0f, 1.0f),
          "share of the measured sideslip turned into a crab angle"),
    param(PASILLO_PARAM_SLOT(DriftConfig, filter_tau_s), "s", closed(0.0f, 10.0f),
          "low-pass time constant of the velocity estimate", "0 = no filter"),
    param(PASILLO_PARAM_SLOT(DriftConfig, max_crab_rad), "rad", closed(0.0f, 1.0f),
          "largest crab angle"),
    param(PASILLO_PARAM_SLOT(DriftConfig, min_speed_m_s), "m/s", open_closed(0.0f, 5.0f),
          "forward speed below which the crab fades out (hovering)"),
    param(PASILLO_PARAM_SLOT(DriftConfig, max_range_m), "m", open_closed(0.0f, 60.0f),
          "farthest reading used to register consecutive scans"),
    param(PASILLO_PARAM_SLOT(DriftConfig, max_velocity_m_s), "m/s", open_closed(0.0f, 20.0f),
          "a registration implying a faster motion is rejected"),
};

const ParamEntry kYawEntries[] = {
    param(PASILLO_PARAM_SLOT(YawSetpointConfig, max_yaw_rad), "rad", open_closed(0.0f, kPi),
          "|set-point| limit"),
    param(PASILLO_PARAM_SLOT(YawSetpointConfig, max_rate_rad_s), "rad/s", closed(0.0f, 100.0f),
          "set-point change per second", "0 = unlimited"),
};

}  // namespace

const ParamTable kPrincipalAxisParams = {"PrincipalAxisConfig", kAxisEntries,
                                         sizeof kAxisEntries / sizeof kAxisEntries[0], axis_rules};
const ParamTable kPotentialFieldParams = {"PotentialFieldConfig", kPotentialEntries,
                                          sizeof kPotentialEntries / sizeof kPotentialEntries[0],
                                          potential_rules};
const ParamTable kNdParams = {"NdConfig", kNdEntries, sizeof kNdEntries / sizeof kNdEntries[0],
                              nullptr};
const ParamTable kDriftParams = {"DriftConfig", kDriftEntries,
                                 sizeof kDriftEntries / sizeof kDriftEntries[0], nullptr};
const ParamTable kYawSetpointParams = {"YawSetpointConfig", kYawEntries,
                                       sizeof kYawEntries / sizeof kYawEntries[0], nullptr};

namespace {

const ParamEntry kNavigatorEntries[] = {
    param_enum(PASILLO_PARAM_SLOT(NavigatorConfig, method), kMethodChoices, "",
               "steering method when an obstacle is inside the safety radius"),
    param(PASILLO_PARAM_SLOT(NavigatorConfig, safety_radius_m), "m", open_closed(0.0f, 20.0f),
          "R: obstacles nearer trigger avoidance (2.5 m tuned in closed loop, "
          "docs/SIMULATION.md)"),
    param_group("axis", offsetof(NavigatorConfig, axis), kPrincipalAxisParams,
                "principal axis: the goal direction of every method"),
    param_group("potential", offsetof(NavigatorConfig, potential), kPotentialFieldParams,
                "potential field (method potential)"),
    param_group("nd", offsetof(NavigatorConfig, nd), kNdParams, "simplified ND (method nd)"),
    param_group("drift", offsetof(NavigatorConfig, drift), kDriftParams,
                "sideways drift from the scans and the crab angle against it"),
    param_group("yaw", offsetof(NavigatorConfig, yaw), kYawSetpointParams,
                "clamp and rate limit of the yaw set-point"),
};

}  // namespace

const ParamTable kNavigatorParams = {"NavigatorConfig", kNavigatorEntries,
                                     sizeof kNavigatorEntries / sizeof kNavigatorEntries[0],
                                     navigator_rules};

}  // namespace core
}  // namespace pasillo
