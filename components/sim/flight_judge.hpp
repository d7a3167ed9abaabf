// When a real-time flight of pasillo-sim is over, and how it went: the same
// rules as the in-process loop (sim/closed_loop.cpp, which does not expose
// them): collision when the clearance falls below the footprint radius, goal
// when the centre enters a goal region, timeout at the time limit; in a
// blocked scenario the first "blocked" report of the navigator ends the run,
// a success when it comes inside the blocked region with |yaw| small.
#ifndef PASILLO_COMPONENTS_SIM_FLIGHT_JUDGE_HPP
#define PASILLO_COMPONENTS_SIM_FLIGHT_JUDGE_HPP

#include <cstdint>
#include <string>

#include "sim/scenario.hpp"

namespace pasillo {
namespace simproc {

/// How the flight stands.
struct FlightStatus {
  bool finished = false;          ///< the run is over
  bool success = false;           ///< the scenario's criteria were met
  bool collision = false;         ///< clearance fell below the footprint radius
  bool goal_reached = false;      ///< centre inside a goal region
  bool timeout = false;           ///< time limit reached first
  bool blocked_reported = false;  ///< the navigator reported blocked at least once
  std::string outcome;            ///< "goal", "collision", "timeout", "blocked", ...; "" while on
  double time_s = 0.0;            ///< [s] run time of the last observation
  double clearance_m = 0.0;       ///< [m] centre to the nearest surface, last observation
  double min_clearance_m = 0.0;   ///< [m] smallest clearance so far (+inf before any)
  double progress = 0.0;          ///< [-] 0 at the start .. 1 at the goal
  double distance_m = 0.0;        ///< [m] path length flown so far
};

/// Judges one flight; observe() after every vehicle step.
class FlightJudge {
 public:
  /// time_limit_s < 0 keeps the scenario's [s]; footprint_radius_m: the navigator's vehicle
  /// (sim::footprint_radius_m) [m]. scenario must outlive the judge.
  FlightJudge(const sim::Scenario& scenario, double time_limit_s, double footprint_radius_m);

  /// The vehicle centre is at p at run time t_s [m, s]; nothing changes once finished.
  const FlightStatus& observe(sim::Vec2 p, double t_s);
  /// The navigator reported situation (core::Situation value) with set-point yaw_rad [rad]
  /// while the vehicle was at p [m].
  const FlightStatus& on_navigation(uint8_t situation, double yaw_rad, sim::Vec2 p);
  /// Ends the run from outside (e.g. no set-point ever came) with outcome, a failure.
  void fail(const std::string& outcome);

  const FlightStatus& status() const { return status_; }
  /// The time limit in force [s].
  double time_limit_s() const { return time_limit_s_; }

 private:
  double progress_at(sim::Vec2 p) const;

  const sim::Scenario& scenario_;
  double time_limit_s_;
  double footprint_radius_m_;
  sim::Vec2 target_;
  double start_distance_;
  FlightStatus status_;
  bool has_last_ = false;
  sim::Vec2 last_;
};

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_FLIGHT_JUDGE_HPP
