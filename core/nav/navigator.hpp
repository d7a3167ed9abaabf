// Navigator facade (thesis 4.2.3): principal axis when nothing is inside the
// safety radius, otherwise the avoidance method's direction, shaped into a yaw
// set-point. Runs on filtered scans (filtering is a separate process).
#ifndef PASILLO_CORE_NAV_NAVIGATOR_HPP
#define PASILLO_CORE_NAV_NAVIGATOR_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/scan.hpp"
#include "core/common/status.hpp"
#include "core/nav/drift_estimator.hpp"
#include "core/nav/nd.hpp"
#include "core/nav/potential_field.hpp"
#include "core/nav/principal_axis.hpp"
#include "core/nav/yaw_setpoint.hpp"

namespace pasillo {
namespace core {

/// Steering method.
enum class Method : uint8_t {
  kAxis = 0,       ///< principal axis only, obstacles ignored (baseline)
  kPotential = 1,  ///< potential field when an obstacle is inside the safety radius
  kNd = 2,         ///< simplified ND when an obstacle is inside the safety radius (thesis flights)
};

/// What the navigator is doing on this scan.
enum class Situation : uint8_t {
  kFree = 0,          ///< following the principal axis (nothing inside R, or method kAxis)
  kAvoiding = 1,      ///< potential-field avoidance: yaw from -grad U
  kGap = 2,           ///< ND: steering through the chosen gap
  kBlocked = 3,       ///< ND: obstacles inside R and no gap fits: yaw 0 (no turn into a wall)
  kLocalMinimum = 4,  ///< potential field stalls before the goal: yaw 0
  kNoValidData = 5,   ///< too few usable readings for an axis: yaw 0
};

/// Stable lower-case name: "free", "avoiding", "gap", "blocked", "local_minimum", "no_valid_data".
const char* situation_name(Situation situation);
/// Stable lower-case name: "axis", "potential", "nd".
const char* method_name(Method method);
/// Parses "axis", "potential" or "nd" (exact, lower case); false leaves *method unchanged.
bool parse_method(const char* text, Method* method);

/// Navigator parameters (deploy/config/navigator.yaml; the `nav` section of
/// firmware.yaml). Ranges and docs: kNavigatorParams; defaults are the tuned values
/// every host flies (the F28335 build has no file).
struct NavigatorConfig {
  Method method = Method::kNd;     ///< steering method
  float safety_radius_m = 2.5f;    ///< [m] R: obstacles nearer trigger avoidance (closed-loop
                                   ///< tuned, docs/SIMULATION.md)
  PrincipalAxisConfig axis;        ///< principal axis (the goal direction of every method)
  PotentialFieldConfig potential;  ///< potential field (method kPotential)
  NdConfig nd;                     ///< simplified ND (method kNd)
  DriftConfig drift;               ///< drift estimate and crab angle (every method)
  YawSetpointConfig yaw;           ///< clamp and rate limit of the set-point

  /// Ok, or the offending field ("safety_radius_m", "nd.margin_m", ...) and why:
  /// kNavigatorParams' check.
  ConfigCheck validate() const;
};

/// The description of NavigatorConfig (core/nav/nav_params.cpp).
extern const ParamTable kNavigatorParams;

/// All fixed-capacity storage of a navigator with the viewers' potential field
/// (~60 KB): a static or a member in hosts, never on a small stack. Steering
/// needs only the NdWorkspace (every method); the PotentialWorkspace keeps the
/// potential field built for evaluate_grid.
struct NavigatorWorkspace {
  NdWorkspace nd;                ///< ND obstacle points and boxes
  PotentialWorkspace potential;  ///< potential field sources and grid scratch (viewers)
};

/// Result of one navigator step, with what a viewer draws.
struct NavResult {
  float yaw_rad;                   ///< yaw set-point after clamp and rate limit [rad]
  float target_yaw_rad;            ///< direction before clamp and rate limit [rad]
  Situation situation;             ///< what the navigator is doing
  Method method;                   ///< method used on this scan
  bool obstacle_in_safety_radius;  ///< some usable reading nearer than R
  float nearest_m;                 ///< nearest usable reading (+inf when none) [m]
  AxisResult axis;                 ///< principal axis (always computed)
  NdResult nd;                     ///< ND result (method kNd)
  DriftEstimate drift;             ///< the drift estimate and the crab taken off the direction
  float clear_turn_rad;            ///< turn ND's final heading check added (0: clear) [rad]
  PotentialResult potential;       ///< potential command (method kPotential, obstacle inside R)
};

/// The navigation pipeline of one navigator process.
class Navigator {
 public:
  /// Keeps a copy of config (checked by step()) and uses workspace as storage.
  Navigator(const NavigatorConfig& config, NavigatorWorkspace& workspace);
  /// Small memory: ND storage only; with field (may be null) a kPotential step
  /// also builds potential_field() for viewers. Every method steers without it.
  Navigator(const NavigatorConfig& config, NdWorkspace& nd, PotentialWorkspace* field);

  /// Switches method at run time (forgets the ND hysteresis); kInvalidArgument if unknown.
  Status set_method(Method method);
  /// Current method.
  Method method() const { return config_.method; }
  /// Replaces the whole configuration between two steps (live tuning): kInvalidArgument
  /// and no change when config fails validate(). The set-point (so the rate limit goes
  /// on from the last command) and, unless the method changes, the ND hysteresis stay.
  Status set_config(const NavigatorConfig& config);
  /// One step on a filtered scan, dt_s [s] (> 0, finite) since the previous one.
  /// kInvalidArgument for a bad config, dt, scan or null out; otherwise kOk
  /// with out filled (kNoValidData situations included).
  Status step(const ScanView& scan, float dt_s, NavResult* out);
  /// Forgets the set-point and the ND hysteresis.
  void reset();
  /// Active configuration.
  const NavigatorConfig& config() const { return config_; }
  /// The last potential field built (a kPotential step with an obstacle inside R, with a
  /// PotentialWorkspace), for evaluate_grid in viewers; without one its calls return
  /// kNoWorkspace.
  PotentialField& potential_field() { return field_; }

 private:
  NavigatorConfig config_;
  bool config_ok_;
  NdWorkspace* nd_ws_;
  PotentialField field_;
  YawSetpoint yaw_;
  NdState nd_state_;
  DriftEstimator drift_;
};

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_NAVIGATOR_HPP
