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

namespace {

// The Gaussians of a scan's usable readings up to max_range_m, in scan order:
// f(source) for each. build() stores them; potential_command() sums them on the fly.
template <class F>
void for_each_scan_source(const PotentialFieldConfig& c, const ScanView& scan, F f) {
  const float r_hi = min_f(c.max_range_m, scan.range_max_m);
  const bool arc = c.normalisation == DensityNormalisation::kArcLength;
  const float arc_scale =
      arc ? abs_f(scan.angle_increment_rad) / (kSqrtTwoPi * sqrt_f(c.sigma_x_m * c.sigma_y_m))
          : 0.0f;
  ScanRays rays(scan.angle_min_rad, scan.angle_increment_rad);
  for (size_t i = 0; i < scan.count; ++i, rays.next()) {
    const float r = scan.range_m[i];
    if (!(r >= scan.range_min_m && r <= r_hi)) continue;
    const float w = c.amplitude * (arc ? r * arc_scale : 1.0f);
    f(PotentialSource{r * rays.cos(), r * rays.sin(), w});
  }
}

bool scan_ok(const ScanView& scan) {
  return scan.count <= kMaxScanReadings && (scan.range_m != nullptr || scan.count == 0);
}

Point2 goal_at(const PotentialFieldConfig& c, float goal_angle_rad) {
  return Point2{c.goal_distance_m * cos_f(goal_angle_rad),
                c.goal_distance_m * sin_f(goal_angle_rad)};
}

// Attractive well U_att and its gradient at p.
void attractive(const PotentialFieldConfig& c, Point2 goal, Point2 p, float* u, Point2* g) {
  const float dx = p.x - goal.x;
  const float dy = p.y - goal.y;
  const float d = sqrt_f(dx * dx + dy * dy);
  const float k = c.attractive_gain;
  const float ds = c.conic_radius_m;
  if (d <= ds) {
    *u = k * d * d / (2.0f * ds);
    *g = Point2{k * dx / ds, k * dy / ds};
  } else {
    *u = k * (d - 0.5f * ds);
    *g = Point2{k * dx / d, k * dy / d};
  }
}

// Sum of the repulsive Gaussians at one point, fed one source at a time.
class RepulsiveSum {
 public:
  RepulsiveSum(const PotentialFieldConfig& c, Point2 p)
      : p_(p),
        ax_(0.5f / (c.sigma_x_m * c.sigma_x_m)),
        ay_(0.5f / (c.sigma_y_m * c.sigma_y_m)),
        cut_x_(c.cutoff_sigmas * c.sigma_x_m),
        cut_y_(c.cutoff_sigmas * c.sigma_y_m),
        u_(0.0f),
        gx_(0.0f),
        gy_(0.0f) {}
  void add(const PotentialSource& s) {
    const float dx = p_.x - s.x_m;
    const float dy = p_.y - s.y_m;
    if (abs_f(dx) > cut_x_ || abs_f(dy) > cut_y_) return;
    const float e = s.weight * exp_f(-(ax_ * dx * dx + ay_ * dy * dy));
    u_ += e;
    gx_ -= 2.0f * ax_ * dx * e;
    gy_ -= 2.0f * ay_ * dy * e;
  }
  // U at p with the attractive well; grad U into *gradient when not null.
  float total(const PotentialFieldConfig& c, Point2 goal, Point2* gradient) const {
    float u = 0.0f;
    Point2 g{0.0f, 0.0f};
    attractive(c, goal, p_, &u, &g);
    if (gradient != nullptr) *gradient = Point2{g.x + gx_, g.y + gy_};
    return u + u_;
  }

 private:
  Point2 p_;
  float ax_, ay_, cut_x_, cut_y_;
  float u_, gx_, gy_;
};

// Command at the vehicle and the local-minimum descent; evaluate(p, &grad) is U.
template <class Evaluate>
void descend(const PotentialFieldConfig& config, Point2 goal, const Evaluate& evaluate,
             PotentialResult* out) {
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

  const float tol2 = config.goal_tolerance_m * config.goal_tolerance_m;
  auto near_goal = [goal, tol2](Point2 q) {
    const float dx = q.x - goal.x;
    const float dy = q.y - goal.y;
    return dx * dx + dy * dy <= tol2;
  };
  if (near_goal(p)) {
    out->goal_reached = true;
    return;
  }
  if (norm < config.min_gradient) {
    out->local_minimum = true;
    return;
  }
  const float h = config.descent_step_m;
  for (size_t k = 0; k < config.descent_steps; ++k) {
    const float n = sqrt_f(g.x * g.x + g.y * g.y);
    if (!(n >= config.min_gradient) || n <= 0.0f) {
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
  if (!out->goal_reached && !out->local_minimum && config.descent_steps > 0) {
    // Pushed away instead of toward the goal: no progress is a trap as well.
    const Point2 end = out->path_m[out->path_count - 1];
    const float d_end =
        sqrt_f((end.x - goal.x) * (end.x - goal.x) + (end.y - goal.y) * (end.y - goal.y));
    const float d_start = sqrt_f(goal.x * goal.x + goal.y * goal.y);
    if (d_end > d_start - h) out->local_minimum = true;
  }
}

void clear_result(Point2 goal, size_t count, PotentialResult* out) {
  out->valid = false;
  out->local_minimum = false;
  out->goal_reached = false;
  out->path_count = 0;
  out->source_count = count;
  out->goal_m = goal;
}

}  // namespace

Status potential_command(const PotentialFieldConfig& config, const ScanView& scan,
                         float goal_angle_rad, PotentialResult* out) {
  if (out == nullptr) return Status::kInvalidArgument;
  clear_result(Point2{0.0f, 0.0f}, 0, out);
  if (!config.validate().is_ok() || !is_finite(goal_angle_rad) || !scan_ok(scan)) {
    return Status::kInvalidArgument;
  }
  size_t count = 0;
  for_each_scan_source(config, scan, [&count](const PotentialSource&) { ++count; });
  const Point2 goal = goal_at(config, goal_angle_rad);
  clear_result(goal, count, out);
  descend(
      config, goal,
      [&config, &scan, goal](Point2 p, Point2* gradient) {
        RepulsiveSum sum(config, p);
        for_each_scan_source(config, scan, [&sum](const PotentialSource& s) { sum.add(s); });
        return sum.total(config, goal, gradient);
      },
      out);
  return Status::kOk;
}

PotentialField::PotentialField(const PotentialFieldConfig& config, PotentialWorkspace& workspace)
    : PotentialField(config, &workspace) {}

PotentialField::PotentialField(const PotentialFieldConfig& config, PotentialWorkspace* workspace)
    : config_(config), ws_(workspace), count_(0), goal_{0.0f, 0.0f}, built_(false) {}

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
  if (!config_.validate().is_ok() || !is_finite(goal_angle_rad) || !scan_ok(scan)) {
    return Status::kInvalidArgument;
  }
  if (ws_ == nullptr) return Status::kNoWorkspace;
  PotentialSource* store = ws_->source;
  size_t n = 0;
  for_each_scan_source(config_, scan, [store, &n](const PotentialSource& s) { store[n++] = s; });
  count_ = n;
  goal_ = goal_at(config_, goal_angle_rad);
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
  if (ws_ == nullptr) return Status::kNoWorkspace;
  for (size_t i = 0; i < count; ++i) {
    const PotentialSource& s = sources[i];
    if (!is_finite(s.x_m) || !is_finite(s.y_m) || !is_finite(s.weight)) continue;
    ws_->source[count_++] = s;
  }
  goal_ = goal_m;
  built_ = true;
  return Status::kOk;
}

float PotentialField::evaluate(Point2 p, Point2* gradient) const {
  RepulsiveSum sum(config_, p);
  for (size_t i = 0; i < count_; ++i) sum.add(ws_->source[i]);
  return sum.total(config_, goal_, gradient);
}

Status PotentialField::command(PotentialResult* out) const {
  if (out == nullptr) return Status::kInvalidArgument;
  clear_result(goal_, count_, out);
  if (!built_) return Status::kInvalidArgument;
  descend(
      config_, goal_, [this](Point2 p, Point2* gradient) { return evaluate(p, gradient); }, out);
  return Status::kOk;
}

Status PotentialField::evaluate_grid(const PotentialGridSpec& spec, float* potential, float* grad_x,
                                     float* grad_y, size_t capacity) {
  if (ws_ == nullptr) return Status::kNoWorkspace;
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
      attractive(config_, goal_, p, &u, &g);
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
