// The panels of a viewer frame, each drawn into its own region
// (internal to pasillo_viewer_render).
#ifndef PASILLO_COMPONENTS_VIEWER_RENDER_PARTS_HPP
#define PASILLO_COMPONENTS_VIEWER_RENDER_PARTS_HPP

#include <opencv2/core.hpp>

#include <string>

#include "components/viewer/render.hpp"
#include "components/viewer/view_model.hpp"

namespace pasillo {
namespace viewer {

/// Range of the heat map's colour scale [-]; valid false when no grid was drawn.
struct HeatRange {
  bool valid = false;
  float lo = 0.0f;
  float hi = 1.0f;
};

/// The robot-frame view into roi (view_px square); returns the heat map's range.
HeatRange draw_robot_view(cv::Mat roi, const ViewModel& model, const RenderOptions& options);
/// The status panel and legends into roi.
void draw_status_panel(cv::Mat roi, const ViewModel& model, const HeatRange& range);
/// The tuned navigator's parameters and the last change's status into roi's lower right.
void draw_tuning_box(cv::Mat roi, const TuningView& tuning);
/// The simulated world, trajectory and vehicle into roi.
void draw_world_panel(cv::Mat roi, const ViewModel& model);

/// One line of panel text at (x, y) [px], scale 0.45.
void put_text(cv::Mat& img, const std::string& text, int x, int y,
              const cv::Scalar& colour = colour::kText, double scale = 0.45);

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_RENDER_PARTS_HPP
