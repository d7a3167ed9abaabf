// Principal axis: one streaming pass for the tensor sums, then the closed-form
// eigen-decomposition of the symmetric 2x2 tensor.
#include "core/nav/principal_axis.hpp"

#include "core/common/math.hpp"
#include "core/nav/scan_rays.hpp"

namespace pasillo {
namespace core {

ConfigCheck PrincipalAxisConfig::validate() const {
  return params_check(kPrincipalAxisParams, this, "axis.");
}

void axis_from_tensor(float ixx, float iyy, float ixy, float reference_heading_rad,
                      AxisResult* out) {
  const float mean = 0.5f * (ixx + iyy);
  const float half_diff = 0.5f * (ixx - iyy);
  const float radius = sqrt_f(half_diff * half_diff + ixy * ixy);
  float lmin = mean - radius;
  const float lmax = mean + radius;
  if (lmin < 0.0f) lmin = 0.0f;
  // Least-eigenvalue eigenvector of [[ixx, ixy], [ixy, iyy]]: angle
  // 0.5*atan2(-2*ixy, iyy - ixx) (the largest-eigenvalue one of the scatter).
  float angle = 0.5f * atan2_f(-2.0f * ixy, iyy - ixx);
  if (abs_f(wrap_angle(angle - reference_heading_rad)) > 0.5f * kPi) angle += kPi;
  angle = wrap_angle(angle);
  out->angle_rad = angle;
  out->direction = Point2{cos_f(angle), sin_f(angle)};
  out->lambda_min = lmin;
  out->lambda_max = lmax;
  out->confidence = lmax > 0.0f ? clamp_f(1.0f - lmin / lmax, 0.0f, 1.0f) : 0.0f;
  out->ixx = ixx;
  out->iyy = iyy;
  out->ixy = ixy;
}

Status compute_principal_axis(const PrincipalAxisConfig& config, const ScanView& scan,
                              float reference_heading_rad, AxisResult* out) {
  if (out == nullptr) return Status::kInvalidArgument;
  *out = AxisResult{};
  if (!config.validate().is_ok() || (scan.range_m == nullptr && scan.count > 0) ||
      !is_finite(reference_heading_rad)) {
    return Status::kInvalidArgument;
  }
  const float r_lo = max_f(config.min_range_m, scan.range_min_m);
  const float r_hi = min_f(config.max_range_m, scan.range_max_m);
  const float arc = abs_f(scan.angle_increment_rad);
  const bool weighted = config.density_weighting;

  float sw = 0.0f, sx = 0.0f, sy = 0.0f, sxx = 0.0f, syy = 0.0f, sxy = 0.0f;
  size_t used = 0;
  ScanRays rays(scan.angle_min_rad, scan.angle_increment_rad);
  for (size_t i = 0; i < scan.count; ++i, rays.next()) {
    const float r = scan.range_m[i];
    if (!(r >= r_lo && r <= r_hi)) continue;  // also rejects NaN and inf
    const float x = r * rays.cos();
    const float y = r * rays.sin();
    const float w = weighted ? r * arc : 1.0f;
    sw += w;
    sx += w * x;
    sy += w * y;
    sxx += w * x * x;
    syy += w * y * y;
    sxy += w * x * y;
    ++used;
  }
  out->points_used = used;
  if (used < config.min_points || !(sw > 0.0f)) {
    out->angle_rad = 0.0f;
    out->direction = Point2{1.0f, 0.0f};
    return Status::kNoValidData;
  }
  out->centroid = Point2{sx / sw, sy / sw};
  if (config.origin == AxisOrigin::kCentroid) {
    sxx -= sx * out->centroid.x;
    syy -= sy * out->centroid.y;
    sxy -= sx * out->centroid.y;
    if (sxx < 0.0f) sxx = 0.0f;
    if (syy < 0.0f) syy = 0.0f;
  }
  axis_from_tensor(syy, sxx, -sxy, reference_heading_rad, out);
  out->valid = true;
  return Status::kOk;
}

}  // namespace core
}  // namespace pasillo
