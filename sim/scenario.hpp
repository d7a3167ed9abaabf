// Scenario files (sim/scenarios/*.yaml, format in docs/SIMULATION.md): a family
// declares parameter ranges and geometry written in terms of them; a variant
// is the family plus a seed, giving one concrete world (same seed, same
// world). A file without ranges is a single concrete scenario.
#ifndef PASILLO_SIM_SCENARIO_HPP
#define PASILLO_SIM_SCENARIO_HPP

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/common/one_line.hpp"
#include "sim/expression.hpp"
#include "sim/urg_sensor.hpp"
#include "sim/vehicle.hpp"
#include "sim/world.hpp"

namespace pasillo {
namespace sim {

/// A bad scenario file: "<file>:<line>: key '<key>': <reason>", one line.
class ScenarioError : public std::runtime_error {
 public:
  /// what, with control characters escaped (one_line): always one line.
  explicit ScenarioError(const std::string& what) : std::runtime_error(one_line(what)) {}
};

/// What a run must do to succeed.
enum class SuccessKind {
  kReachGoal,  ///< centre inside a goal region within the time limit, no collision
  kBlocked,    ///< ND reports blocked with |yaw| small inside the blocked region, no collision
};

/// Success criteria of a scenario.
struct SuccessCriteria {
  SuccessKind kind = SuccessKind::kReachGoal;  ///< which test applies
  double time_limit_s = 60.0;                  ///< [s] the run fails when this runs out
  std::vector<Box> goal;                       ///< kReachGoal: any of these regions [m]
  std::vector<Box> blocked_region;  ///< kBlocked: where blocked must be reported (near the end) [m]
  double blocked_max_yaw_rad = 0.05;  ///< [rad] kBlocked: |yaw set-point| bound when reported
};

/// One concrete scenario: a world, where the vehicle starts, what counts as success.
struct Scenario {
  std::string family;                           ///< family name from the file
  std::string path;                             ///< the file it came from
  uint64_t seed = 0;                            ///< variant seed
  Variables parameters;                         ///< drawn parameter values
  World world;                                  ///< walls and obstacles
  Pose start;                                   ///< start pose [m, rad]
  SuccessCriteria success;                      ///< what a run must do
  std::vector<std::vector<Vec2>> centre_lines;  ///< corridor centre polylines (none: empty) [m]
  /// Distance from p to the nearest centre polyline; NaN without one [m].
  double centre_offset(Vec2 p) const;
  VehicleConfig vehicle;   ///< vehicle parameters (file overrides the defaults)
  UrgSensorConfig sensor;  ///< sensor parameters (file overrides the defaults)
};

/// A loaded scenario file.
class ScenarioFamily {
 public:
  /// Loads and checks path (a trial variant is built); throws ScenarioError.
  static ScenarioFamily load(const std::string& path);
  /// The concrete scenario of variant seed; throws ScenarioError for a value that this seed
  /// makes invalid (e.g. an empty box).
  Scenario instantiate(uint64_t seed) const;
  /// Family name (the `family` key).
  const std::string& name() const { return name_; }
  /// The file.
  const std::string& path() const { return path_; }

 private:
  struct Document;
  std::shared_ptr<const Document> doc_;
  std::string name_;
  std::string path_;
};

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_SCENARIO_HPP
