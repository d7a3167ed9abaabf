// Simplified ND: one pass collects the obstacle points inside the safety
// radius, a second groups them, then every gap gets an exact minimum width,
// a safe sector and a direction; the best candidate wins, with hysteresis.
#include "core/nav/nd.hpp"

#include "core/common/math.hpp"
#include "core/nav/scan_rays.hpp"

namespace pasillo {
namespace core {

namespace {

constexpr float kHalfPi = 0.5f * kPi;

size_t min_size(size_t a, size_t b) {
  return a < b ? a : b;
}

float dist2(Point2 a, Point2 b) {
  const float dx = a.x - b.x;
  const float dy = a.y - b.y;
  return dx * dx + dy * dy;
}

void fill_boxes(const Point2* p, size_t n, NdBox* boxes) {
  for (size_t b = 0; b * kNdBlock < n; ++b) {
    const size_t end = min_size(n, (b + 1) * kNdBlock);
    NdBox box{p[b * kNdBlock].x, p[b * kNdBlock].x, p[b * kNdBlock].y, p[b * kNdBlock].y};
    for (size_t i = b * kNdBlock + 1; i < end; ++i) {
      box.x_min = min_f(box.x_min, p[i].x);
      box.x_max = max_f(box.x_max, p[i].x);
      box.y_min = min_f(box.y_min, p[i].y);
      box.y_max = max_f(box.y_max, p[i].y);
    }
    boxes[b] = box;
  }
}

float box_dist2(const NdBox& a, const NdBox& b) {
  const float dx = max_f(0.0f, max_f(a.x_min - b.x_max, b.x_min - a.x_max));
  const float dy = max_f(0.0f, max_f(a.y_min - b.y_max, b.y_min - a.y_max));
  return dx * dx + dy * dy;
}

float point_box_dist2(Point2 p, const NdBox& b) {
  const float dx = max_f(0.0f, max_f(b.x_min - p.x, p.x - b.x_max));
  const float dy = max_f(0.0f, max_f(b.y_min - p.y, p.y - b.y_max));
  return dx * dx + dy * dy;
}

// Angular half-width of the cone of directions passing within c of a point at range r.
float clearance_angle(float c, float r) {
  return r <= c ? kHalfPi : asin_unit_approx(c / r);
}

// An upper bound of clearance_angle without the arcsine: asin(x) <= (pi/2) x,
// plus the approximation's error (< 7e-5 rad), so skipping on it is exact.
float clearance_bound(float c, float r) {
  return r <= c ? kHalfPi : kHalfPi * (c / r) + 1e-4f;
}

// One side of a gap: an obstacle's points, or the FOV edge's virtual point.
struct Side {
  const Point2* points;
  const float* range_m;
  const float* angle_rad;
  size_t count;
  bool fov;
};

// ND's low-safety rules (LS1/LS2): obstacle points nearer than ds [m] within
// pi/2 of direction sol push it away, by (pi/2 - |angle off sol|) * (1 - r/ds)
// for the strongest point on each side; a point on the right (lower angle)
// pushes left (+), one on the left pushes right (-), both sides balance.
float safety_push(const NdWorkspace& ws, size_t np, float ds, float sol) {
  if (!(ds > 0.0f)) return 0.0f;
  float push_right = 0.0f;  // from points on the right: turn left
  float push_left = 0.0f;   // from points on the left: turn right
  for (size_t k = 0; k < np; ++k) {
    if (ws.range_m[k] >= ds) continue;
    const float off = wrap_angle(ws.angle_rad[k] - sol);
    if (abs_f(off) >= kHalfPi) continue;
    const float closeness = 1.0f - ws.range_m[k] / ds;
    if (off < 0.0f) {
      push_right = max_f(push_right, (kHalfPi + off) * closeness);
    } else {
      push_left = max_f(push_left, (kHalfPi - off) * closeness);
    }
  }
  return push_right - push_left;
}

// nd_min_distance on boxes already filled (fill_boxes) for both sides.
float min_distance_boxed(const Point2* lo, size_t n_lo, const Point2* hi, size_t n_hi,
                         const NdBox* box_lo, const NdBox* box_hi, size_t* i_lo, size_t* i_hi);

}  // namespace

ConfigCheck NdConfig::validate() const {
  return params_check(kNdParams, this, "nd.");
}

float nd_min_distance(const Point2* lo, size_t n_lo, const Point2* hi, size_t n_hi, NdBox* box_lo,
                      NdBox* box_hi, size_t* i_lo, size_t* i_hi) {
  fill_boxes(lo, n_lo, box_lo);
  fill_boxes(hi, n_hi, box_hi);
  return min_distance_boxed(lo, n_lo, hi, n_hi, box_lo, box_hi, i_lo, i_hi);
}

namespace {

float min_distance_boxed(const Point2* lo, size_t n_lo, const Point2* hi, size_t n_hi,
                         const NdBox* box_lo, const NdBox* box_hi, size_t* i_lo, size_t* i_hi) {
  size_t best_lo = n_lo - 1;
  size_t best_hi = 0;
  float best = dist2(lo[best_lo], hi[best_hi]);
  const size_t blocks_lo = (n_lo + kNdBlock - 1) / kNdBlock;
  const size_t blocks_hi = (n_hi + kNdBlock - 1) / kNdBlock;
  // Blocks nearest the gap first, so that a good bound is found early.
  for (size_t bl = blocks_lo; bl-- > 0;) {
    for (size_t bh = 0; bh < blocks_hi; ++bh) {
      if (box_dist2(box_lo[bl], box_hi[bh]) >= best) continue;
      const size_t end_lo = min_size(n_lo, (bl + 1) * kNdBlock);
      const size_t end_hi = min_size(n_hi, (bh + 1) * kNdBlock);
      for (size_t a = end_lo; a-- > bl * kNdBlock;) {
        // No pair of this point with the block can beat the best (exact: float
        // subtraction is monotone, so the box bound is a true lower bound).
        if (point_box_dist2(lo[a], box_hi[bh]) >= best) continue;
        for (size_t b = bh * kNdBlock; b < end_hi; ++b) {
          const float d = dist2(lo[a], hi[b]);
          if (d < best) {
            best = d;
            best_lo = a;
            best_hi = b;
          }
        }
      }
    }
  }
  *i_lo = best_lo;
  *i_hi = best_hi;
  return sqrt_f(best);
}

}  // namespace

Status nd_compute(const NdConfig& config, const ScanView& scan, float safety_radius_m,
                  float goal_rad, NdState* state, NdWorkspace* workspace, NdResult* out) {
  if (out == nullptr || workspace == nullptr) return Status::kInvalidArgument;
  out->gap_count = 0;
  out->chosen = -1;
  out->direction_rad = 0.0f;
  out->chosen_point_m = Point2{0.0f, 0.0f};
  out->goal_rad = goal_rad;
  out->required_width_m = config.required_width_m();
  out->nearest_m = infinity_f();
  out->obstacle_points = 0;
  out->obstacle_count = 0;
  out->obstacle_in_radius = false;
  out->blocked = false;
  out->truncated = false;
  out->pocket = false;
  out->safety_push_rad = 0.0f;
  if (!config.validate().is_ok() || !is_finite(safety_radius_m) || safety_radius_m <= 0.0f ||
      safety_radius_m > 20.0f || !is_finite(goal_rad) || scan.count > kMaxScanReadings ||
      (scan.range_m == nullptr && scan.count > 0) || !(scan.angle_increment_rad > 0.0f) ||
      !is_finite(scan.angle_min_rad)) {
    return Status::kInvalidArgument;
  }
  // An axis across the robot is ambiguous by pi: keep the heading instead.
  if (abs_f(goal_rad) > kNdAxisGoalLimitRad) goal_rad = 0.0f;
  out->goal_rad = goal_rad;
  NdWorkspace& ws = *workspace;
  const float radius = safety_radius_m;
  const float required = config.required_width_m();
  const float required2 = required * required;
  const float clearance = 0.5f * required;

  // Obstacle points inside the safety radius, in scan order.
  size_t np = 0;
  float nearest = infinity_f();
  ScanRays rays(scan.angle_min_rad, scan.angle_increment_rad);
  // Free evidence between obstacle points: a no-return or a reading at or
  // beyond R. Sensor errors (NaN) and too-near readings are unknown, never free.
  bool saw_free = false;
  // Locals: the workspace's float stores could alias the view's fields.
  const float* const range = scan.range_m;
  const size_t count = scan.count;
  const float range_min = scan.range_min_m;
  const float range_max = scan.range_max_m;
  const float angle_min = scan.angle_min_rad;
  const float increment = scan.angle_increment_rad;
  for (size_t i = 0; i < count; ++i, rays.next()) {
    const float r = range[i];
    if (!(r >= range_min && r <= range_max && r < radius)) {
      if (is_inf(r) || r >= radius) saw_free = true;
      continue;
    }
    ws.point[np] = Point2{r * rays.cos(), r * rays.sin()};
    ws.range_m[np] = r;
    ws.angle_rad[np] = angle_min + static_cast<float>(i) * increment;  // scan.angle_at(i)
    ws.index[np] = static_cast<uint16_t>(i);
    ws.free_before[np] = saw_free ? 1u : 0u;
    saw_free = false;
    nearest = min_f(nearest, r);
    ++np;
  }
  out->obstacle_points = np;
  out->nearest_m = nearest;
  if (np == 0) {
    out->direction_rad = goal_rad;
    if (state != nullptr) state->reset();
    return Status::kOk;
  }
  out->obstacle_in_radius = true;

  // Obstacles: split where consecutive points are at least the required width
  // apart and some free reading lies between them (an error run is no opening).
  size_t m = 1;
  ws.obstacle_begin[0] = 0;
  for (size_t k = 1; k < np; ++k) {
    if (ws.free_before[k] == 0u || dist2(ws.point[k], ws.point[k - 1]) < required2) continue;
    if (m == kNdMaxObstacles) {
      out->truncated = true;
      continue;
    }
    ws.obstacle_end[m - 1] = static_cast<uint16_t>(k);
    ws.obstacle_begin[m] = static_cast<uint16_t>(k);
    ++m;
  }
  ws.obstacle_end[m - 1] = static_cast<uint16_t>(np);
  out->obstacle_count = m;

  // Virtual FOV-edge points at the safety radius on the first and last rays.
  const float angle_lo = scan.angle_min_rad;
  const float angle_hi = scan.angle_max_rad();
  const Point2 fov_lo_point{radius * cos_f(angle_lo), radius * sin_f(angle_lo)};
  const Point2 fov_hi_point{radius * cos_f(angle_hi), radius * sin_f(angle_hi)};
  const float fov_range = radius;
  const bool lead_gap = ws.index[0] > 0;
  const bool trail_gap = static_cast<size_t>(ws.index[np - 1]) + 1 < scan.count;

  auto obstacle_side = [&ws](size_t o) {
    const size_t b = ws.obstacle_begin[o];
    return Side{&ws.point[b], &ws.range_m[b], &ws.angle_rad[b],
                static_cast<size_t>(ws.obstacle_end[o]) - b, false};
  };
  const Side fov_lo_side{&fov_lo_point, &fov_range, &angle_lo, 1, true};
  const Side fov_hi_side{&fov_hi_point, &fov_range, &angle_hi, 1, true};

  const size_t side_count = m + (lead_gap ? 1u : 0u) + (trail_gap ? 1u : 0u);
  // Each obstacle's boxes are filled once: a gap's upper side is the next gap's lower side.
  NdBox* boxes_lo = ws.box_lo;
  NdBox* boxes_hi = ws.box_hi;
  for (size_t s = 0; s + 1 < side_count; ++s) {
    const size_t o_lo = lead_gap ? s - 1 : s;  // obstacle index of side s (when not FOV)
    const Side lo = (lead_gap && s == 0) ? fov_lo_side : obstacle_side(o_lo);
    const Side hi = (trail_gap && s + 2 == side_count) ? fov_hi_side : obstacle_side(o_lo + 1);
    NdGap& g = out->gaps[out->gap_count++];

    size_t i_lo = 0, i_hi = 0;
    if (s == 0) fill_boxes(lo.points, lo.count, boxes_lo);
    fill_boxes(hi.points, hi.count, boxes_hi);
    g.width_m = min_distance_boxed(lo.points, lo.count, hi.points, hi.count, boxes_lo, boxes_hi,
                                   &i_lo, &i_hi);
    NdBox* const filled = boxes_hi;
    boxes_hi = boxes_lo;
    boxes_lo = filled;
    g.closest_lo_m = lo.points[i_lo];
    g.closest_hi_m = hi.points[i_hi];
    const size_t e_lo = lo.count - 1;
    g.end_lo_m = lo.points[e_lo];
    g.end_hi_m = hi.points[0];
    g.fov_lo = lo.fov;
    g.fov_hi = hi.fov;
    g.index_lo = lo.fov ? 0 : ws.index[(lo.points - ws.point) + static_cast<ptrdiff_t>(e_lo)];
    g.index_hi = hi.fov ? static_cast<uint16_t>(scan.count - 1) : ws.index[hi.points - ws.point];

    // Safe sector: rays at least `clearance` from every side point.
    // The arcsine only where its cheap upper bound could move the bound.
    float sector_lo = -infinity_f();
    for (size_t a = lo.count; a-- > 0;) {
      if (lo.angle_rad[a] + kHalfPi <= sector_lo) break;
      if (lo.angle_rad[a] + clearance_bound(clearance, lo.range_m[a]) <= sector_lo) continue;
      sector_lo = max_f(sector_lo, lo.angle_rad[a] + clearance_angle(clearance, lo.range_m[a]));
    }
    float sector_hi = infinity_f();
    for (size_t b = 0; b < hi.count; ++b) {
      if (hi.angle_rad[b] - kHalfPi >= sector_hi) break;
      if (hi.angle_rad[b] - clearance_bound(clearance, hi.range_m[b]) >= sector_hi) continue;
      sector_hi = min_f(sector_hi, hi.angle_rad[b] - clearance_angle(clearance, hi.range_m[b]));
    }
    g.sector_lo_rad = sector_lo;
    g.sector_hi_rad = sector_hi;

    const float free_lo = lo.angle_rad[e_lo];
    const float free_hi = hi.angle_rad[0];
    const float reach = min_f(lo.range_m[e_lo], hi.range_m[0]);
    if (sector_lo <= sector_hi) {
      g.rule = NdRule::kSector;
      g.direction_rad = clamp_f(goal_rad, sector_lo, sector_hi);
      g.target_m = Point2{reach * cos_f(g.direction_rad), reach * sin_f(g.direction_rad)};
    } else {
      const Point2 mid{0.5f * (g.closest_lo_m.x + g.closest_hi_m.x),
                       0.5f * (g.closest_lo_m.y + g.closest_hi_m.y)};
      const float mid_angle = atan2_f(mid.y, mid.x);
      if (mid.x * mid.x + mid.y * mid.y > 1e-6f && mid_angle >= free_lo && mid_angle <= free_hi) {
        g.rule = NdRule::kMidpoint;
        g.direction_rad = mid_angle;
        g.target_m = mid;
      } else {
        // Balanced: equal angular shortfall of clearance from both sides.
        g.rule = NdRule::kBalanced;
        g.direction_rad = 0.5f * (sector_lo + sector_hi);
        g.target_m = Point2{reach * cos_f(g.direction_rad), reach * sin_f(g.direction_rad)};
      }
    }
    // Narrow gap between two obstacle sides: pure pursuit of its axis while
    // the gap is farther than the lookahead along it (see nd.hpp).
    if (config.axis_lookahead_m > 0.0f && !lo.fov && !hi.fov && g.width_m < 2.0f * required &&
        g.width_m > 1e-3f) {
      const Point2 mid{0.5f * (g.closest_lo_m.x + g.closest_hi_m.x),
                       0.5f * (g.closest_lo_m.y + g.closest_hi_m.y)};
      const float tx = (g.closest_hi_m.x - g.closest_lo_m.x) / g.width_m;
      const float ty = (g.closest_hi_m.y - g.closest_lo_m.y) / g.width_m;
      float nx = ty;
      float ny = -tx;
      float depth = nx * mid.x + ny * mid.y;
      if (depth < 0.0f) {
        nx = -nx;
        ny = -ny;
        depth = -depth;
      }
      const float lateral = tx * mid.x + ty * mid.y;
      const float ahead = config.axis_lookahead_m;
      const Point2 aim{lateral * tx + ahead * nx, lateral * ty + ahead * ny};
      if (depth > ahead) {
        g.rule = NdRule::kAxis;
        g.direction_rad = atan2_f(aim.y, aim.x);
        g.target_m = aim;
      }
    }
    g.candidate = g.width_m >= required;
    g.score = g.candidate
                  ? config.width_gain_rad_per_m * min_f(g.width_m - required, config.width_cap_m) -
                        abs_f(g.direction_rad)
                  : -infinity_f();
  }

  // Choice with hysteresis.
  int32_t best = -1;
  for (size_t k = 0; k < out->gap_count; ++k) {
    if (out->gaps[k].candidate && (best < 0 || out->gaps[k].score > out->gaps[best].score)) {
      best = static_cast<int32_t>(k);
    }
  }
  if (best >= 0 && state != nullptr && state->valid) {
    int32_t keep = -1;
    float keep_diff = config.hysteresis_match_rad;
    for (size_t k = 0; k < out->gap_count; ++k) {
      if (!out->gaps[k].candidate) continue;
      const float diff = abs_f(wrap_angle(out->gaps[k].direction_rad - state->direction_rad));
      if (diff <= keep_diff) {
        keep_diff = diff;
        keep = static_cast<int32_t>(k);
      }
    }
    if (keep >= 0 && keep != best &&
        out->gaps[best].score <= out->gaps[keep].score + config.hysteresis_margin_rad) {
      best = keep;
    }
  }
  out->chosen = best;
  if (best < 0) {
    out->blocked = true;
    if (state != nullptr) state->reset();
    return Status::kOk;
  }
  out->direction_rad = out->gaps[best].direction_rad;
  out->safety_push_rad = safety_push(ws, np, config.security_distance_m, out->direction_rad);
  out->direction_rad += out->safety_push_rad;
  out->chosen_point_m = out->gaps[best].target_m;
  if (state != nullptr) {
    state->valid = true;
    state->direction_rad = out->gaps[best].direction_rad;  // the gap's, before the push
  }
  return Status::kOk;
}

}  // namespace core
}  // namespace pasillo
