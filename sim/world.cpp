// World queries: first hit along a ray, clearance to the nearest surface.
#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pasillo {
namespace sim {

void World::add_box(const Box& b) {
  boxes_.push_back(b);
  const Vec2 p00{b.x_min, b.y_min}, p10{b.x_max, b.y_min}, p11{b.x_max, b.y_max},
      p01{b.x_min, b.y_max};
  segments_.push_back({p00, p10});
  segments_.push_back({p10, p11});
  segments_.push_back({p11, p01});
  segments_.push_back({p01, p00});
}

double World::cast(Vec2 origin, double angle_rad) const {
  const Vec2 dir{std::cos(angle_rad), std::sin(angle_rad)};
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments_) best = std::min(best, ray_segment(origin, dir, s));
  for (const Circle& c : circles_) best = std::min(best, ray_circle(origin, dir, c));
  return best;
}

double World::clearance(Vec2 p) const {
  for (const Box& b : boxes_) {
    if (b.contains(p)) return 0.0;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments_) best = std::min(best, point_segment_distance(p, s));
  for (const Circle& c : circles_) best = std::min(best, point_circle_distance(p, c));
  return best;
}

double polyline_distance(Vec2 p, const std::vector<Vec2>& polyline) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < polyline.size(); ++i) {
    best = std::min(best, point_segment_distance(p, Segment{polyline[i - 1], polyline[i]}));
  }
  return best;
}

}  // namespace sim
}  // namespace pasillo
