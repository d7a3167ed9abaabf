// Simplified ND: exact minimum width against brute force, and hand-built
// URG-04LX scenes (obstacle on the axis, door, dead end, fig. 4.6 width,
// field-of-view edges, hysteresis, T-junction).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "core/nav/nd.hpp"
#include "tests/support/scene.hpp"

namespace pasillo {
namespace {

using core::NdConfig;
using core::NdResult;
using core::NdState;
using core::Point2;
using core::Status;

struct Nd {
  std::unique_ptr<core::NdWorkspace> ws = std::make_unique<core::NdWorkspace>();
  std::unique_ptr<NdResult> out = std::make_unique<NdResult>();
  NdConfig config;

  const NdResult& run(const std::vector<float>& r, float radius, float goal,
                      NdState* state = nullptr) {
    EXPECT_EQ(core::nd_compute(config, test::urg_view(r), radius, goal, state, ws.get(), out.get()),
              Status::kOk);
    return *out;
  }
};

// Ray from the origin at angle a: distance from point (x, y) to it.
double ray_distance(double a, double x, double y) {
  const double t = x * std::cos(a) + y * std::sin(a);
  if (t <= 0) return std::hypot(x, y);
  return std::fabs(-x * std::sin(a) + y * std::cos(a));
}

// Reference clustering (the documented rule) and brute-force widths between
// consecutive obstacles.
std::vector<double> reference_inner_widths(const std::vector<float>& r, float radius,
                                           double required) {
  std::vector<std::vector<Point2>> clusters;
  Point2 prev{};
  bool have = false;
  for (int i = 0; i < test::kUrgCount; ++i) {
    const float v = r[static_cast<size_t>(i)];
    if (!(v >= test::kUrgRangeMin && v <= test::kUrgRangeMax && v < radius)) continue;
    const double a = test::kUrgAngleMin + i * test::kUrgIncrement;
    const Point2 p{static_cast<float>(v * std::cos(a)), static_cast<float>(v * std::sin(a))};
    if (!have || std::hypot(p.x - prev.x, p.y - prev.y) >= required) clusters.emplace_back();
    clusters.back().push_back(p);
    prev = p;
    have = true;
  }
  std::vector<double> widths;
  for (size_t c = 0; c + 1 < clusters.size(); ++c) {
    double best = 1e9;
    for (const Point2& a : clusters[c]) {
      for (const Point2& b : clusters[c + 1])
        best = std::min(best, static_cast<double>(std::hypot(a.x - b.x, a.y - b.y)));
    }
    widths.push_back(best);
  }
  return widths;
}

std::vector<double> inner_widths(const NdResult& out) {
  std::vector<double> w;
  for (size_t k = 0; k < out.gap_count; ++k) {
    if (!out.gaps[k].fov_lo && !out.gaps[k].fov_hi) w.push_back(out.gaps[k].width_m);
  }
  return w;
}

void expect_directions_in_fov(const NdResult& out) {
  const double lo = test::kUrgAngleMin;
  const double hi = test::kUrgAngleMin + (test::kUrgCount - 1) * test::kUrgIncrement;
  for (size_t k = 0; k < out.gap_count; ++k) {
    EXPECT_TRUE(std::isfinite(out.gaps[k].direction_rad));
    EXPECT_GE(out.gaps[k].direction_rad, lo - 1e-5) << k;
    EXPECT_LE(out.gaps[k].direction_rad, hi + 1e-5) << k;
  }
  EXPECT_TRUE(std::isfinite(out.direction_rad));
}

TEST(NdMinDistance, MatchesBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  std::vector<core::NdBox> box_lo(200), box_hi(200);
  for (int trial = 0; trial < 3000; ++trial) {
    const size_t n_lo = 1 + rng() % 300, n_hi = 1 + rng() % 300;
    std::vector<Point2> lo(n_lo), hi(n_hi);
    // Random walks (like scan polylines) or scattered points.
    const bool walk = trial % 2 == 0;
    Point2 p{u(rng), u(rng)};
    for (auto& q : lo) {
      if (walk) {
        p.x += 0.05f * u(rng);
        p.y += 0.05f * u(rng);
        q = p;
      } else {
        q = Point2{u(rng), u(rng)};
      }
    }
    p = Point2{u(rng), u(rng)};
    for (auto& q : hi) {
      if (walk) {
        p.x += 0.05f * u(rng);
        p.y += 0.05f * u(rng);
        q = p;
      } else {
        q = Point2{u(rng), u(rng)};
      }
    }
    float best = std::numeric_limits<float>::infinity();
    for (const Point2& a : lo) {
      for (const Point2& b : hi) {
        const float dx = a.x - b.x, dy = a.y - b.y;
        best = std::min(best, dx * dx + dy * dy);
      }
    }
    size_t ia = 0, ib = 0;
    const float d = core::nd_min_distance(lo.data(), n_lo, hi.data(), n_hi, box_lo.data(),
                                          box_hi.data(), &ia, &ib);
    ASSERT_EQ(d, std::sqrt(best)) << trial;
    ASSERT_NEAR(std::hypot(lo[ia].x - hi[ib].x, lo[ia].y - hi[ib].y), d, 1e-6) << trial;
  }
}

TEST(Nd, NothingInsideTheRadiusFollowsTheGoal) {
  Nd nd;
  const NdResult& out = nd.run(test::corridor(3.0).scan(), 1.0f, 0.2f);
  EXPECT_FALSE(out.obstacle_in_radius);
  EXPECT_FALSE(out.blocked);
  EXPECT_EQ(out.gap_count, 0u);
  EXPECT_EQ(out.chosen, -1);
  EXPECT_FLOAT_EQ(out.direction_rad, 0.2f);
  // A goal across the robot (an axis near +/-pi/2) is replaced by the heading.
  for (float goal : {1.2f, -1.4f}) {
    const NdResult& across = nd.run(test::corridor(3.0).scan(), 1.0f, goal);
    EXPECT_EQ(across.goal_rad, 0.0f) << goal;
    EXPECT_EQ(across.direction_rad, 0.0f) << goal;
  }
  EXPECT_FLOAT_EQ(nd.run(test::corridor(3.0).scan(), 1.0f, -0.95f).goal_rad, -0.95f);
}

TEST(Nd, ObstacleOnTheAxisIsPassedOnTheWiderSide) {
  Nd nd;
  // Off-centre corridor (walls at -1.1 and +1.5), a post right on the axis.
  for (double side : {1.0, -1.0}) {
    test::Scene scene;
    scene.wall(-5, -1.1 * side, 5, -1.1 * side).wall(-5, 1.5 * side, 5, 1.5 * side);
    scene.circle(1.0, 0.0, 0.15);
    const std::vector<float> r = scene.scan();
    const NdResult& out = nd.run(r, 1.6f, 0.0f);
    ASSERT_TRUE(out.obstacle_in_radius);
    ASSERT_FALSE(out.blocked);
    ASSERT_GE(out.chosen, 0);
    int candidates = 0;
    for (size_t k = 0; k < out.gap_count; ++k) candidates += out.gaps[k].candidate ? 1 : 0;
    EXPECT_GE(candidates, 2);  // both sides fit, one is wider
    // The wider side is +y for side = 1, -y for side = -1.
    EXPECT_GT(out.direction_rad * side, 0.1) << side;
    // The ray keeps the vehicle radius clear of the post.
    EXPECT_GT(ray_distance(out.direction_rad, 1.0, 0.0), 0.15 + 0.35);
    // Post top (1, 0.15) to the last wall point inside R (0.57, 1.5).
    EXPECT_NEAR(out.gaps[out.chosen].width_m, 1.417, 0.02);
    expect_directions_in_fov(out);
    const auto ref = reference_inner_widths(r, 1.6f, nd.config.required_width_m());
    const auto got = inner_widths(out);
    ASSERT_EQ(got.size(), ref.size());
    for (size_t k = 0; k < ref.size(); ++k) EXPECT_NEAR(got[k], ref[k], 1e-6);
  }
}

TEST(Nd, PointsThroughTheOnlyDoor) {
  Nd nd;
  nd.config.axis_lookahead_m = 0.0f;  // the ray itself crosses the door (axis pursuit: below)
  for (double door_lo : {-0.9, -0.3, 0.1}) {
    const double door_hi = door_lo + 0.9;
    test::Scene scene = test::corridor(2.4);
    scene.wall(1.0, -1.2, 1.0, door_lo).wall(1.0, door_hi, 1.0, 1.2);
    const std::vector<float> r = scene.scan();
    const NdResult& out = nd.run(r, 1.5f, 0.0f);
    ASSERT_FALSE(out.blocked) << door_lo;
    ASSERT_GE(out.chosen, 0);
    const double y_cross = std::tan(out.direction_rad) * 1.0;
    EXPECT_GT(y_cross, door_lo + 0.2) << door_lo;
    EXPECT_LT(y_cross, door_hi - 0.2) << door_lo;
    EXPECT_NEAR(out.gaps[out.chosen].width_m, 0.9, 0.02);
    expect_directions_in_fov(out);
  }
}

TEST(Nd, DeadEndIsBlocked) {
  Nd nd;
  test::Scene scene = test::corridor(1.4, -5.0, 0.9);
  scene.wall(0.9, -0.7, 0.9, 0.7);
  const NdResult& out = nd.run(scene.scan(), 1.0f, 0.0f);
  EXPECT_TRUE(out.obstacle_in_radius);
  EXPECT_TRUE(out.blocked);
  EXPECT_EQ(out.chosen, -1);
  EXPECT_EQ(out.direction_rad, 0.0f);
  for (size_t k = 0; k < out.gap_count; ++k) EXPECT_FALSE(out.gaps[k].candidate);
}

TEST(Nd, SensorErrorsNeverOpenAGap) {
  // A dead end whose far wall returns 140 error readings straight ahead (a
  // dark or specular patch): unknown is not free, so it stays blocked...
  Nd nd;
  test::Scene scene = test::corridor(1.4, -5.0, 0.9);
  scene.wall(0.9, -0.7, 0.9, 0.7);
  std::vector<float> r = scene.scan();
  const int centre = test::kUrgCount / 2;
  for (int i = centre - 70; i < centre + 70; ++i) {
    r[static_cast<size_t>(i)] = std::numeric_limits<float>::quiet_NaN();
  }
  const NdResult& errors = nd.run(r, 1.0f, 0.0f);
  EXPECT_TRUE(errors.blocked);
  EXPECT_EQ(errors.chosen, -1);
  // ...while the same readings as no-return (an opening) give a gap through it.
  for (int i = centre - 70; i < centre + 70; ++i) {
    r[static_cast<size_t>(i)] = std::numeric_limits<float>::infinity();
  }
  const NdResult& opening = nd.run(r, 1.0f, 0.0f);
  EXPECT_FALSE(opening.blocked);
  ASSERT_GE(opening.chosen, 0);
  EXPECT_NEAR(opening.direction_rad, 0.0f, 0.2f);
}

TEST(Nd, GapWidthIsTheMinimumDistanceNotTheFirstPoints) {
  // Fig. 4.6: the gap-adjacent end points are 0.86 m apart (the vehicle would
  // fit), but a point of the lower side is 0.67 m from the upper side.
  Nd nd;
  test::Scene scene;
  scene.wall(0.6, -0.5, 1.3, -0.3).wall(0.6, 0.2, 0.3, 0.6);
  const std::vector<float> r = scene.scan();
  const NdResult& out = nd.run(r, 1.5f, 0.0f);
  const core::NdGap* middle = nullptr;
  for (size_t k = 0; k < out.gap_count; ++k) {
    if (!out.gaps[k].fov_lo && !out.gaps[k].fov_hi) middle = &out.gaps[k];
  }
  ASSERT_NE(middle, nullptr);
  const double ends =
      std::hypot(middle->end_lo_m.x - middle->end_hi_m.x, middle->end_lo_m.y - middle->end_hi_m.y);
  EXPECT_GT(ends, nd.config.required_width_m());
  EXPECT_NEAR(middle->width_m, 0.673, 0.01);
  EXPECT_FALSE(middle->candidate);
  const auto ref = reference_inner_widths(r, 1.5f, nd.config.required_width_m());
  ASSERT_EQ(ref.size(), 1u);
  EXPECT_NEAR(middle->width_m, ref[0], 1e-6);
  // Never steer through it.
  ASSERT_GE(out.chosen, 0);
  EXPECT_NE(&out.gaps[out.chosen], middle);
  expect_directions_in_fov(out);
}

TEST(Nd, DirectionsOutsideTheFieldOfViewAreBlocked) {
  // A U around the front: only the unseen rear is open.
  Nd nd;
  test::Scene scene;
  scene.wall(0.8, -0.8, 0.8, 0.8).wall(-0.3, -0.8, 0.8, -0.8).wall(-0.3, 0.8, 0.8, 0.8);
  const NdResult& out = nd.run(scene.scan(), 1.0f, 0.0f);
  EXPECT_TRUE(out.blocked);
  ASSERT_EQ(out.gap_count, 2u);
  EXPECT_TRUE(out.gaps[0].fov_lo);
  EXPECT_TRUE(out.gaps[1].fov_hi);
  expect_directions_in_fov(out);
  // Opened wide at the rear-left, the FOV gap is a candidate, steering stays inside the FOV.
  test::Scene open;
  open.wall(0.8, -0.8, 0.8, 0.8).wall(-0.3, -0.8, 0.8, -0.8);
  const NdResult& o2 = nd.run(open.scan(), 1.0f, 0.0f);
  ASSERT_FALSE(o2.blocked);
  EXPECT_TRUE(o2.gaps[o2.chosen].fov_hi);
  EXPECT_GT(o2.direction_rad, 0.5f);
  expect_directions_in_fov(o2);
}

TEST(Nd, HysteresisKeepsTheChoiceBetweenTwoSimilarGaps) {
  // Two doors, left and right of a pillar on the axis.
  auto scene_with_pillar = [](double shift) {
    test::Scene s = test::corridor(2.4);
    s.wall(1.0, -1.2, 1.0, -1.0 + shift).wall(1.0, -0.05 + shift, 1.0, 0.05 + shift);
    s.wall(1.0, 1.0 + shift, 1.0, 1.2);
    return s.scan();
  };
  Nd nd;
  NdState state{};
  state.reset();
  const NdResult& first = nd.run(scene_with_pillar(0.0), 1.6f, 0.0f, &state);
  ASSERT_GE(first.chosen, 0);
  const bool left = first.direction_rad > 0.0f;
  int flips_without = 0;
  float previous_without = first.direction_rad;
  for (int k = 0; k < 20; ++k) {
    // Alternating small perturbations favour one door then the other.
    const double shift = (k % 2 == 0 ? 0.03 : -0.03);
    const std::vector<float> r = scene_with_pillar(shift);
    const NdResult& out = nd.run(r, 1.6f, 0.0f, &state);
    ASSERT_GE(out.chosen, 0);
    EXPECT_EQ(out.direction_rad > 0.0f, left) << k;
    const NdResult& bare = nd.run(r, 1.6f, 0.0f, nullptr);
    if ((bare.direction_rad > 0.0f) != (previous_without > 0.0f)) ++flips_without;
    previous_without = bare.direction_rad;
  }
  EXPECT_GT(flips_without, 10);  // without memory the choice does flip
  // A clearly better door wins despite the hysteresis.
  const double big = left ? 0.35 : -0.35;  // moves the pillar toward the chosen door
  const NdResult& out = nd.run(scene_with_pillar(big), 1.6f, 0.0f, &state);
  ASSERT_GE(out.chosen, 0);
  EXPECT_NE(out.direction_rad > 0.0f, left);
}

TEST(Nd, TJunctionGivesAValidDirection) {
  test::Scene scene;
  scene.wall(-5, -0.7, 1.0, -0.7).wall(-5, 0.7, 1.0, 0.7);
  scene.wall(1.0, -0.7, 1.0, -5).wall(1.0, 0.7, 1.0, 5).wall(2.4, -5, 2.4, 5);
  Nd nd;
  for (double x : {-1.0, 0.0, 0.5, 1.3}) {
    for (float radius : {1.0f, 1.5f}) {
      const NdResult& out = nd.run(scene.scan(x, 0.0, 0.0), radius, 0.0f);
      expect_directions_in_fov(out);
      if (x >= 0.5) {
        EXPECT_FALSE(out.blocked) << x << " " << radius;
      }
    }
  }
}

// Reference low-safety push (nd.hpp): the strongest obstacle point on each
// side of the gap's direction sol, within pi/2 of it and nearer than ds.
double reference_push(const std::vector<float>& r, float radius, double ds, double sol) {
  const double half_pi = 0.5 * M_PI;
  double right = 0.0, left = 0.0;
  for (int i = 0; i < test::kUrgCount; ++i) {
    const float v = r[static_cast<size_t>(i)];
    if (!(v >= test::kUrgRangeMin && v <= test::kUrgRangeMax && v < radius) || v >= ds) continue;
    const double off = std::remainder(test::kUrgAngleMin + i * test::kUrgIncrement - sol, 2 * M_PI);
    if (std::fabs(off) >= half_pi) continue;
    const double closeness = 1.0 - v / ds;
    if (off < 0.0) {
      right = std::max(right, (half_pi + off) * closeness);
    } else {
      left = std::max(left, (half_pi - off) * closeness);
    }
  }
  return right - left;
}

TEST(Nd, LowSafetyPushesAwayFromTheNearSide) {
  // 2.4 m corridor, the vehicle 0.45 m from the right wall: only that wall is inside Ds (0.8 m).
  for (double side : {1.0, -1.0}) {
    test::Scene scene;
    scene.wall(-5, -0.45 * side, 5, -0.45 * side).wall(-5, 1.95 * side, 5, 1.95 * side);
    const std::vector<float> r = scene.scan();
    Nd nd;
    const NdResult& out = nd.run(r, 2.5f, 0.0f);
    ASSERT_GE(out.chosen, 0);
    const double sol = out.gaps[out.chosen].direction_rad;
    EXPECT_GT(out.safety_push_rad * side, 0.1) << side;  // away from the near wall
    EXPECT_NEAR(out.safety_push_rad, reference_push(r, 2.5f, nd.config.security_distance_m, sol),
                1e-3)
        << side;
    EXPECT_NEAR(out.direction_rad, sol + out.safety_push_rad, 1e-6);
    nd.config.security_distance_m = 0.0f;  // off: the gap's own direction
    const NdResult& off = nd.run(r, 2.5f, 0.0f);
    EXPECT_EQ(off.safety_push_rad, 0.0f);
    EXPECT_NEAR(off.direction_rad, sol, 1e-6);
  }
}

TEST(Nd, LowSafetyBalancesTwoNearSides) {
  // Centred in a 1.2 m pipe both walls are inside Ds: the pushes cancel;
  // off centre the nearer wall wins and the push points to the centre.
  for (double y : {0.0, 0.1, -0.1, 0.2, -0.2}) {
    const std::vector<float> r = test::corridor(1.2).scan(0.0, y, 0.0);
    Nd nd;
    const NdResult& out = nd.run(r, 2.5f, 0.0f);
    ASSERT_GE(out.chosen, 0) << y;
    const double sol = out.gaps[out.chosen].direction_rad;
    EXPECT_NEAR(out.safety_push_rad, reference_push(r, 2.5f, nd.config.security_distance_m, sol),
                1e-3)
        << y;
    if (y == 0.0) {
      EXPECT_NEAR(out.safety_push_rad, 0.0, 0.03);
    } else {
      EXPECT_LT(out.safety_push_rad * y, -0.001) << y;  // y > 0: nearer the left wall, push right
    }
  }
}

TEST(Nd, GapsAreScoredAgainstTheHeadingNotTheGoal) {
  // The post scene with goals on either side: every candidate's score is the
  // width term minus |direction| (the heading is 0), whatever the goal.
  test::Scene scene;
  scene.wall(-5, -1.1, 5, -1.1).wall(-5, 1.5, 5, 1.5).circle(1.0, 0.0, 0.15);
  const std::vector<float> r = scene.scan();
  Nd nd;
  const double req = nd.config.required_width_m();
  for (float goal : {-0.9f, -0.3f, 0.0f, 0.4f, 0.9f}) {
    const NdResult& out = nd.run(r, 1.6f, goal);
    ASSERT_GE(out.chosen, 0) << goal;
    int candidates = 0;
    for (size_t k = 0; k < out.gap_count; ++k) {
      const core::NdGap& g = out.gaps[k];
      if (!g.candidate) continue;
      ++candidates;
      const double expected = nd.config.width_gain_rad_per_m *
                                  std::min(g.width_m - req, double{nd.config.width_cap_m}) -
                              std::fabs(g.direction_rad);
      EXPECT_NEAR(g.score, expected, 1e-5) << goal << " gap " << k;
      EXPECT_LE(g.score, out.gaps[out.chosen].score) << goal;
    }
    EXPECT_GE(candidates, 2) << goal;
  }
}

TEST(Nd, EmptySectorRulesFollowTheirDefinition) {
  // Random posts and boxes: every gap with an empty safe sector goes through
  // the minimum-distance midpoint when it lies in the free sector, else
  // through the middle of the two clearance bounds.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Nd nd;
  nd.config.axis_lookahead_m = 0.0f;  // these rules alone (axis pursuit: below)
  int midpoint = 0, balanced = 0;
  for (int trial = 0; trial < 300; ++trial) {
    test::Scene scene = test::corridor(1.6 + 0.8 * std::fabs(u(rng)));
    for (int k = 0; k < 3; ++k) {
      const double x = 0.6 + 0.8 * std::fabs(u(rng)), y = 0.8 * u(rng);
      if (k % 2 == 0) {
        scene.circle(x, y, 0.05 + 0.1 * std::fabs(u(rng)));
      } else {
        scene.box(x, y, x + 0.3, y + 0.3);
      }
    }
    const NdResult& out = nd.run(scene.scan(0.0, 0.2 * u(rng), 0.3 * u(rng)), 2.0f, 0.0f);
    for (size_t k = 0; k < out.gap_count; ++k) {
      const core::NdGap& g = out.gaps[k];
      if (g.rule == core::NdRule::kSector) {
        EXPECT_LE(g.sector_lo_rad, g.sector_hi_rad);
        EXPECT_GE(g.direction_rad, g.sector_lo_rad - 1e-6);
        EXPECT_LE(g.direction_rad, g.sector_hi_rad + 1e-6);
        continue;
      }
      EXPECT_GT(g.sector_lo_rad, g.sector_hi_rad);
      if (g.rule == core::NdRule::kMidpoint) {
        ++midpoint;
        const double mx = 0.5 * (g.closest_lo_m.x + g.closest_hi_m.x);
        const double my = 0.5 * (g.closest_lo_m.y + g.closest_hi_m.y);
        EXPECT_NEAR(g.direction_rad, std::atan2(my, mx), 1e-3);
      } else {
        ASSERT_EQ(g.rule, core::NdRule::kBalanced);
        ++balanced;
        EXPECT_NEAR(g.direction_rad, 0.5 * (g.sector_lo_rad + g.sector_hi_rad), 1e-6);
      }
    }
  }
  EXPECT_GT(midpoint, 0);
  EXPECT_GT(balanced, 0);
}

TEST(Nd, NarrowDoorIsApproachedOnItsCentreLine) {
  // A 1.0 m door in a wall 2 m ahead, its centre 0.4 m to the left: the
  // direction is toward the centre line's point L = 0.6 m ahead (atan(0.4 /
  // 0.6)), steeper than toward the door's midpoint (atan(0.4 / 2)), so that
  // the vehicle is on the line before the door. Within L of the door the
  // midpoint rules take over.
  Nd nd;
  ASSERT_FLOAT_EQ(nd.config.axis_lookahead_m, 0.6f);
  for (double wall_x : {2.0, 0.5}) {
    test::Scene scene = test::corridor(3.0, -5.0, wall_x);
    scene.wall(wall_x, -1.5, wall_x, -0.1).wall(wall_x, 0.9, wall_x, 1.5);
    const NdResult& out = nd.run(scene.scan(), 2.5f, 0.0f);
    ASSERT_GE(out.chosen, 0) << wall_x;
    const core::NdGap& g = out.gaps[out.chosen];
    EXPECT_NEAR(g.width_m, 1.0, 0.03);
    if (wall_x > 1.0) {
      EXPECT_EQ(g.rule, core::NdRule::kAxis);
      EXPECT_NEAR(g.direction_rad, std::atan2(0.4, 0.6), 0.03);
    } else {
      EXPECT_NE(g.rule, core::NdRule::kAxis);
    }
  }
}

TEST(Nd, AxisRuleFollowsItsDefinition) {
  // Random narrow openings between boxes, seen from random poses: a gap gets
  // kAxis exactly when both sides are obstacles, w_req <= width < 2 w_req and
  // the midpoint lies farther than L along the gap's normal; its direction
  // is then toward (lateral t + L n), in double precision.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Nd nd;
  const double lookahead = nd.config.axis_lookahead_m;
  const double required = nd.config.required_width_m();
  int axis = 0, near = 0;
  for (int trial = 0; trial < 300; ++trial) {
    test::Scene scene = test::corridor(3.0);
    const double x = 0.3 + 1.8 * std::fabs(u(rng)), y = 0.5 * u(rng),
                 w = 0.8 + 0.6 * std::fabs(u(rng));
    scene.box(x, -1.5, x + 0.15, y - 0.5 * w).box(x, y + 0.5 * w, x + 0.15, 1.5);
    const NdResult& out = nd.run(scene.scan(0.0, 0.2 * u(rng), 0.4 * u(rng)), 2.5f, 0.0f);
    for (size_t k = 0; k < out.gap_count; ++k) {
      const core::NdGap& g = out.gaps[k];
      const double mx = 0.5 * (g.closest_lo_m.x + g.closest_hi_m.x);
      const double my = 0.5 * (g.closest_lo_m.y + g.closest_hi_m.y);
      const double tx = (g.closest_hi_m.x - g.closest_lo_m.x) / g.width_m;
      const double ty = (g.closest_hi_m.y - g.closest_lo_m.y) / g.width_m;
      double nx = ty, ny = -tx;
      if (nx * mx + ny * my < 0) nx = -nx, ny = -ny;
      const double depth = nx * mx + ny * my;
      const bool narrow = !g.fov_lo && !g.fov_hi && g.width_m < 2 * required;
      if (narrow && depth > lookahead + 1e-4) {
        ASSERT_EQ(g.rule, core::NdRule::kAxis) << trial << " gap " << k;
        ++axis;
        const double lateral = tx * mx + ty * my;
        EXPECT_NEAR(g.direction_rad,
                    std::atan2(lateral * ty + lookahead * ny, lateral * tx + lookahead * nx), 1e-3);
      } else if (!narrow || depth < lookahead - 1e-4) {
        EXPECT_NE(g.rule, core::NdRule::kAxis) << trial << " gap " << k;
        if (narrow) ++near;
      }
    }
  }
  EXPECT_GT(axis, 50);
  EXPECT_GT(near, 10);
}

TEST(Nd, RejectsBadArguments) {
  Nd nd;
  const std::vector<float> r = test::corridor(2.0).scan();
  core::ScanView v = test::urg_view(r);
  EXPECT_EQ(core::nd_compute(nd.config, v, 0.0f, 0.0f, nullptr, nd.ws.get(), nd.out.get()),
            Status::kInvalidArgument);
  EXPECT_EQ(core::nd_compute(nd.config, v, 1.0f, NAN, nullptr, nd.ws.get(), nd.out.get()),
            Status::kInvalidArgument);
  EXPECT_EQ(core::nd_compute(nd.config, v, 1.0f, 0.0f, nullptr, nullptr, nd.out.get()),
            Status::kInvalidArgument);
  v.angle_increment_rad = -v.angle_increment_rad;
  EXPECT_EQ(core::nd_compute(nd.config, v, 1.0f, 0.0f, nullptr, nd.ws.get(), nd.out.get()),
            Status::kInvalidArgument);
}

TEST(Nd, ManyObstaclesStayWithinCapacity) {
  // 100 thin posts 0.8 m away with free space between them: more obstacles
  // than capacity, so the last ones merge and the result says so.
  test::Scene scene;
  for (int k = 0; k < 100; ++k) {
    const double a = -2.0 + 0.04 * k;
    scene.circle(0.8 * std::cos(a), 0.8 * std::sin(a), 0.005);
  }
  Nd nd;
  nd.config.vehicle_diameter_m = 0.01f;
  nd.config.margin_m = 0.0f;
  const NdResult& out = nd.run(scene.scan(), 1.0f, 0.0f);
  EXPECT_TRUE(out.truncated);
  EXPECT_EQ(out.obstacle_count, core::kNdMaxObstacles);
  EXPECT_LE(out.gap_count, core::kNdMaxGaps);
  expect_directions_in_fov(out);
}

}  // namespace
}  // namespace pasillo
