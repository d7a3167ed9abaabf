// Nearest clear heading: from the desired heading, step to the far edge of
// every blocked interval that contains it, upward and downward; the nearer wins.
#include "core/nav/clear_heading.hpp"

#include "core/common/math.hpp"
#include "core/nav/scan_rays.hpp"

namespace pasillo {
namespace core {

namespace {

// Enough for any real scan: each step leaves at least one interval for good.
constexpr int kMaxSteps = 64;
// Added to each step so that rounding cannot leave the heading on an edge [rad].
constexpr float kEdgeRad = 1e-4f;

// Turn [rad] from theta to the nearest clear heading in direction sign
// (+1 up, -1 down), or a value above limit when none lies within limit.
float turn_to_clear(const float* centre, const float* half, size_t n, float theta, float sign,
                    float limit) {
  float turn = 0.0f;
  for (int step = 0; step < kMaxSteps; ++step) {
    const float heading = theta + sign * turn;
    float leave = 0.0f;  // largest turn that leaves an interval containing the heading
    for (size_t k = 0; k < n; ++k) {
      const float offset = sign * wrap_angle(centre[k] - heading);
      if (offset > -half[k] && offset < half[k]) leave = max_f(leave, half[k] + offset);
    }
    if (leave <= 0.0f) return turn;
    turn += leave + kEdgeRad;
    if (turn > limit) break;
  }
  return 2.0f * limit + 1.0f;
}

}  // namespace

float blocked_half_width(float range_m, float rho_m, float length_m) {
  if (!(range_m < length_m + rho_m)) return 0.0f;
  if (range_m <= rho_m) return kPi;
  const float r2 = range_m * range_m;
  if (r2 <= length_m * length_m + rho_m * rho_m) return asin_unit_approx(rho_m / range_m);
  const float c = (r2 + length_m * length_m - rho_m * rho_m) / (2.0f * range_m * length_m);
  return 0.5f * kPi - asin_unit_approx(min_f(c, 1.0f));
}

size_t blocked_intervals(float* angle_rad, float* range_m, size_t n, float rho_m, float length_m) {
  size_t kept = 0;
  for (size_t k = 0; k < n; ++k) {
    const float h = blocked_half_width(range_m[k], rho_m, length_m);
    if (h <= 0.0f) continue;
    angle_rad[kept] = angle_rad[k];
    range_m[kept] = h;
    ++kept;
  }
  return kept;
}

ClearHeading clear_heading(const float* centre_rad, const float* half_width_rad, size_t n,
                           float desired_rad, float max_turn_rad) {
  ClearHeading out{desired_rad, false, false};
  for (size_t k = 0; k < n; ++k) {
    if (half_width_rad[k] >= kPi) return out;  // inside the footprint: no heading is clear
  }
  const float up = turn_to_clear(centre_rad, half_width_rad, n, desired_rad, 1.0f, max_turn_rad);
  if (up == 0.0f) {
    out.was_clear = true;
    out.found = true;
    return out;
  }
  const float down = turn_to_clear(centre_rad, half_width_rad, n, desired_rad, -1.0f, max_turn_rad);
  const float turn = min_f(up, down);
  if (turn > max_turn_rad) return out;
  out.direction_rad = wrap_angle(up <= down ? desired_rad + up : desired_rad - down);
  out.found = true;
  return out;
}

}  // namespace core
}  // namespace pasillo
