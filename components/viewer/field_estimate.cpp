// The viewer's potential grid: the navigator's copy or the core's evaluation.
#include "components/viewer/field_estimate.hpp"

#include "components/common/dds/conversions.hpp"

namespace pasillo {
namespace viewer {
namespace {

void clear(FieldGrid* out) {
  out->origin = GridOrigin::kNone;
  out->rows = 0;
  out->cols = 0;
  out->values.clear();
}

}  // namespace

bool grid_from_telemetry(const pasillo::msg::PotentialGrid& grid, FieldGrid* out) {
  const size_t cells = static_cast<size_t>(grid.rows()) * grid.cols();
  if (cells == 0 || grid.values().size() != cells || !(grid.cell_m() > 0.0f)) {
    clear(out);
    return false;
  }
  out->origin = GridOrigin::kNavigator;
  out->rows = grid.rows();
  out->cols = grid.cols();
  out->x_min_m = grid.x_min_m();
  out->y_min_m = grid.y_min_m();
  out->cell_m = grid.cell_m();
  out->values.assign(grid.values().begin(), grid.values().end());
  return true;
}

FieldEstimator::FieldEstimator(const core::PotentialFieldConfig& config,
                               const core::PotentialGridSpec& spec)
    : spec_(spec),
      workspace_(std::make_unique<core::PotentialWorkspace>()),
      field_(std::make_unique<core::PotentialField>(config, *workspace_)) {}

FieldEstimator::~FieldEstimator() = default;

bool FieldEstimator::estimate(const sensor_msgs::msg::LaserScan& scan, float goal_angle_rad,
                              FieldGrid* out) {
  core::ScanView view{};
  if (dds::to_scan_view(scan, &view) != dds::ScanCheck::kOk ||
      field_->build(view, goal_angle_rad) != core::Status::kOk) {
    clear(out);
    return false;
  }
  out->values.resize(spec_.cells());
  if (field_->evaluate_grid(spec_, out->values.data(), nullptr, nullptr, out->values.size()) !=
      core::Status::kOk) {
    clear(out);
    return false;
  }
  out->origin = GridOrigin::kViewer;
  out->rows = spec_.rows;
  out->cols = spec_.cols;
  out->x_min_m = spec_.x_min_m;
  out->y_min_m = spec_.y_min_m;
  out->cell_m = spec_.cell_m;
  return true;
}

}  // namespace viewer
}  // namespace pasillo
