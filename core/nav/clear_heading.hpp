// ND's final direction check (docs/ALGORITHMS.md section 5, step 10): the
// heading commanded must leave the vehicle's footprint clear of every obstacle
// point over the first stretch along it; when it does not, the nearest heading
// that does, found by walking out of the blocked angular intervals.
//
// A point at range r and angle phi lies within rho of the segment from the
// sensor to L along heading theta exactly when |wrap(phi - theta)| < h(r):
//   h(r) = asin(rho / r)                              for r^2 <= L^2 + rho^2,
//   h(r) = acos((r^2 + L^2 - rho^2) / (2 r L))        for r < L + rho,
// and never for r >= L + rho (the capsule's tangent, then its end cap).
#ifndef PASILLO_CORE_NAV_CLEAR_HEADING_HPP
#define PASILLO_CORE_NAV_CLEAR_HEADING_HPP

#include <stddef.h>

namespace pasillo {
namespace core {

/// What the check did to a heading.
struct ClearHeading {
  float direction_rad;  ///< the heading to command [rad]
  bool was_clear;       ///< the desired heading was clear already
  bool found;           ///< a clear heading within max_turn_rad was found (or was_clear)
};

/// Half-width of the headings a point at range_m blocks for a footprint of
/// radius rho_m over length_m (0 when it blocks none; pi when it is inside) [rad].
float blocked_half_width(float range_m, float rho_m, float length_m);

/// Keeps, in place and in order, the points of (angle_rad[k], range_m[k]),
/// k < n, that block some heading, and replaces each range by its half-width
/// (blocked_half_width); returns how many were kept.
size_t blocked_intervals(float* angle_rad, float* range_m, size_t n, float rho_m, float length_m);

/// Nearest heading to desired_rad outside every interval
/// (centre_rad[k] - half_width_rad[k], centre_rad[k] + half_width_rad[k]),
/// k < n, searched up to max_turn_rad either way; unchanged (found = false)
/// when there is none.
ClearHeading clear_heading(const float* centre_rad, const float* half_width_rad, size_t n,
                           float desired_rad, float max_turn_rad);

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_CLEAR_HEADING_HPP
