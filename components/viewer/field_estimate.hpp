// The potential grid the viewer shows: the navigator's (NavTelemetry.grid)
// when it sent one, else evaluated here with the core potential field and the
// navigator's configuration, on the latest filtered scan and principal axis.
#ifndef PASILLO_COMPONENTS_VIEWER_FIELD_ESTIMATE_HPP
#define PASILLO_COMPONENTS_VIEWER_FIELD_ESTIMATE_HPP

#include <memory>

#include "components/viewer/view_model.hpp"
#include "core/nav/potential_field.hpp"
#include "pasillo/msg/PotentialGrid.h"
#include "sensor_msgs/msg/LaserScan.h"

namespace pasillo {
namespace viewer {

/// Copies a navigator's grid; false (and *out emptied) when it is empty or inconsistent.
bool grid_from_telemetry(const pasillo::msg::PotentialGrid& grid, FieldGrid* out);

/// Evaluates the potential field of a scan as the navigator would build it.
class FieldEstimator {
 public:
  /// config must pass validate(); spec is the grid to evaluate (default: the navigator's).
  explicit FieldEstimator(const core::PotentialFieldConfig& config,
                          const core::PotentialGridSpec& spec = core::PotentialGridSpec{});
  ~FieldEstimator();
  FieldEstimator(const FieldEstimator&) = delete;
  FieldEstimator& operator=(const FieldEstimator&) = delete;

  /// Builds the field of scan with the goal along goal_angle_rad [rad] and evaluates the
  /// grid into *out; false (and *out emptied) for a scan the core rejects.
  bool estimate(const sensor_msgs::msg::LaserScan& scan, float goal_angle_rad, FieldGrid* out);

 private:
  core::PotentialGridSpec spec_;
  std::unique_ptr<core::PotentialWorkspace> workspace_;
  std::unique_ptr<core::PotentialField> field_;
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_FIELD_ESTIMATE_HPP
