// Pixel checks of viewer frames shared by the process tests: where a scan's
// readings land in the robot view, and the robot view of a frame.
#ifndef PASILLO_TESTS_COMPONENTS_VIEWER_FRAME_CHECKS_HPP
#define PASILLO_TESTS_COMPONENTS_VIEWER_FRAME_CHECKS_HPP

#include <opencv2/core.hpp>

#include <cmath>
#include <cstddef>

#include "components/viewer/render.hpp"
#include "sensor_msgs/msg/LaserScan.h"

namespace pasillo {
namespace test {

// Fraction of the scan's readings inside the view drawn as white pixels in frame at
// (left, top) (the robot view's corner).
inline double scan_coverage(const cv::Mat& frame, const sensor_msgs::msg::LaserScan& s,
                            int left = 0, int top = 0) {
  const viewer::RenderOptions o;
  const viewer::ViewTransform t(o);
  int usable = 0;
  int white = 0;
  for (size_t i = 0; i < s.ranges().size(); ++i) {
    const float r = s.ranges()[i];
    if (!std::isfinite(r) || r > o.view_radius_m) continue;
    ++usable;
    const float a = s.angle_min() + static_cast<float>(i) * s.angle_increment();
    const cv::Point2f p = t.to_pixel(r * std::cos(a), r * std::sin(a));
    bool found = false;
    for (int dy = -1; dy <= 1 && !found; ++dy) {
      for (int dx = -1; dx <= 1 && !found; ++dx) {
        const int x = left + static_cast<int>(std::lround(p.x)) + dx;
        const int y = top + static_cast<int>(std::lround(p.y)) + dy;
        if (x < 0 || y < 0 || x >= frame.cols || y >= frame.rows) continue;
        found = frame.at<cv::Vec3b>(y, x) == cv::Vec3b(255, 255, 255);
      }
    }
    if (found) ++white;
  }
  return usable == 0 ? 0.0 : static_cast<double>(white) / usable;
}

/// The robot view (the left view_px square) of a frame drawn with default options.
inline cv::Mat robot_view(const cv::Mat& frame) {
  const int side = viewer::RenderOptions{}.view_px;
  return frame(cv::Rect(0, 0, side, side)).clone();
}

}  // namespace test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_VIEWER_FRAME_CHECKS_HPP
