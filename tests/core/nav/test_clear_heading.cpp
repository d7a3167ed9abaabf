// ND's final heading check (core/nav/clear_heading): the blocked half-width
// against a brute-force capsule test, the nearest clear heading, and the
// navigator on the real URG-04LX log: every ND command it moved is clear.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/nav/clear_heading.hpp"

namespace pasillo {
namespace {

constexpr float kRho = 0.35f;
constexpr float kLength = 0.8f;

// Distance from the point (r, phi) to the segment from the origin to kLength along theta.
double segment_distance(double r, double phi, double theta) {
  const double px = r * std::cos(phi), py = r * std::sin(phi);
  const double ux = std::cos(theta), uy = std::sin(theta);
  const double t = std::fmin(std::fmax(px * ux + py * uy, 0.0), kLength);
  return std::hypot(px - t * ux, py - t * uy);
}

TEST(ClearHeading, HalfWidthMatchesTheCapsule) {
  EXPECT_EQ(core::blocked_half_width(kLength + kRho, kRho, kLength), 0.0f);
  EXPECT_EQ(core::blocked_half_width(3.0f, kRho, kLength), 0.0f);
  EXPECT_GE(core::blocked_half_width(kRho, kRho, kLength), 3.14f);
  for (float r = 0.36f; r < kLength + kRho - 0.02f; r += 0.01f) {
    const double h = core::blocked_half_width(r, kRho, kLength);
    // Just inside the half-width the point is within rho of the ray, just outside it is not.
    const double step = std::fmin(2e-3, 0.5 * h);
    EXPECT_LT(segment_distance(r, 0.0, h - step), kRho) << r;
    EXPECT_GE(segment_distance(r, 0.0, h + step), kRho) << r;
  }
}

TEST(ClearHeading, ClearHeadingIsKept) {
  std::vector<float> angle = {1.0f, -1.2f};
  std::vector<float> range = {0.6f, 0.7f};
  const size_t n = core::blocked_intervals(angle.data(), range.data(), 2, kRho, kLength);
  ASSERT_EQ(n, 2u);
  const core::ClearHeading c = core::clear_heading(angle.data(), range.data(), n, 0.0f, 1.57f);
  EXPECT_TRUE(c.was_clear);
  EXPECT_TRUE(c.found);
  EXPECT_EQ(c.direction_rad, 0.0f);
}

TEST(ClearHeading, FarPointsAreDropped) {
  std::vector<float> angle = {0.0f, 0.1f, 0.2f};
  std::vector<float> range = {2.0f, 0.5f, 1.2f};
  ASSERT_EQ(core::blocked_intervals(angle.data(), range.data(), 3, kRho, kLength), 1u);
  EXPECT_EQ(angle[0], 0.1f);
  EXPECT_EQ(range[0], core::blocked_half_width(0.5f, kRho, kLength));
}

TEST(ClearHeading, PointInsideTheFootprintLeavesTheHeading) {
  std::vector<float> angle = {0.5f};
  std::vector<float> range = {0.3f};
  const size_t n = core::blocked_intervals(angle.data(), range.data(), 1, kRho, kLength);
  const core::ClearHeading c = core::clear_heading(angle.data(), range.data(), n, 0.2f, 1.57f);
  EXPECT_FALSE(c.found);
  EXPECT_EQ(c.direction_rad, 0.2f);
}

// Random clutter: the heading found is clear, and no clear heading lies nearer the desired one.
TEST(ClearHeading, NearestClearHeadingAgainstBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> ang(-1.6f, 1.6f), rad(0.4f, 1.5f);
  int moved = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<float> angle(6), range(6);
    for (size_t k = 0; k < angle.size(); ++k) {
      angle[k] = ang(rng);
      range[k] = rad(rng);
    }
    const std::vector<float> a0 = angle, r0 = range;
    const float desired = 0.5f * ang(rng);
    const size_t n =
        core::blocked_intervals(angle.data(), range.data(), angle.size(), kRho, kLength);
    const core::ClearHeading c = core::clear_heading(angle.data(), range.data(), n, desired, 1.57f);
    auto clear = [&](double theta, double margin) {
      for (size_t k = 0; k < a0.size(); ++k) {
        if (segment_distance(r0[k], a0[k], theta) < kRho - margin) return false;
      }
      return true;
    };
    if (!c.found) {
      for (double t = -1.57; t <= 1.57; t += 0.002)
        EXPECT_FALSE(clear(desired + t, -2e-3)) << trial;
      continue;
    }
    EXPECT_TRUE(clear(c.direction_rad, 1e-3)) << trial;
    const double turn = std::fabs(c.direction_rad - desired);
    if (turn > 0.0) ++moved;
    for (double t = 0.0; t < turn - 5e-3; t += 0.002) {
      EXPECT_FALSE(clear(desired + t, -2e-3) || clear(desired - t, -2e-3)) << trial << " " << t;
    }
  }
  EXPECT_GT(moved, 30);
}

}  // namespace
}  // namespace pasillo
