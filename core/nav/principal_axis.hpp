// Principal direction of motion (thesis 4.1): the axis of least inertia of
// the scan points, from the 2x2 inertia tensor in closed form.
//
// Ixx = sum w y^2, Iyy = sum w x^2, Ixy = -sum w x y (eqs. 4.3-4.5), about the
// sensor by default (thesis; about the vehicle the axis also leans away from a
// near wall, which centres the vehicle) or about the centroid. Weights w = 1
// (thesis) or w = r*|dtheta| (default): each reading then counts for the arc
// of surface it samples. Measured on synthetic URG-04LX scans of a 2 m
// corridor rotated by 0.35 rad, the unweighted axis is off by 0.09 rad (0.23
// rad with a 4 m range limit, because the 240 deg field of view truncates the
// two walls unequally), the weighted one by 0.025 rad.
#ifndef PASILLO_CORE_NAV_PRINCIPAL_AXIS_HPP
#define PASILLO_CORE_NAV_PRINCIPAL_AXIS_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/params.hpp"
#include "core/common/scan.hpp"
#include "core/common/status.hpp"

namespace pasillo {
namespace core {

/// Point about which the inertia tensor is taken.
enum class AxisOrigin : uint8_t {
  kSensor = 0,    ///< about the vehicle, as the thesis (eqs. 4.3-4.5)
  kCentroid = 1,  ///< about the weighted centroid of the points (pure shape)
};

/// Principal axis parameters (NavigatorConfig::axis). Ranges and docs: kPrincipalAxisParams.
struct PrincipalAxisConfig {
  float min_range_m = 0.02f;                ///< [m] readings nearer are excluded
  float max_range_m = 10.0f;                ///< [m] readings farther are excluded
  bool density_weighting = true;            ///< weight each point by its arc r*|dtheta|
  AxisOrigin origin = AxisOrigin::kSensor;  ///< tensor about the sensor (thesis) or centroid
  uint16_t min_points = 10;                 ///< [points] fewer usable points -> no axis

  /// Ok, or the offending field ("axis.<name>") and why: kPrincipalAxisParams' check.
  ConfigCheck validate() const;
};

/// The description of PrincipalAxisConfig (core/nav/nav_params.cpp).
extern const ParamTable kPrincipalAxisParams;

/// Principal axis of one scan, with what a viewer draws.
struct AxisResult {
  bool valid;          ///< false when fewer than min_points were usable
  float angle_rad;     ///< axis direction in the robot frame, within pi/2 of the reference [rad]
  Point2 direction;    ///< unit vector of angle_rad [-]
  float lambda_min;    ///< least eigenvalue of the tensor [m^2] ([m^3] when weighted)
  float lambda_max;    ///< largest eigenvalue [m^2] ([m^3] when weighted)
  float confidence;    ///< 1 - lambda_min/lambda_max, 0 isotropic .. 1 a line [-]
  float ixx;           ///< tensor element sum w*y^2 [m^2] ([m^3] when weighted)
  float iyy;           ///< tensor element sum w*x^2 [m^2] ([m^3] when weighted)
  float ixy;           ///< tensor element -sum w*x*y [m^2] ([m^3] when weighted)
  Point2 centroid;     ///< weighted centroid of the used points [m]
  size_t points_used;  ///< number of points in the tensor
};

/// Computes the axis of least inertia of the usable readings of scan whose
/// range lies in [max(min_range_m, scan.range_min_m), min(max_range_m,
/// scan.range_max_m)]; of the two opposite directions it returns the one
/// within pi/2 of reference_heading_rad (0 = the robot's x axis).
/// Returns kInvalidArgument (bad config, null out/ranges, non-finite
/// reference) or kNoValidData (out->valid false); kOk otherwise.
Status compute_principal_axis(const PrincipalAxisConfig& config, const ScanView& scan,
                              float reference_heading_rad, AxisResult* out);

/// Axis from an already accumulated tensor: least-eigenvalue eigenvector in
/// closed form, ambiguity resolved toward reference_heading_rad [rad].
void axis_from_tensor(float ixx, float iyy, float ixy, float reference_heading_rad,
                      AxisResult* out);

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_PRINCIPAL_AXIS_HPP
