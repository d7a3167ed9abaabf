// FlightJudge: the closed loop's success, collision and timeout rules, applied
// to a flight that runs in real time.
#include "components/sim/flight_judge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/nav/navigator.hpp"

namespace pasillo {
namespace simproc {

namespace {

bool inside_any(const std::vector<sim::Box>& boxes, sim::Vec2 p) {
  for (const sim::Box& b : boxes) {
    if (b.contains(p)) return true;
  }
  return false;
}

sim::Vec2 centre(const sim::Box& b) {
  return sim::Vec2{0.5 * (b.x_min + b.x_max), 0.5 * (b.y_min + b.y_max)};
}

double distance(sim::Vec2 a, sim::Vec2 b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

FlightJudge::FlightJudge(const sim::Scenario& scenario, double time_limit_s,
                         double footprint_radius_m)
    : scenario_(scenario),
      time_limit_s_(time_limit_s >= 0.0 ? time_limit_s : scenario.success.time_limit_s),
      footprint_radius_m_(footprint_radius_m),
      target_{scenario.start.x, scenario.start.y},
      start_distance_(0.0) {
  const std::vector<sim::Box>& targets = scenario.success.kind == sim::SuccessKind::kReachGoal
                                             ? scenario.success.goal
                                             : scenario.success.blocked_region;
  const sim::Vec2 start{scenario.start.x, scenario.start.y};
  if (!targets.empty()) {
    // The nearest target region's centre: progress is how much of the way there is done.
    double best = std::numeric_limits<double>::infinity();
    for (const sim::Box& b : targets) {
      const double d = distance(start, centre(b));
      if (d < best) {
        best = d;
        target_ = centre(b);
      }
    }
    start_distance_ = best;
  }
  status_.min_clearance_m = std::numeric_limits<double>::infinity();
}

double FlightJudge::progress_at(sim::Vec2 p) const {
  if (!(start_distance_ > 0.0)) return 0.0;
  return std::clamp(1.0 - distance(p, target_) / start_distance_, 0.0, 1.0);
}

const FlightStatus& FlightJudge::observe(sim::Vec2 p, double t_s) {
  if (status_.finished) return status_;
  if (has_last_) status_.distance_m += std::hypot(p.x - last_.x, p.y - last_.y);
  last_ = p;
  has_last_ = true;
  status_.time_s = t_s;
  status_.clearance_m = scenario_.world.clearance(p);
  status_.min_clearance_m = std::min(status_.min_clearance_m, status_.clearance_m);
  status_.progress = progress_at(p);
  const sim::SuccessCriteria& success = scenario_.success;
  if (status_.clearance_m < footprint_radius_m_) {
    status_.collision = true;
    status_.finished = true;
    status_.outcome = "collision";
  } else if (success.kind == sim::SuccessKind::kReachGoal && inside_any(success.goal, p)) {
    status_.goal_reached = true;
    status_.success = true;
    status_.finished = true;
    status_.progress = 1.0;
    status_.outcome = "goal";
  } else if (t_s >= time_limit_s_) {
    status_.timeout = true;
    status_.finished = true;
    status_.outcome = "timeout";
  }
  return status_;
}

const FlightStatus& FlightJudge::on_navigation(uint8_t situation, double yaw_rad, sim::Vec2 p) {
  if (status_.finished || situation != static_cast<uint8_t>(core::Situation::kBlocked)) {
    return status_;
  }
  status_.blocked_reported = true;
  const sim::SuccessCriteria& success = scenario_.success;
  if (success.kind == sim::SuccessKind::kBlocked) {
    // The pilot would stop here: the run ends at the first blocked report.
    const bool near_end = inside_any(success.blocked_region, p);
    const bool still = std::fabs(yaw_rad) <= success.blocked_max_yaw_rad;
    status_.success = near_end && still;
    status_.finished = true;
    status_.outcome = near_end ? (still ? "blocked" : "turned_blocked") : "blocked_early";
    if (status_.success) status_.progress = 1.0;
  }
  return status_;
}

void FlightJudge::fail(const std::string& outcome) {
  if (status_.finished) return;
  status_.finished = true;
  status_.success = false;
  status_.outcome = outcome;
}

}  // namespace simproc
}  // namespace pasillo
