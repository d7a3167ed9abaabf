// Scan-to-scan registration (Gauss-Newton on point-to-line distances, projective
// association by bearing, Huber weights, a weak prior on the predicted motion),
// the low-passed velocity and the crab angle. No storage beyond the workspace.
#include "core/nav/drift_estimator.hpp"

#include <stddef.h>

#include "core/common/math.hpp"
#include "core/nav/scan_rays.hpp"

namespace pasillo {
namespace core {

namespace {

constexpr int kIterations = 5;
constexpr int kWideGateIterations = 2;
constexpr float kWideGateM = 0.25f;        // association gate of the first iterations [m]
constexpr float kNarrowGateM = 0.10f;      // ... of the later ones [m]
constexpr float kHuberM = 0.03f;           // residual beyond which weights fall as 1/|e| [m]
constexpr float kMaxSegmentM = 0.30f;      // longest line between neighbouring points [m]
constexpr float kMaxBearingTan = 0.6f;     // larger bearing changes: the point is skipped [-]
constexpr float kPriorTranslation = 4.0f;  // prior weight, in matched points [-]
constexpr float kPriorRotation = 4.0f;     // prior weight [m^2]
constexpr uint16_t kMinMatches = 20;       // fewer: no registration
constexpr float kMaxDtS = 1.0f;            // longer gaps: start again
constexpr int16_t kNoPoint = -32768;       // a reference slot without a usable reading
constexpr float kMaxStoredM = 32.0f;       // farthest point in int16 millimetres [m]

struct Motion {
  float tx, ty, th;  // current frame -> previous frame [m, m, rad]
};

// Solves the symmetric positive definite 3x3 system a x = b (Cramer); false when singular.
bool solve3(const float a[3][3], const float b[3], float x[3]) {
  const float c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  const float c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  const float c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  const float det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  if (!(abs_f(det) > 1e-12f)) return false;
  const float inv = 1.0f / det;
  const float i00 = c00 * inv, i01 = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * inv,
              i02 = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * inv;
  const float i11 = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * inv,
              i12 = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * inv;
  const float i22 = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * inv;
  x[0] = i00 * b[0] + i01 * b[1] + i02 * b[2];
  x[1] = i01 * b[0] + i11 * b[1] + i12 * b[2];
  x[2] = i02 * b[0] + i12 * b[1] + i22 * b[2];
  return true;
}

// atan(x) for |x| <= 0.6 (odd Taylor series to x^9: |error| < 2e-3 rad at 0.6).
float atan_small(float x) {
  const float x2 = x * x;
  return x * (1.0f + x2 * (-1.0f / 3.0f + x2 * (0.2f + x2 * (-1.0f / 7.0f + x2 * (1.0f / 9.0f)))));
}

// Reference point k [m], when it holds a usable reading.
bool reference_point(const DriftWorkspace& ws, long k, Point2* p) {
  if (k < 0 || k >= static_cast<long>(ws.count) || ws.x_mm[k] == kNoPoint) return false;
  p->x = 0.001f * static_cast<float>(ws.x_mm[k]);
  p->y = 0.001f * static_cast<float>(ws.y_mm[k]);
  return true;
}

// The points of scan to register (every count/kDriftPoints-th usable reading within
// max_range) into the workspace's scratch; returns how many.
size_t sample_points(const ScanView& scan, float max_range, DriftWorkspace* ws) {
  const size_t stride = (scan.count + kDriftPoints - 1) / kDriftPoints;
  if (stride == 0) return 0;
  ScanRays rays(scan.angle_min_rad, scan.angle_increment_rad * static_cast<float>(stride));
  size_t n = 0;
  for (size_t i = 0; i < scan.count && n < kDriftPoints; i += stride, rays.next()) {
    if (!scan.is_usable(i) || scan.range_m[i] > max_range) continue;
    const float r = scan.range_m[i];
    ws->ux[n] = rays.cos();
    ws->uy[n] = rays.sin();
    ws->px[n] = r * rays.cos();
    ws->py[n] = r * rays.sin();
    ws->angle[n] = scan.angle_at(i);
    ++n;
  }
  return n;
}

// Gauss-Newton registration of the sampled points against the reference from the
// prediction; false when too few matches. matches: those of the last iteration.
bool register_points(const DriftWorkspace& ws, size_t n, const Motion& prior, Motion* motion,
                     uint16_t* matches) {
  Motion x = prior;
  *matches = 0;
  const float inverse_step = 1.0f / ws.angle_step_rad;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    const float gate = iteration < kWideGateIterations ? kWideGateM : kNarrowGateM;
    const float c = cos_f(x.th), s = sin_f(x.th);
    float h00 = 0.0f, h01 = 0.0f, h02 = 0.0f, h11 = 0.0f, h12 = 0.0f, h22 = 0.0f;
    float g0 = 0.0f, g1 = 0.0f, g2 = 0.0f;
    uint16_t m = 0;
    for (size_t i = 0; i < n; ++i) {
      const float px = ws.px[i], py = ws.py[i];
      const float qx = c * px - s * py + x.tx, qy = s * px + c * py + x.ty;
      // The bearing of q from the point's own ray: a small angle, no atan2.
      const float along = ws.ux[i] * qx + ws.uy[i] * qy;
      const float across = ws.ux[i] * qy - ws.uy[i] * qx;
      if (!(along > 0.0f) || abs_f(across) > kMaxBearingTan * along) continue;
      const float bearing = ws.angle[i] + atan_small(across / along);
      const float fk = (bearing - ws.angle_min_rad) * inverse_step;
      const long k = static_cast<long>(fk + (fk >= 0.0f ? 0.5f : -0.5f));
      Point2 pk, pn;
      if (!reference_point(ws, k, &pk)) continue;
      // The segment to the neighbour on q's side (the other one when that is missing).
      const long first = fk >= static_cast<float>(k) ? k + 1 : k - 1;
      if (!reference_point(ws, first, &pn) && !reference_point(ws, 2 * k - first, &pn)) continue;
      const float dx = pn.x - pk.x, dy = pn.y - pk.y;
      const float length_sq = dx * dx + dy * dy;
      if (!(length_sq > 1e-8f) || length_sq > kMaxSegmentM * kMaxSegmentM) continue;
      const float inv_length = 1.0f / sqrt_f(length_sq);
      const float nx = -dy * inv_length, ny = dx * inv_length;
      const float e = nx * (qx - pk.x) + ny * (qy - pk.y);
      const float ae = abs_f(e);
      if (ae > gate) continue;
      const float w = ae <= kHuberM ? 1.0f : kHuberM / ae;
      const float j2 = nx * (-s * px - c * py) + ny * (c * px - s * py);
      h00 += w * nx * nx;
      h01 += w * nx * ny;
      h02 += w * nx * j2;
      h11 += w * ny * ny;
      h12 += w * ny * j2;
      h22 += w * j2 * j2;
      g0 += w * nx * e;
      g1 += w * ny * e;
      g2 += w * j2 * e;
      ++m;
    }
    *matches = m;
    if (m < kMinMatches) return false;
    // The prior pulls every coordinate to the prediction: it decides only where the
    // scans do not (along a featureless corridor).
    const float h[3][3] = {{h00 + kPriorTranslation, h01, h02},
                           {h01, h11 + kPriorTranslation, h12},
                           {h02, h12, h22 + kPriorRotation}};
    const float b[3] = {-(g0 + kPriorTranslation * (x.tx - prior.tx)),
                        -(g1 + kPriorTranslation * (x.ty - prior.ty)),
                        -(g2 + kPriorRotation * (x.th - prior.th))};
    float delta[3];
    if (!solve3(h, b, delta)) return false;
    x.tx += delta[0];
    x.ty += delta[1];
    x.th += delta[2];
    if (abs_f(delta[0]) + abs_f(delta[1]) < 1e-4f && abs_f(delta[2]) < 1e-4f) break;
  }
  if (!is_finite(x.tx) || !is_finite(x.ty) || !is_finite(x.th)) return false;
  *motion = x;
  return true;
}

// Scan as the next reference: every count/kDriftReferencePoints-th reading, in mm.
void keep_reference(const ScanView& scan, float max_range, DriftWorkspace* ws) {
  const size_t stride = (scan.count + kDriftReferencePoints - 1) / kDriftReferencePoints;
  ws->count = 0;
  if (stride == 0) return;
  const float limit = min_f(max_range, kMaxStoredM);
  ScanRays rays(scan.angle_min_rad, scan.angle_increment_rad * static_cast<float>(stride));
  uint16_t k = 0;
  for (size_t i = 0; i < scan.count && k < kDriftReferencePoints; i += stride, rays.next(), ++k) {
    const float r = scan.range_m[i];
    if (scan.is_usable(i) && r <= limit) {
      const float x = 1000.0f * r * rays.cos(), y = 1000.0f * r * rays.sin();
      ws->x_mm[k] = static_cast<int16_t>(x + (x >= 0.0f ? 0.5f : -0.5f));
      ws->y_mm[k] = static_cast<int16_t>(y + (y >= 0.0f ? 0.5f : -0.5f));
    } else {
      ws->x_mm[k] = kNoPoint;
      ws->y_mm[k] = kNoPoint;
    }
  }
  ws->count = k;
  ws->angle_min_rad = scan.angle_min_rad;
  ws->angle_step_rad = scan.angle_increment_rad * static_cast<float>(stride);
}

}  // namespace

ConfigCheck DriftConfig::validate() const {
  return params_check(kDriftParams, this, "drift.");
}

void DriftEstimator::reset() {
  vx_ = vy_ = w_ = 0.0f;
  have_velocity_ = false;
  drop_reference_ = true;
}

Status DriftEstimator::update(const ScanView& scan, float dt_s, DriftWorkspace* workspace,
                              DriftEstimate* out) {
  if (workspace == nullptr || out == nullptr || scan.count > kMaxScanReadings ||
      (scan.range_m == nullptr && scan.count > 0)) {
    return Status::kInvalidArgument;
  }
  out->registered = false;
  out->matches = 0;
  if (!config_.enabled) {
    reset();
    out->vx_m_s = out->vy_m_s = out->yaw_rate_rad_s = out->crab_rad = 0.0f;
    return Status::kOk;
  }
  const bool comparable = !drop_reference_ && workspace->count > 0 &&
                          workspace->angle_step_rad > 0.0f && scan.angle_increment_rad > 0.0f &&
                          is_finite(dt_s) && dt_s > 0.0f && dt_s <= kMaxDtS;
  if (comparable) {
    const Motion prior =
        have_velocity_ ? Motion{vx_ * dt_s, vy_ * dt_s, w_ * dt_s} : Motion{0.0f, 0.0f, 0.0f};
    Motion motion{0.0f, 0.0f, 0.0f};
    const size_t n = sample_points(scan, config_.max_range_m, workspace);
    if (register_points(*workspace, n, prior, &motion, &out->matches)) {
      const float mx = motion.tx / dt_s, my = motion.ty / dt_s, mw = motion.th / dt_s;
      if (sqrt_f(mx * mx + my * my) <= config_.max_velocity_m_s) {
        out->registered = true;
        if (!have_velocity_) {
          vx_ = mx;
          vy_ = my;
          w_ = mw;
          have_velocity_ = true;
        } else {
          const float alpha = dt_s / (config_.filter_tau_s + dt_s);
          vx_ += alpha * (mx - vx_);
          vy_ += alpha * (my - vy_);
          w_ += alpha * (mw - w_);
        }
      }
    }
  }
  if (!comparable) have_velocity_ = false;
  keep_reference(scan, config_.max_range_m, workspace);
  drop_reference_ = false;

  out->vx_m_s = have_velocity_ ? vx_ : 0.0f;
  out->vy_m_s = have_velocity_ ? vy_ : 0.0f;
  out->yaw_rate_rad_s = have_velocity_ ? w_ : 0.0f;
  out->crab_rad = 0.0f;
  if (have_velocity_) {
    const float speed_floor = config_.min_speed_m_s;
    const float fade = clamp_f(vx_ / speed_floor, 0.0f, 1.0f);
    const float sideslip = atan2_f(vy_, max_f(vx_, speed_floor));
    out->crab_rad =
        clamp_f(config_.gain * fade * sideslip, -config_.max_crab_rad, config_.max_crab_rad);
  }
  return Status::kOk;
}

}  // namespace core
}  // namespace pasillo
