// Ray casting and clearance against analytic distances.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/world.hpp"

namespace pasillo {
namespace sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Geometry, RayHitsSegmentAtPerpendicularAndObliqueDistance) {
  const Segment wall{{2.0, -5.0}, {2.0, 5.0}};
  EXPECT_NEAR(ray_segment({0, 0}, {1, 0}, wall), 2.0, 1e-12);
  for (double a : {-1.1, -0.5, 0.3, 1.0}) {
    EXPECT_NEAR(ray_segment({0, 0}, {std::cos(a), std::sin(a)}, wall), 2.0 / std::cos(a), 1e-9)
        << a;
  }
  EXPECT_EQ(ray_segment({0, 0}, {-1, 0}, wall), kInf);                         // behind
  EXPECT_EQ(ray_segment({0, 0}, {0, 1}, wall), kInf);                          // parallel
  EXPECT_EQ(ray_segment({0, 0}, {std::cos(1.3), std::sin(1.3)}, wall), kInf);  // past the end
}

TEST(Geometry, RayHitsCircleAnalytically) {
  const Circle c{{3.0, 0.0}, 0.5};
  EXPECT_NEAR(ray_circle({0, 0}, {1, 0}, c), 2.5, 1e-12);
  // Off-axis: a ray at angle a meets the circle at d*cos(a) - sqrt(r^2 - d^2 sin^2 a).
  const double a = 0.1;
  const double expected = 3.0 * std::cos(a) - std::sqrt(0.25 - 9.0 * std::sin(a) * std::sin(a));
  EXPECT_NEAR(ray_circle({0, 0}, {std::cos(a), std::sin(a)}, c), expected, 1e-12);
  EXPECT_EQ(ray_circle({0, 0}, {0, 1}, c), kInf);
  EXPECT_EQ(ray_circle({3.0, 0.1}, {1, 0}, c), 0.0);  // inside
}

TEST(Geometry, PointDistances) {
  const Segment s{{0, 0}, {4, 0}};
  EXPECT_NEAR(point_segment_distance({2, 1.5}, s), 1.5, 1e-12);
  EXPECT_NEAR(point_segment_distance({-3, 4}, s), 5.0, 1e-12);  // nearest is the end point
  EXPECT_NEAR(point_circle_distance({0, 0}, Circle{{3, 4}, 1}), 4.0, 1e-12);
  EXPECT_EQ(point_circle_distance({3, 4}, Circle{{3, 4}, 1}), 0.0);
}

TEST(World, CastTakesTheNearestSurfaceAndBoxesAreSolid) {
  World w;
  w.add_segment({{5, -10}, {5, 10}});
  w.add_circle({{3, 0}, 0.5});
  w.add_box({1.0, 1.0, 2.0, 2.0});
  EXPECT_NEAR(w.cast({0, 0}, 0.0), 2.5, 1e-12);
  EXPECT_NEAR(w.cast({0, 1.5}, 0.0), 1.0, 1e-12);               // box face x = 1
  EXPECT_NEAR(w.cast({0, -1}, 0.0), 5.0, 1e-12);                // below everything but the wall
  EXPECT_NEAR(w.cast({0, 0}, M_PI / 4), std::sqrt(2.0), 1e-9);  // box corner (1, 1)
  EXPECT_EQ(w.cast({0, 0}, M_PI), kInf);
  EXPECT_NEAR(w.clearance({0, 0}), std::sqrt(2.0), 1e-12);  // box corner nearer than circle
  EXPECT_EQ(w.clearance({1.5, 1.5}), 0.0);                  // inside the box
  EXPECT_NEAR(w.clearance({3, -1}), 0.5, 1e-12);            // circle rim
}

TEST(World, PolylineDistance) {
  const std::vector<Vec2> line{{0, 0}, {4, 0}, {4, 4}};
  EXPECT_NEAR(polyline_distance({2, 1}, line), 1.0, 1e-12);
  EXPECT_NEAR(polyline_distance({5, 2}, line), 1.0, 1e-12);
  EXPECT_EQ(polyline_distance({0, 0}, {{1, 1}}), kInf);
}

}  // namespace
}  // namespace sim
}  // namespace pasillo
