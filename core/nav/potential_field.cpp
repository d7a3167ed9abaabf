// Potential field: Gaussian sums with a box cutoff; the grid uses separable
// factors (exp(a + b) = exp(a) exp(b)) computed by a multiplicative
// recurrence, so a 100x100 grid costs a few multiply-adds per cell and source.
#include "core/nav/potential_field.hpp"

#include "core/common/math.hpp"
#include "core/nav/scan_rays.hpp"

namespace pasillo {
namespace core {

namespace {

constexpr float kSqrtTwoPi = 2.50662827463100050242f;

bool in_range(float v, float lo, float hi) {
  return is_finite(v) && v >= lo && v <= hi;
}

int32_t floor_to_int(float x) {
  return static_cast<int32_t>(__builtin_floorf(x));
}

// Gaussian factors exp(-a d_j^2) and their derivatives -2 a d_j exp(-a d_j^2)
// at d_j = d0 + j h for j in [0, n), zero where |d_j| > cut.
void gaussian_factors(float d0, float h, size_t n, float a, float cut, float* e, float* de) {
  float d = d0;
  float g = 0.0f;
  float q = 0.0f;
  const float r = exp_f(-2.0f * a * h * h);
  // Cells coarse against sigma would over- or underflow the ratios: exact then.
  const bool exact = a * h * (h + 2.0f * cut) > 20.0f;
  for (size_t j = 0; j < n; ++j, d = d0 + static_cast<float>(j) * h) {
    if (exact) {
      g = exp_f(-a * d * d);
    } else if ((j & 31u) == 0u) {
      g = exp_f(-a * d * d);
      q = exp_f(-a * (2.0f * d * h + h * h));
    }
    const bool inside = abs_f(d) <= cut;
    e[j] = inside ? g : 0.0f;
    de[j] = inside ? -2.0f * a * d * g : 0.0f;
    g *= q;
    q *= r;
  }
}

// u += a*e over a row; unrolled by four so that -O2 (SLP) uses vector lanes.
void accumulate1(float* __restrict u, const float* __restrict e, float a, size_t n) {
  size_t j = 0;
  for (; j + 4 <= n; j += 4) {
    u[j] += a * e[j];
    u[j + 1] += a * e[j + 1];
    u[j + 2] += a * e[j + 2];
    u[j + 3] += a * e[j + 3];
  }
  for (; j < n; ++j) u[j] += a * e[j];
}

// u += a*e, gx += a*de, gy += b*e over a row, unrolled likewise.
void accumulate3(float* __restrict u, float* __restrict gx, float* __restrict gy,
                 const float* __restrict e, const float* __restrict de, float a, float b,
                 size_t n) {
  size_t j = 0;
  for (; j + 4 <= n; j += 4) {
    u[j] += a * e[j];
    u[j + 1] += a * e[j + 1];
    u[j + 2] += a * e[j + 2];
    u[j + 3] += a * e[j + 3];
    gx[j] += a * de[j];
    gx[j + 1] += a * de[j + 1];
    gx[j + 2] += a * de[j + 2];
    gx[j + 3] += a * de[j + 3];
    gy[j] += b * e[j];
    gy[j + 1] += b * e[j + 1];
    gy[j + 2] += b * e[j + 2];
    gy[j + 3] += b * e[j + 3];
  }
  for (; j < n; ++j) {
    u[j] += a * e[j];
    gx[j] += a * de[j];
    gy[j] += b * e[j];
  }
}

}  // namespace

ConfigCheck PotentialFieldConfig::validate() const {
  return params_check(kPotentialFieldParams, this, "potential.");
}

ConfigCheck PotentialGridSpec::validate() const {
  if (!is_finite(x_min_m) || abs_f(x_min_m) > 1000.0f) {
    return ConfigCheck::fail("grid.x_min_m", "must be finite, |x| <= 1000 m");
  }
  if (!is_finite(y_min_m) || abs_f(y_min_m) > 1000.0f) {
    return ConfigCheck::fail("grid.y_min_m", "must be finite, |y| <= 1000 m");
  }
  if (!in_range(cell_m, 0.001f, 10.0f)) {
    return ConfigCheck::fail("grid.cell_m", "must be in [0.001, 10] m");
  }
  if (cols == 0 || cols > kPotentialMaxGridSide) {
    return ConfigCheck::fail("grid.cols", "must be in 1..512");
  }
  if (rows == 0 || rows > kPotentialMaxGridSide) {
    return ConfigCheck::fail("grid.rows", "must be in 1..512");
  }
  return ConfigCheck::ok();
}

PotentialField::PotentialField(const PotentialFieldConfig& config, PotentialWorkspace& workspace)
    : config_(config), ws_(&workspace), count_(0), goal_{0.0f, 0.0f}, built_(false) {}

Status PotentialField::set_config(const PotentialFieldConfig& config) {
  if (!config.validate().is_ok()) return Status::kInvalidArgument;
  config_ = config;
  built_ = false;
  count_ = 0;
  return Status::kOk;
}

Status PotentialField::build(const ScanView& scan, float goal_angle_rad) {
  built_ = false;
  count_ = 0;
  if (!config_.validate().is_ok() || !is_finite(goal_angle_rad) || scan.count > kMaxScanReadings ||
      (scan.range_m == nullptr && scan.count > 0)) {
    return Status::kInvalidArgument;
  }
  const float r_hi = min_f(config_.max_range_m, scan.range_max_m);
  const float arc_scale = config_.normalisation == DensityNormalisation::kArcLength
                              ? abs_f(scan.angle_increment_rad) /
                                    (kSqrtTwoPi * sqrt_f(config_.sigma_x_m * config_.sigma_y_m))
                              : 0.0f;
  const bool arc = config_.normalisation == DensityNormalisation::kArcLength;
  ScanRays rays(scan.angle_min_rad, scan.angle_increment_rad);
  for (size_t i = 0; i < scan.count; ++i, rays.next()) {
    const float r = scan.range_m[i];
    if (!(r >= scan.range_min_m && r <= r_hi)) continue;
    const float w = config_.amplitude * (arc ? r * arc_scale : 1.0f);
    ws_->source[count_++] = PotentialSource{r * rays.cos(), r * rays.sin(), w};
  }
  goal_ = Point2{config_.goal_distance_m * cos_f(goal_angle_rad),
                 config_.goal_distance_m * sin_f(goal_angle_rad)};
  built_ = true;
  return Status::kOk;
}

Status PotentialField::build_from_sources(const PotentialSource* sources, size_t count,
                                          Point2 goal_m) {
  built_ = false;
  count_ = 0;
  if (!config_.validate().is_ok() || count > kMaxScanReadings ||
      (sources == nullptr && count > 0) || !is_finite(goal_m.x) || !is_finite(goal_m.y)) {
    return Status::kInvalidArgument;
  }
  for (size_t i = 0; i < count; ++i) {
    const PotentialSource& s = sources[i];
    if (!is_finite(s.x_m) || !is_finite(s.y_m) || !is_finite(s.weight)) continue;
    ws_->source[count_++] = s;
  }
  goal_ = goal_m;
  built_ = true;
  return Status::kOk;
}

void PotentialField::attractive(Point2 p, float* u, Point2* g) const {
  const float dx = p.x - goal_.x;
  const float dy = p.y - goal_.y;
  const float d = sqrt_f(dx * dx + dy * dy);
  const float k = config_.attractive_gain;
  const float ds = config_.conic_radius_m;
  if (d <= ds) {
    *u = k * d * d / (2.0f * ds);
    *g = Point2{k * dx / ds, k * dy / ds};
  } else {
    *u = k * (d - 0.5f * ds);
    *g = Point2{k * dx / d, k * dy / d};
  }
}

float PotentialField::evaluate(Point2 p, Point2* gradient) const {
  float u = 0.0f;
  Point2 g{0.0f, 0.0f};
  attractive(p, &u, &g);
  const float ax = 0.5f / (config_.sigma_x_m * config_.sigma_x_m);
  const float ay = 0.5f / (config_.sigma_y_m * config_.sigma_y_m);
  const float cut_x = config_.cutoff_sigmas * config_.sigma_x_m;
  const float cut_y = config_.cutoff_sigmas * config_.sigma_y_m;
  float ur = 0.0f, gx = 0.0f, gy = 0.0f;
  for (size_t i = 0; i < count_; ++i) {
    const PotentialSource& s = ws_->source[i];
    const float dx = p.x - s.x_m;
    const float dy = p.y - s.y_m;
    if (abs_f(dx) > cut_x || abs_f(dy) > cut_y) continue;
    const float e = s.weight * exp_f(-(ax * dx * dx + ay * dy * dy));
    ur += e;
    gx -= 2.0f * ax * dx * e;
    gy -= 2.0f * ay * dy * e;
  }
  if (gradient != nullptr) *gradient = Point2{g.x + gx, g.y + gy};
  return u + ur;
}

Status PotentialField::command(PotentialResult* out) const {
  if (out == nullptr) return Status::kInvalidArgument;
  out->valid = false;
  out->local_minimum = false;
  out->goal_reached = false;
  out->path_count = 0;
  out->source_count = count_;
  out->goal_m = goal_;
  if (!built_) return Status::kInvalidArgument;

  Point2 p{0.0f, 0.0f};
  Point2 g{0.0f, 0.0f};
  float u = evaluate(p, &g);
  const float norm = sqrt_f(g.x * g.x + g.y * g.y);
  out->valid = true;
  out->gradient = g;
  out->gradient_norm = norm;
  out->potential = u;
  out->direction_rad = norm > 0.0f ? atan2_f(-g.y, -g.x) : 0.0f;
  out->path_m[out->path_count++] = p;

  const float tol2 = config_.goal_tolerance_m * config_.goal_tolerance_m;
  auto near_goal = [this, tol2](Point2 q) {
    const float dx = q.x - goal_.x;
    const float dy = q.y - goal_.y;
    return dx * dx + dy * dy <= tol2;
  };
  if (near_goal(p)) {
    out->goal_reached = true;
    return Status::kOk;
  }
  if (norm < config_.min_gradient) {
    out->local_minimum = true;
    return Status::kOk;
  }
  const float h = config_.descent_step_m;
  for (size_t k = 0; k < config_.descent_steps; ++k) {
    const float n = sqrt_f(g.x * g.x + g.y * g.y);
    if (!(n >= config_.min_gradient) || n <= 0.0f) {
      out->local_minimum = true;
      break;
    }
    const Point2 q{p.x - h * g.x / n, p.y - h * g.y / n};
    Point2 gq{0.0f, 0.0f};
    const float uq = evaluate(q, &gq);
    out->path_m[out->path_count++] = q;
    if (near_goal(q)) {
      out->goal_reached = true;
      break;
    }
    if (!(uq < u)) {
      out->local_minimum = true;
      break;
    }
    p = q;
    g = gq;
    u = uq;
  }
  if (!out->goal_reached && !out->local_minimum && config_.descent_steps > 0) {
    // Pushed away instead of toward the goal: no progress is a trap as well.
    const Point2 end = out->path_m[out->path_count - 1];
    const float d_end =
        sqrt_f((end.x - goal_.x) * (end.x - goal_.x) + (end.y - goal_.y) * (end.y - goal_.y));
    const float d_start = sqrt_f(goal_.x * goal_.x + goal_.y * goal_.y);
    if (d_end > d_start - h) out->local_minimum = true;
  }
  return Status::kOk;
}

Status PotentialField::evaluate_grid(const PotentialGridSpec& spec, float* potential, float* grad_x,
                                     float* grad_y, size_t capacity) {
  if (!built_ || !spec.validate().is_ok() || potential == nullptr) {
    return Status::kInvalidArgument;
  }
  const size_t cols = spec.cols;
  const size_t rows = spec.rows;
  if (capacity < cols * rows) return Status::kBufferTooSmall;
  const bool with_grad = grad_x != nullptr && grad_y != nullptr;
  float* pu = potential;
  float* pgx = with_grad ? grad_x : nullptr;
  float* pgy = with_grad ? grad_y : nullptr;
  for (size_t c = 0; c < cols * rows; ++c) {
    pu[c] = 0.0f;
    if (with_grad) {
      pgx[c] = 0.0f;
      pgy[c] = 0.0f;
    }
  }
  const float h = spec.cell_m;
  const float x0 = spec.x_min_m + 0.5f * h;
  const float y0 = spec.y_min_m + 0.5f * h;
  const float ax = 0.5f / (config_.sigma_x_m * config_.sigma_x_m);
  const float ay = 0.5f / (config_.sigma_y_m * config_.sigma_y_m);
  const float cut_x = config_.cutoff_sigmas * config_.sigma_x_m;
  const float cut_y = config_.cutoff_sigmas * config_.sigma_y_m;
  float* ex = ws_->scratch;
  float* dex = ws_->scratch + kPotentialMaxGridSide;
  float* ey = ws_->scratch + 2 * kPotentialMaxGridSide;
  float* dey = ws_->scratch + 3 * kPotentialMaxGridSide;
  const int32_t last_col = static_cast<int32_t>(cols) - 1;
  const int32_t last_row = static_cast<int32_t>(rows) - 1;

  for (size_t i = 0; i < count_; ++i) {
    const PotentialSource& s = ws_->source[i];
    int32_t j0 = floor_to_int((s.x_m - cut_x - x0) / h);
    int32_t j1 = floor_to_int((s.x_m + cut_x - x0) / h) + 1;
    int32_t k0 = floor_to_int((s.y_m - cut_y - y0) / h);
    int32_t k1 = floor_to_int((s.y_m + cut_y - y0) / h) + 1;
    if (j1 < 0 || k1 < 0 || j0 > last_col || k0 > last_row) continue;
    j0 = j0 < 0 ? 0 : j0;
    k0 = k0 < 0 ? 0 : k0;
    j1 = j1 > last_col ? last_col : j1;
    k1 = k1 > last_row ? last_row : k1;
    const size_t nj = static_cast<size_t>(j1 - j0 + 1);
    const size_t nk = static_cast<size_t>(k1 - k0 + 1);
    gaussian_factors(x0 + static_cast<float>(j0) * h - s.x_m, h, nj, ax, cut_x, ex, dex);
    gaussian_factors(y0 + static_cast<float>(k0) * h - s.y_m, h, nk, ay, cut_y, ey, dey);
    for (size_t k = 0; k < nk; ++k) {
      const float wy = s.weight * ey[k];
      if (wy == 0.0f) continue;
      const size_t base = (static_cast<size_t>(k0) + k) * cols + static_cast<size_t>(j0);
      if (with_grad) {
        accumulate3(pu + base, pgx + base, pgy + base, ex, dex, wy, s.weight * dey[k], nj);
      } else {
        accumulate1(pu + base, ex, wy, nj);
      }
    }
  }
  for (size_t k = 0; k < rows; ++k) {
    for (size_t j = 0; j < cols; ++j) {
      const Point2 p{x0 + static_cast<float>(j) * h, y0 + static_cast<float>(k) * h};
      float u = 0.0f;
      Point2 g{0.0f, 0.0f};
      attractive(p, &u, &g);
      const size_t c = k * cols + j;
      pu[c] += u;
      if (with_grad) {
        pgx[c] += g.x;
        pgy[c] += g.y;
      }
    }
  }
  return Status::kOk;
}

}  // namespace core
}  // namespace pasillo
