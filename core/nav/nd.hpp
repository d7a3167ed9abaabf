// Simplified Nearness Diagram (thesis 4.2.2; Minguez & Montano, IEEE T-RA
// 20(1), 2004): gaps between the obstacles inside the safety radius, gap width
// as the minimum distance between its two sides, steering through the best gap.
//
// Definitions (robot frame, scan angles increasing counter-clockwise):
// - Goal: goal_rad, or 0 (the heading) when |goal_rad| > kNdAxisGoalLimitRad.
// - Obstacle point: a usable reading (ScanView::is_usable) with range below
//   the safety radius R. Every other reading (+inf, NaN, far) is free.
// - Obstacle: a maximal run of obstacle points in scan order (free readings in
//   between are skipped) in which consecutive points are closer than the
//   required width w_req = vehicle_diameter_m + margin_m. An opening whose end
//   points are closer than w_req cannot be passed (the minimum distance is at
//   most the end-point distance), so it never splits an obstacle; a depth jump
//   of w_req or more between adjacent readings does.
// - Field of view: directions outside [angle_min, angle_max] are unseen and
//   count as blocked. Each FOV edge acts as a side made of one virtual point
//   at distance R on the first (last) ray; it bounds a gap only when at least
//   one free reading lies between it and the first (last) obstacle.
// - Gap: the free sector between two consecutive sides. Its width is the
//   minimum Euclidean distance between any point of one side and any point of
//   the other (all obstacle points of both side obstacles inside R; fig.
//   4.6(b)), found exactly with a bounding-box branch and bound over blocks of
//   16 points. A gap is a candidate when width >= w_req.
// - Direction through a gap: let c = w_req/2 and d(r) = asin(min(1, c/r)). The
//   safe sector is [lo, hi] with lo = max over the lower side of (phi + d(r))
//   and hi = min over the upper side of (phi - d(r)): rays inside it pass every
//   side point at a distance >= c. If it is not empty the direction is the goal
//   clamped to it (straight to the goal when it is free, else skirting the side
//   nearest the goal, as ND's wide-valley rule). If it is empty (narrow or
//   skewed gap) the direction goes through the midpoint of the segment that
//   realises the minimum distance (thesis), or, when that midpoint falls
//   outside the free sector, through the middle of the two clearance bounds,
//   (lo + hi) / 2: equal angular shortfall from both sides (kBalanced; the
//   bisector of the free sector it replaced passed a near box corner).
// - Narrow gap (ND's narrow region: two obstacle sides, width < 2 w_req),
//   with axis_lookahead_m L > 0: its axis is the line through the midpoint M
//   of the minimum-distance segment, perpendicular to it (a door's centre
//   line). While the gap is farther than L along that line the direction is
//   pure pursuit of the axis: toward the axis point L beyond the robot's foot
//   on it (kAxis), so that a yaw-only vehicle lines up and crosses on the
//   centre line instead of at an angle; nearer, the rules above apply.
// - Choice: score = width_gain_rad_per_m * min(width - w_req, width_cap_m)
//   - |direction| [rad]: against the current heading (0), not the goal, so
//   that an obstacle that swings the goal (the principal axis) does not swap
//   the ranking of two gaps from scan to scan; the highest wins. Hysteresis:
//   the candidate whose direction is nearest the previous choice (within
//   hysteresis_match_rad) is kept unless another scores more than
//   hysteresis_margin_rad above it.
// - Low safety (ND's LS1/LS2): obstacle points nearer than
//   security_distance_m Ds and within pi/2 of the chosen direction push it
//   away: for the strongest point on each side, (pi/2 - |offset|)(1 - r/Ds);
//   right-side points push left, left-side points push right, so both sides
//   balance (NdResult::safety_push_rad). The hysteresis remembers the gap's
//   direction before the push.
// - Blocked: some obstacle point inside R and no candidate gap.
#ifndef PASILLO_CORE_NAV_ND_HPP
#define PASILLO_CORE_NAV_ND_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/params.hpp"
#include "core/common/scan.hpp"
#include "core/common/status.hpp"
#include "core/nav/drift_estimator.hpp"

namespace pasillo {
namespace core {

/// ND's goal is goal_rad (the principal axis) while |goal_rad| <= this, else
/// the heading (0) [rad]: an axis across the robot (a wall or an obstacle row
/// ahead) is ambiguous by pi and flips sign between scans, so it tells no way
/// to go. Inside nd_compute so that every ND host (Navigator, the firmware's
/// pipeline) applies it.
constexpr float kNdAxisGoalLimitRad = 1.0f;

/// Largest number of gaps one scan reports.
constexpr size_t kNdMaxGaps = 64;
/// Largest number of obstacles; points past the last one merge into it.
constexpr size_t kNdMaxObstacles = kNdMaxGaps - 1;
/// Points per block of the minimum-distance branch and bound.
constexpr size_t kNdBlock = 16;

/// Simplified ND parameters (NavigatorConfig::nd). Ranges and docs: kNdParams.
struct NdConfig {
  float vehicle_diameter_m = 0.7f;      ///< [m] overall diameter with propellers
  float margin_m = 0.1f;                ///< [m] extra width a gap must have
  float width_gain_rad_per_m = 3.0f;    ///< [rad/m] score per metre of spare width
  float width_cap_m = 0.5f;             ///< [m] spare width beyond this earns nothing
  float hysteresis_margin_rad = 0.15f;  ///< [rad] score a new gap needs over the kept one
  float hysteresis_match_rad = 0.3f;    ///< [rad] max direction change that is the same gap
  float security_distance_m = 0.8f;     ///< [m] Ds: nearer points push the direction away (0: off)
  float axis_lookahead_m =
      0.6f;  ///< [m] narrow gap: pursue its centre line this far ahead (0: off)

  /// Width a gap needs: vehicle_diameter_m + margin_m [m].
  float required_width_m() const { return vehicle_diameter_m + margin_m; }
  /// Ok, or the offending field ("nd.<name>") and why: kNdParams' check.
  ConfigCheck validate() const;
};

/// The description of NdConfig (core/nav/nav_params.cpp).
extern const ParamTable kNdParams;

/// How a gap's direction was obtained.
enum class NdRule : uint8_t {
  kSector = 0,    ///< goal clamped to the non-empty safe sector
  kMidpoint = 1,  ///< through the midpoint of the minimum-distance segment
  kBalanced = 2,  ///< empty sector, midpoint outside the free sector: (lo + hi) / 2
  kAxis = 3,      ///< narrow gap: pursuit of the gap's axis (the door's centre line)
};

/// One gap, with what a viewer draws.
struct NdGap {
  Point2 end_lo_m;      ///< gap-adjacent point of the lower-angle side (FOV: virtual point) [m]
  Point2 end_hi_m;      ///< gap-adjacent point of the higher-angle side [m]
  Point2 closest_lo_m;  ///< lower-side point realising the minimum distance [m]
  Point2 closest_hi_m;  ///< higher-side point realising the minimum distance [m]
  Point2 target_m;      ///< point the direction passes through [m]
  float width_m;        ///< minimum distance between the two sides [m]
  float sector_lo_rad;  ///< lower bound of the safe sector [rad]
  float sector_hi_rad;  ///< upper bound of the safe sector (< lo: empty) [rad]
  float direction_rad;  ///< steering direction through the gap [rad]
  float score;          ///< choice score, higher is better (candidates only) [rad]
  uint16_t index_lo;    ///< scan index of end_lo_m (FOV side: 0)
  uint16_t index_hi;    ///< scan index of end_hi_m (FOV side: count - 1)
  bool fov_lo;          ///< lower side is the FOV edge
  bool fov_hi;          ///< higher side is the FOV edge
  bool candidate;       ///< width_m >= required width
  NdRule rule;          ///< how direction_rad was obtained
};

/// Result of one ND step.
struct NdResult {
  NdGap gaps[kNdMaxGaps];   ///< gaps in scan order
  size_t gap_count;         ///< valid entries of gaps
  int32_t chosen;           ///< index into gaps, -1 when none
  float direction_rad;      ///< chosen direction (gap's + push); goal when nothing is inside R; 0
                            ///< when blocked [rad]
  float safety_push_rad;    ///< low-safety push added to the gap's direction [rad]
  Point2 chosen_point_m;    ///< chosen gap's target point [m]
  float goal_rad;           ///< goal direction used (0 when |goal| > kNdAxisGoalLimitRad) [rad]
  float required_width_m;   ///< vehicle_diameter_m + margin_m [m]
  float nearest_m;          ///< nearest obstacle point (+inf when none) [m]
  size_t obstacle_points;   ///< obstacle points inside R
  size_t obstacle_count;    ///< obstacles (clusters) inside R
  bool obstacle_in_radius;  ///< some usable reading lies inside R
  bool blocked;             ///< obstacles inside R and no candidate gap
  bool truncated;           ///< obstacle capacity exceeded (extra obstacles merged)
  bool pocket;              ///< blocked at R, steered by the pocket rule (nd_pocket.hpp)
};

/// Memory between scans for the hysteresis; zero-initialise, or reset().
struct NdState {
  bool valid;           ///< a gap was chosen on the previous scan
  float direction_rad;  ///< its direction [rad]

  /// Forgets the previous choice.
  void reset() {
    valid = false;
    direction_rad = 0.0f;
  }
};

/// Axis-aligned box of a block of points [m].
struct NdBox {
  float x_min, x_max, y_min, y_max;
};

/// Caller-provided scratch for nd_compute (about 60 KB; keep it off small stacks).
struct NdWorkspace {
  Point2 point[kMaxScanReadings];                 ///< obstacle points [m]
  float range_m[kMaxScanReadings];                ///< their ranges [m]
  float angle_rad[kMaxScanReadings];              ///< their angles [rad]
  uint16_t index[kMaxScanReadings];               ///< their scan indices
  uint8_t free_before[kMaxScanReadings];          ///< 1 when a free reading lies between it and the
                                                  ///< previous point
  uint16_t obstacle_begin[kNdMaxObstacles];       ///< first point of each obstacle
  uint16_t obstacle_end[kNdMaxObstacles];         ///< one past its last point
  NdBox box_lo[kMaxScanReadings / kNdBlock + 1];  ///< block boxes of the lower side
  NdBox box_hi[kMaxScanReadings / kNdBlock + 1];  ///< block boxes of the higher side
  DriftWorkspace drift;  ///< the navigator's previous scan, for its drift estimate (not ND's:
                         ///< kept between steps, here so that every method's one storage holds it)
};

/// Runs the simplified ND on scan with safety radius R = safety_radius_m [m]
/// ((0, 20]) toward goal_rad [rad] (usually the principal axis). state may be
/// null (no hysteresis); it is updated with the choice. Needs count <=
/// kMaxScanReadings and angle_increment_rad > 0; returns kInvalidArgument
/// otherwise or for a bad config; kOk with out->blocked when no gap fits.
Status nd_compute(const NdConfig& config, const ScanView& scan, float safety_radius_m,
                  float goal_rad, NdState* state, NdWorkspace* workspace, NdResult* out);

/// Minimum distance between point sets lo[0..n_lo) and hi[0..n_hi), exact,
/// by bounding-box branch and bound; the pair is written to *i_lo, *i_hi [m].
float nd_min_distance(const Point2* lo, size_t n_lo, const Point2* hi, size_t n_hi, NdBox* box_lo,
                      NdBox* box_hi, size_t* i_lo, size_t* i_hi);

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_ND_HPP
