// The simulated 2D world: walls and obstacles as segments, circles and boxes,
// with ray casting (for the laser) and clearance (for collisions), the start
// pose, the goal regions and the corridor centre line of a scenario.
#ifndef PASILLO_SIM_WORLD_HPP
#define PASILLO_SIM_WORLD_HPP

#include <vector>

#include "sim/geometry.hpp"

namespace pasillo {
namespace sim {

/// A vehicle pose in the world frame (REP-103: x, y [m], yaw CCW from x [rad]).
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// Static geometry: everything the laser sees and the vehicle can hit.
class World {
 public:
  /// A wall from a to b [m].
  void add_segment(const Segment& s) { segments_.push_back(s); }
  /// A round obstacle [m].
  void add_circle(const Circle& c) { circles_.push_back(c); }
  /// A solid axis-aligned box (its four edges are walls; inside counts as a collision) [m].
  void add_box(const Box& b);

  /// Distance from origin along the world-frame direction angle_rad to the first surface, or
  /// +inf [m].
  double cast(Vec2 origin, double angle_rad) const;
  /// Distance from p to the nearest wall or obstacle, 0 inside a solid [m].
  double clearance(Vec2 p) const;

  const std::vector<Segment>& segments() const { return segments_; }
  const std::vector<Circle>& circles() const { return circles_; }
  const std::vector<Box>& boxes() const { return boxes_; }

 private:
  std::vector<Segment> segments_;
  std::vector<Circle> circles_;
  std::vector<Box> boxes_;
};

/// Distance from p to the polyline (its nearest segment); +inf for fewer than two points [m].
double polyline_distance(Vec2 p, const std::vector<Vec2>& polyline);

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_WORLD_HPP
