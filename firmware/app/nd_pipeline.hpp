// On-chip navigation of standalone mode (thesis 4.2.3 with the simplified ND
// of 4.2.2): the same steps as core::Navigator with Method::kNd, but with
// only the ND workspace (no potential-field grid), so it fits the F28335 RAM.
#ifndef PASILLO_FIRMWARE_APP_ND_PIPELINE_HPP
#define PASILLO_FIRMWARE_APP_ND_PIPELINE_HPP

#include "core/common/scan.hpp"
#include "core/common/status.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace firmware {

/// One step's result (the fields of core::NavResult that ND fills).
struct NdStepResult {
  float yaw_rad;                   ///< yaw set-point after clamp and rate limit [rad]
  float target_yaw_rad;            ///< direction before shaping [rad]
  core::Situation situation;       ///< free, gap, blocked or no_valid_data
  bool obstacle_in_safety_radius;  ///< some usable reading nearer than R
  float nearest_m;                 ///< nearest usable reading [m]
  core::AxisResult axis;           ///< principal axis
  core::NdResult nd;               ///< ND gaps and choice
};

/// Principal axis, ND inside the safety radius, yaw shaping.
class NdPipeline {
 public:
  /// config.method must be kNd; the workspace is the caller's (static) storage.
  NdPipeline(const core::NavigatorConfig& config, core::NdWorkspace& workspace);

  /// As core::Navigator::step for Method::kNd.
  core::Status step(const core::ScanView& scan, float dt_s, NdStepResult* out);
  /// Forgets the set-point and the hysteresis.
  void reset();

 private:
  core::NavigatorConfig config_;
  bool config_ok_;
  core::NdWorkspace* ws_;
  core::YawSetpoint yaw_;
  core::NdState nd_state_;
};

}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_APP_ND_PIPELINE_HPP
