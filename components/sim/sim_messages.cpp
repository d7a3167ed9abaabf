// Scenario and flight state into the SimWorld and SimState IDL types.
#include "components/sim/sim_messages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "components/common/dds/conversions.hpp"

namespace pasillo {
namespace simproc {

namespace {

pasillo::msg::Point2 point(sim::Vec2 v) {
  pasillo::msg::Point2 p;
  p.x_m(static_cast<float>(v.x));
  p.y_m(static_cast<float>(v.y));
  return p;
}

}  // namespace

pasillo::msg::SimWorld make_world_message(const sim::Scenario& scenario, const std::string& name,
                                          double footprint_radius_m) {
  pasillo::msg::SimWorld w;
  w.scenario(name);
  w.seed(static_cast<uint32_t>(scenario.seed));
  for (const sim::Segment& s : scenario.world.segments()) {  // box edges are segments too
    pasillo::msg::SimSegment m;
    m.a(point(s.a));
    m.b(point(s.b));
    w.walls().push_back(m);
  }
  for (const sim::Circle& c : scenario.world.circles()) {
    pasillo::msg::SimCircle m;
    m.centre(point(c.centre));
    m.radius_m(static_cast<float>(c.radius));
    w.circles().push_back(m);
  }
  const std::vector<sim::Box>& targets = scenario.success.kind == sim::SuccessKind::kReachGoal
                                             ? scenario.success.goal
                                             : scenario.success.blocked_region;
  if (!targets.empty()) {
    const sim::Box& b = targets.front();
    for (sim::Vec2 v : {sim::Vec2{b.x_min, b.y_min}, sim::Vec2{b.x_max, b.y_min},
                        sim::Vec2{b.x_max, b.y_max}, sim::Vec2{b.x_min, b.y_max}}) {
      w.goal().push_back(point(v));
    }
  }
  if (!scenario.centre_lines.empty()) {
    for (sim::Vec2 v : scenario.centre_lines.front()) w.centre_line().push_back(point(v));
  }
  w.footprint_radius_m(static_cast<float>(footprint_radius_m));
  return w;
}

void fill_state_message(const std::string& name, uint64_t seed, const sim::VehicleState& vehicle,
                        double speed_m_s, double pulse_us, const FlightStatus& status,
                        pasillo::msg::SimState* out) {
  out->stamp(dds::now_time());
  out->sim_time_s(status.time_s);
  if (out->scenario() != name) out->scenario(name);
  out->seed(static_cast<uint32_t>(seed));
  out->x_m(vehicle.pose.x);
  out->y_m(vehicle.pose.y);
  out->yaw_rad(vehicle.pose.yaw);
  out->yaw_rate_rad_s(vehicle.yaw_rate_rad_s);
  out->speed_m_s(speed_m_s);
  out->pulse_us(static_cast<uint16_t>(std::clamp(std::lround(pulse_us), 0L, 65535L)));
  out->clearance_m(status.clearance_m);
  out->min_clearance_m(std::isfinite(status.min_clearance_m) ? status.min_clearance_m
                                                             : status.clearance_m);
  out->collision(status.collision);
  out->progress(status.progress);
  out->goal_reached(status.goal_reached);
  out->finished(status.finished);
}

}  // namespace simproc
}  // namespace pasillo
