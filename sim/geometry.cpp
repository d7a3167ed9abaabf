// Ray-segment and ray-circle intersection, point-segment distance.
#include "sim/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pasillo {
namespace sim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double ray_segment(Vec2 origin, Vec2 dir, const Segment& s) {
  const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
  const double den = dir.x * ey - dir.y * ex;
  if (std::fabs(den) < 1e-15) return kInf;
  const double wx = s.a.x - origin.x, wy = s.a.y - origin.y;
  const double t = (wx * ey - wy * ex) / den;
  const double u = (wx * dir.y - wy * dir.x) / den;
  if (t >= 0.0 && u >= 0.0 && u <= 1.0) return t;
  return kInf;
}

double ray_circle(Vec2 origin, Vec2 dir, const Circle& c) {
  const double wx = origin.x - c.centre.x, wy = origin.y - c.centre.y;
  const double b = wx * dir.x + wy * dir.y;
  const double cc = wx * wx + wy * wy - c.radius * c.radius;
  if (cc <= 0.0) return 0.0;
  const double disc = b * b - cc;
  if (disc < 0.0) return kInf;
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : kInf;
}

double point_segment_distance(Vec2 p, const Segment& s) {
  const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
  const double len2 = ex * ex + ey * ey;
  double t = 0.0;
  if (len2 > 0.0) t = std::clamp(((p.x - s.a.x) * ex + (p.y - s.a.y) * ey) / len2, 0.0, 1.0);
  return std::hypot(p.x - (s.a.x + t * ex), p.y - (s.a.y + t * ey));
}

double point_circle_distance(Vec2 p, const Circle& c) {
  return std::max(0.0, std::hypot(p.x - c.centre.x, p.y - c.centre.y) - c.radius);
}

}  // namespace sim
}  // namespace pasillo
