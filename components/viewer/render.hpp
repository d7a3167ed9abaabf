// pasillo_viewer_render: one frame of the viewer as a pure function of a
// ViewModel. Left: the robot-frame view (heat map of the potential, its
// descent arrows, scan points, safety radius, principal axis, ND gaps and
// chosen point, yaw set-point, footprint); middle: status panel and colour
// legend; right (when enabled): the simulated world with the trajectory.
#ifndef PASILLO_COMPONENTS_VIEWER_RENDER_HPP
#define PASILLO_COMPONENTS_VIEWER_RENDER_HPP

#include <opencv2/core.hpp>

#include "components/viewer/view_model.hpp"
#include "components/viewer/viewer_settings.hpp"

namespace pasillo {
namespace viewer {

/// BGR colours of the overlays (tests look for them; none of them is a viridis colour).
namespace colour {
const cv::Scalar kBackground(40, 30, 30);    ///< robot view outside the heat map
const cv::Scalar kScan(255, 255, 255);       ///< scan points: white
const cv::Scalar kAxis(0, 0, 255);           ///< principal axis: red (thesis fig. 4.1)
const cv::Scalar kYaw(0, 255, 0);            ///< yaw set-point arrow: green (fig. 4.7)
const cv::Scalar kChosen(255, 0, 255);       ///< chosen ND point: magenta (fig. 4.6)
const cv::Scalar kGap(0, 255, 255);          ///< candidate ND gap and its end points: yellow
const cv::Scalar kGapNarrow(140, 140, 140);  ///< gap too narrow for the vehicle: grey
const cv::Scalar kSafety(0, 165, 255);       ///< safety radius: orange
const cv::Scalar kFootprint(255, 255, 0);    ///< vehicle footprint: cyan
const cv::Scalar kGradient(200, 200, 200);   ///< descent arrows of the potential: light grey
const cv::Scalar kText(235, 235, 235);       ///< panel text
const cv::Scalar kObstacle(60, 20, 220);     ///< obstacles a navigator reported (firmware): crimson
}  // namespace colour

/// Robot frame (REP-103: x forward = up on screen, y left = left) to robot-view pixels.
class ViewTransform {
 public:
  explicit ViewTransform(const RenderOptions& options)
      : scale_(static_cast<float>(options.view_px) / (2.0f * options.view_radius_m)),
        centre_(0.5f * static_cast<float>(options.view_px)) {}
  /// Pixel (column, row) of a robot-frame point [m].
  cv::Point2f to_pixel(float x_m, float y_m) const {
    return cv::Point2f(centre_ - y_m * scale_, centre_ - x_m * scale_);
  }
  /// Robot-frame point [m] of a pixel (column, row).
  cv::Point2f to_metres(float col, float row) const {
    return cv::Point2f((centre_ - row) / scale_, (centre_ - col) / scale_);
  }
  /// [px/m]
  float scale() const { return scale_; }

 private:
  float scale_;
  float centre_;
};

/// Size of the frames render_view draws with these options.
cv::Size frame_size(const RenderOptions& options);
/// Draws one frame (CV_8UC3, frame_size(options)).
cv::Mat render_view(const ViewModel& model, const RenderOptions& options);

/// Viridis index 0..255 of v in [lo, hi] (the heat map's scale).
int heat_index(float v, float lo, float hi);
/// The BGR viridis colour of index 0..255.
cv::Vec3b heat_colour(int index);

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_RENDER_HPP
