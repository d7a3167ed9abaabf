// Sideways drift from the scans alone, and the crab angle that cancels it
// (issue 13, finding 7). A yaw-only vehicle drifting sideways (air currents, an
// imperfect hover) flies a track beside its heading; steering the heading at a
// gap then misses it by the sideslip. Each scan is registered against the
// previous one (point-to-line ICP with projective association: the walls'
// motion between scans), which gives the vehicle's velocity in its own frame;
// a low-pass of it gives the sideslip angle atan2(vy, vx), and the navigator
// turns its direction by minus that angle so the track, not the nose, follows
// the direction. Along a featureless corridor the forward motion is not
// observable; a weak prior (the previous velocity) holds it there, while the
// sideways motion, the one that matters, is always seen in the walls.
#ifndef PASILLO_CORE_NAV_DRIFT_ESTIMATOR_HPP
#define PASILLO_CORE_NAV_DRIFT_ESTIMATOR_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/params.hpp"
#include "core/common/scan.hpp"
#include "core/common/status.hpp"

namespace pasillo {
namespace core {

/// Drift estimate and crab parameters (NavigatorConfig::drift). Ranges and docs:
/// kDriftParams.
struct DriftConfig {
  bool enabled = true;            ///< estimate the drift and steer the track (false: the nose)
  float gain = 1.0f;              ///< [-] share of the sideslip turned into crab, [0, 1]
  float filter_tau_s = 0.3f;      ///< [s] low-pass time constant of the velocity estimate
  float max_crab_rad = 0.35f;     ///< [rad] largest crab angle
  float min_speed_m_s = 0.2f;     ///< [m/s] forward speed below which the crab fades out
  float max_range_m = 4.0f;       ///< [m] farthest reading used for the registration
  float max_velocity_m_s = 3.0f;  ///< [m/s] a registration implying more is rejected

  /// Ok, or the offending field ("drift.<name>") and why: kDriftParams' check.
  ConfigCheck validate() const;
};

/// The description of DriftConfig.
extern const ParamTable kDriftParams;

/// Readings of the previous scan kept as the reference (a stride over larger scans).
constexpr size_t kDriftReferencePoints = 384;
/// Readings of a scan registered against the reference (a stride over the scan).
constexpr size_t kDriftPoints = 64;

/// The previous scan the next one is registered against (kept between steps), as
/// points in millimetres (every `stride`-th reading), and the scratch of the scan
/// being registered: 2.3 KB in all, whatever the scan's size (firmware RAM).
struct DriftWorkspace {
  int16_t x_mm[kDriftReferencePoints];  ///< reference points [mm]; INT16_MIN: not usable
  int16_t y_mm[kDriftReferencePoints];  ///< [mm]
  uint16_t count;                       ///< reference points held (0: none yet)
  float angle_min_rad;                  ///< angle of reference point 0 [rad]
  float angle_step_rad;                 ///< angle between reference points [rad]
  float px[kDriftPoints];               ///< scratch: the registered points [m]
  float py[kDriftPoints];               ///< [m]
  float ux[kDriftPoints];               ///< scratch: their ray directions [-]
  float uy[kDriftPoints];               ///< [-]
  float angle[kDriftPoints];            ///< scratch: their angles [rad]
};

/// What the estimator concluded on one scan.
struct DriftEstimate {
  bool registered;       ///< this scan was registered against the previous one
  uint16_t matches;      ///< point-to-line matches of the last iteration
  float vx_m_s;          ///< filtered forward velocity [m/s]
  float vy_m_s;          ///< filtered sideways velocity, left positive [m/s]
  float yaw_rate_rad_s;  ///< filtered yaw rate from the registration [rad/s]
  float crab_rad;        ///< sideslip to take off the direction [rad] (0 when off)
};

/// Velocity from consecutive scans, and the crab angle.
class DriftEstimator {
 public:
  explicit DriftEstimator(const DriftConfig& config) : config_(config) { reset(); }

  /// Registers scan (dt_s [s] > 0 after the previous one) against the scan held in
  /// workspace, updates the filtered velocity, stores scan as the next reference and
  /// fills out. kInvalidArgument for a null argument or a scan of more than
  /// kMaxScanReadings; kOk otherwise (registered false when it could not register).
  Status update(const ScanView& scan, float dt_s, DriftWorkspace* workspace, DriftEstimate* out);
  /// Forgets the velocity (the reference scan is dropped by the next update's check).
  void reset();
  /// Replaces the configuration (a valid one) keeping the velocity.
  void configure(const DriftConfig& config) { config_ = config; }

 private:
  DriftConfig config_;
  float vx_, vy_, w_;  // filtered velocity [m/s, m/s, rad/s]
  bool have_velocity_;
  bool drop_reference_;
};

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_DRIFT_ESTIMATOR_HPP
