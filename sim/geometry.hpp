// Planar geometry of the simulated world: segments and circles, ray casting
// against them and the distance from a point to them (world frame, metres).
#ifndef PASILLO_SIM_GEOMETRY_HPP
#define PASILLO_SIM_GEOMETRY_HPP

namespace pasillo {
namespace sim {

/// A point or vector in the world frame [m].
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

/// A wall piece from a to b [m].
struct Segment {
  Vec2 a;
  Vec2 b;
};

/// A round obstacle (column, pillar, barrel) [m].
struct Circle {
  Vec2 centre;
  double radius = 0.0;
};

/// An axis-aligned box (obstacle or solid wall block) [m].
struct Box {
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;
  /// True when p is inside or on the border.
  bool contains(Vec2 p) const {
    return p.x >= x_min && p.x <= x_max && p.y >= y_min && p.y <= y_max;
  }
};

/// Distance along the ray from origin in unit direction dir to the segment, or +inf [m].
double ray_segment(Vec2 origin, Vec2 dir, const Segment& s);
/// Distance along the ray from origin in unit direction dir to the circle, or +inf [m];
/// 0 when origin is inside the circle.
double ray_circle(Vec2 origin, Vec2 dir, const Circle& c);
/// Distance from p to the nearest point of the segment [m].
double point_segment_distance(Vec2 p, const Segment& s);
/// Distance from p to the circle's rim, 0 inside [m].
double point_circle_distance(Vec2 p, const Circle& c);

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_GEOMETRY_HPP
