// Potential field avoidance (thesis 4.2.1): repulsive Gaussians at the obstacle
// points (eq. 4.8), an attractive well at a goal on the principal axis, the
// analytic gradient (eqs. 4.9, 4.10), a grid evaluation for viewers and a
// local-minimum check (fig. 4.8).
//
// U(p) = U_att(p) + sum_i w_i * exp(-((x - x_i)^2 / (2 sx^2) + (y - y_i)^2 / (2 sy^2)))
// - w_i = A for normalisation kNone (thesis). For kArcLength (default)
//   w_i = A * r_i * |dtheta| / (sqrt(2 pi) * sqrt(sx * sy)): each reading
//   stands for the arc r*dtheta of surface it samples, so a near wall (many
//   points per metre) does not outweigh a far one, and A is the peak potential
//   of a long straight wall seen at normal incidence (sx = sy). Incidence is
//   ignored: a wall at 0.5 m with sigma 0.4 m peaks at ~0.67 A.
// - A Gaussian is dropped where |x - x_i| > cutoff*sx or |y - y_i| > cutoff*sy
//   (a box; dropped terms are below exp(-cutoff^2/2) = 3.4e-4 at cutoff 4).
//   Point and grid evaluation use the same rule.
// - U_att: quadratic-conic well around the goal g = goal_distance * (cos, sin)
//   of the goal angle, with d = |p - g|: k d^2 / (2 d*) for d <= d*, else
//   k (d - d*/2); k = attractive_gain [1/m] is the slope of the conic part,
//   d* = conic_radius_m. Its gradient has magnitude k far from the goal.
// - Command: the direction of -grad U at the vehicle (the origin). It needs
//   neither the grid nor stored sources: potential_command() sums over the
//   scan's readings directly (the same sums, in the same order, as a built
//   field's command(), so bit-identical), which is how the navigator and the
//   firmware steer; the built field (PotentialWorkspace) is for viewers.
// - Local minimum: |grad U(0)| < min_gradient, or a descent from the vehicle
//   (up to descent_steps fixed steps of descent_step_m along -grad U / |grad U|)
//   stalls before coming within goal_tolerance_m of the goal: the gradient
//   falls below min_gradient or the potential stops decreasing; or the whole
//   descent ends no nearer the goal than the vehicle minus one step (the
//   field pushes the vehicle back).
#ifndef PASILLO_CORE_NAV_POTENTIAL_FIELD_HPP
#define PASILLO_CORE_NAV_POTENTIAL_FIELD_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/params.hpp"
#include "core/common/scan.hpp"
#include "core/common/status.hpp"

namespace pasillo {
namespace core {

/// Longest descent path the local-minimum check walks [steps].
constexpr size_t kPotentialMaxDescentSteps = 64;
/// Largest grid side (rows or columns) evaluate_grid accepts [cells].
constexpr size_t kPotentialMaxGridSide = 512;

/// How the repulsive Gaussians are weighted by point density.
enum class DensityNormalisation : uint8_t {
  kNone = 0,       ///< every point weighs A (thesis)
  kArcLength = 1,  ///< every point weighs A * r*|dtheta| / (sqrt(2 pi) sigma)
};

/// Potential field parameters (NavigatorConfig::potential). Ranges and docs:
/// kPotentialFieldParams.
struct PotentialFieldConfig {
  float amplitude = 1.0f;      ///< A [-]
  float sigma_x_m = 0.4f;      ///< [m] Gaussian deviation along x
  float sigma_y_m = 0.4f;      ///< [m] Gaussian deviation along y
  float cutoff_sigmas = 4.0f;  ///< [sigma] Gaussians are dropped beyond
  DensityNormalisation normalisation = DensityNormalisation::kArcLength;  ///< point weighting
  float max_range_m = 4.0f;       ///< [m] farther readings are not sources
  float goal_distance_m = 2.0f;   ///< [m] goal distance along the goal angle
  float attractive_gain = 1.0f;   ///< k [1/m] slope of the attractive cone
  float conic_radius_m = 0.5f;    ///< d* [m] quadratic inside, conic outside
  float min_gradient = 0.05f;     ///< [1/m] flatter is a stall
  uint16_t descent_steps = 12;    ///< [steps] local-minimum descent (0: off)
  float descent_step_m = 0.2f;    ///< [m] descent step length
  float goal_tolerance_m = 0.3f;  ///< [m] goal counts as reached

  /// Ok, or the offending field ("potential.<name>") and why: kPotentialFieldParams' check.
  ConfigCheck validate() const;
};

/// The description of PotentialFieldConfig (core/nav/nav_params.cpp).
extern const ParamTable kPotentialFieldParams;

/// One repulsive Gaussian.
struct PotentialSource {
  float x_m;     ///< centre x [m]
  float y_m;     ///< centre y [m]
  float weight;  ///< amplitude A times the density weight [-]
};

/// Regular grid over the robot frame; cell (row, col) has centre
/// (x_min_m + (col + 0.5) cell_m, y_min_m + (row + 0.5) cell_m), stored at
/// row * cols + col.
struct PotentialGridSpec {
  float x_min_m = -1.0f;  ///< [m] left edge of the grid
  float y_min_m = -2.5f;  ///< [m] lower edge of the grid
  float cell_m = 0.05f;   ///< [m] cell side, [0.001, 10]
  uint16_t cols = 100;    ///< [cells] along x, 1..kPotentialMaxGridSide
  uint16_t rows = 100;    ///< [cells] along y, 1..kPotentialMaxGridSide

  /// Ok, or the offending field ("grid.<name>") and why.
  ConfigCheck validate() const;
  /// Number of cells [cells].
  size_t cells() const { return static_cast<size_t>(cols) * rows; }
};

/// Command of one potential step, with what a viewer draws.
struct PotentialResult {
  bool valid;           ///< false when the field was not built
  float direction_rad;  ///< direction of -grad U at the vehicle [rad]
  Point2 gradient;      ///< grad U at the vehicle [1/m]
  float gradient_norm;  ///< |grad U| at the vehicle [1/m]
  float potential;      ///< U at the vehicle [-]
  Point2 goal_m;        ///< goal position [m]
  bool local_minimum;   ///< the descent stalled before the goal
  bool goal_reached;    ///< the descent came within goal_tolerance_m of the goal
  Point2 path_m[kPotentialMaxDescentSteps + 1];  ///< descent path from the origin [m]
  size_t path_count;                             ///< valid entries of path_m
  size_t source_count;                           ///< Gaussians in the field
};

/// Caller-provided storage of a potential field (about 42 KB).
struct PotentialWorkspace {
  PotentialSource source[kMaxScanReadings];  ///< Gaussians
  float scratch[4 * kPotentialMaxGridSide];  ///< separable factors for evaluate_grid
};

/// The command of the field a build(scan, goal_angle_rad) would make, and its
/// local-minimum check, summed straight over the scan's readings: no workspace
/// (small-memory path, F28335). kInvalidArgument on bad input.
Status potential_command(const PotentialFieldConfig& config, const ScanView& scan,
                         float goal_angle_rad, PotentialResult* out);

/// A potential field over caller storage: build it from a scan (or sources),
/// then evaluate it at points, on a grid, or as a command.
class PotentialField {
 public:
  /// Uses workspace as storage; config must pass validate() for build to succeed.
  PotentialField(const PotentialFieldConfig& config, PotentialWorkspace& workspace);
  /// Without storage (workspace may be null): build() returns kNoWorkspace.
  PotentialField(const PotentialFieldConfig& config, PotentialWorkspace* workspace);

  /// Replaces the configuration (the field must be rebuilt) [-].
  Status set_config(const PotentialFieldConfig& config);
  /// Sources from the usable readings of scan up to max_range_m; goal at
  /// goal_distance_m along goal_angle_rad [rad]. kInvalidArgument on bad input,
  /// kNoWorkspace without storage.
  Status build(const ScanView& scan, float goal_angle_rad);
  /// Sources copied from sources[0..count) (weights already include A); goal [m];
  /// kNoWorkspace without storage.
  Status build_from_sources(const PotentialSource* sources, size_t count, Point2 goal_m);
  /// U at p [-]; writes grad U [1/m] when gradient is not null.
  float evaluate(Point2 p_m, Point2* gradient) const;
  /// Command at the vehicle and local-minimum check.
  Status command(PotentialResult* out) const;
  /// U (and grad U when grad_x/grad_y are not null) at every cell centre of
  /// spec into buffers of at least spec.cells() floats (capacity each).
  Status evaluate_grid(const PotentialGridSpec& spec, float* potential, float* grad_x,
                       float* grad_y, size_t capacity);

  /// Number of Gaussians.
  size_t source_count() const { return count_; }
  /// Goal position [m].
  Point2 goal() const { return goal_; }
  /// True after a successful build.
  bool built() const { return built_; }
  /// Active configuration.
  const PotentialFieldConfig& config() const { return config_; }
  /// True when the field has storage (build() can succeed).
  bool has_workspace() const { return ws_ != nullptr; }

 private:
  PotentialFieldConfig config_;
  PotentialWorkspace* ws_;
  size_t count_;
  Point2 goal_;
  bool built_;
};

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_POTENTIAL_FIELD_HPP
