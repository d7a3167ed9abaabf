// pasillo_viewer_render: the frame layout, the heat map scale and the robot-frame view.
#include "components/viewer/render.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "components/viewer/bag_control.hpp"
#include "components/viewer/keys.hpp"
#include "components/viewer/render_parts.hpp"

namespace pasillo {
namespace viewer {
namespace {

constexpr int kKeyStripPx = 64;     // strip under the robot view with the keys [px]
constexpr int kContourLevels = 24;  // iso-potential lines over the heat map's range

// Viridis as a 256-entry BGR table (OpenCV's COLORMAP_VIRIDIS).
const cv::Mat& viridis_table() {
  static const cv::Mat table = [] {
    cv::Mat ramp(256, 1, CV_8UC1);
    for (int i = 0; i < 256; ++i) ramp.at<uint8_t>(i) = static_cast<uint8_t>(i);
    cv::Mat bgr;
    cv::applyColorMap(ramp, bgr, cv::COLORMAP_VIRIDIS);
    return bgr;
  }();
  return table;
}

constexpr float kFarPx = 1e5f;  // coordinates are clamped here (OpenCV clips the drawing)

// A pixel from a finite position (callers skip non-finite ones).
cv::Point to_point(const cv::Point2f& p) {
  return cv::Point(static_cast<int>(std::lround(std::max(-kFarPx, std::min(kFarPx, p.x)))),
                   static_cast<int>(std::lround(std::max(-kFarPx, std::min(kFarPx, p.y)))));
}

bool finite(const pasillo::msg::Point2& p) {
  return std::isfinite(p.x_m()) && std::isfinite(p.y_m());
}

HeatRange draw_heat_map(cv::Mat& roi, const FieldGrid& grid, const ViewTransform& t,
                        bool contours) {
  HeatRange range;
  float lo = std::numeric_limits<float>::infinity();
  float hi = -lo;
  for (float v : grid.values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(hi >= lo)) return range;
  range.valid = true;
  range.lo = lo;
  range.hi = hi;
  const cv::Mat values(grid.rows, grid.cols, CV_32FC1, const_cast<float*>(grid.values.data()));
  // Pixel box of the grid: x forward is up, y left is left.
  const float x_max = grid.x_min_m + grid.cell_m * grid.cols;
  const float y_max = grid.y_min_m + grid.cell_m * grid.rows;
  const cv::Point2f a = t.to_pixel(x_max, y_max);
  const cv::Point2f b = t.to_pixel(grid.x_min_m, grid.y_min_m);
  const cv::Rect box =
      cv::Rect(cv::Point(static_cast<int>(std::floor(a.x)), static_cast<int>(std::floor(a.y))),
               cv::Point(static_cast<int>(std::ceil(b.x)), static_cast<int>(std::ceil(b.y)))) &
      cv::Rect(0, 0, roi.cols, roi.rows);
  if (box.empty()) return range;
  cv::Mat map_x(box.height, box.width, CV_32FC1);
  cv::Mat map_y(box.height, box.width, CV_32FC1);
  cv::Mat inside(box.height, box.width, CV_8UC1);
  for (int r = 0; r < box.height; ++r) {
    for (int c = 0; c < box.width; ++c) {
      const cv::Point2f m =
          t.to_metres(static_cast<float>(box.x + c) + 0.5f, static_cast<float>(box.y + r) + 0.5f);
      const float col = (m.x - grid.x_min_m) / grid.cell_m;
      const float row = (m.y - grid.y_min_m) / grid.cell_m;
      map_x.at<float>(r, c) = col - 0.5f;
      map_y.at<float>(r, c) = row - 0.5f;
      inside.at<uint8_t>(r, c) =
          (col >= 0.0f && col < grid.cols && row >= 0.0f && row < grid.rows) ? 1 : 0;
    }
  }
  cv::Mat sampled;
  cv::remap(values, sampled, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  const cv::Mat& table = viridis_table();
  cv::Mat target = roi(box);
  // Iso-potential lines: where the level (kContourLevels over the range) changes.
  const float level_step = (hi - lo) / static_cast<float>(kContourLevels);
  auto level = [&](int r, int c) {
    const float v = sampled.at<float>(r, c);
    return level_step > 0.0f && std::isfinite(v) ? static_cast<int>((v - lo) / level_step) : 0;
  };
  for (int r = 0; r < box.height; ++r) {
    for (int c = 0; c < box.width; ++c) {
      if (!inside.at<uint8_t>(r, c)) continue;
      const int index = heat_index(sampled.at<float>(r, c), lo, hi);
      cv::Vec3b colour = table.at<cv::Vec3b>(index);
      if (contours && r + 1 < box.height && c + 1 < box.width &&
          (level(r, c) != level(r + 1, c) || level(r, c) != level(r, c + 1))) {
        colour = cv::Vec3b(static_cast<uint8_t>(colour[0] * 3 / 5),
                           static_cast<uint8_t>(colour[1] * 3 / 5),
                           static_cast<uint8_t>(colour[2] * 3 / 5));
      }
      target.at<cv::Vec3b>(r, c) = colour;
    }
  }
  return range;
}

void draw_gradient(cv::Mat& roi, const FieldGrid& grid, const ViewTransform& t, int every) {
  const int step = std::max(2, every);
  const float length_m = 0.7f * static_cast<float>(step) * grid.cell_m;
  auto at = [&](int r, int c) { return grid.values[static_cast<size_t>(r) * grid.cols + c]; };
  for (int r = step / 2; r + 1 < grid.rows; r += step) {
    if (r < 1) continue;
    for (int c = step / 2; c + 1 < grid.cols; c += step) {
      if (c < 1) continue;
      const float gx = (at(r, c + 1) - at(r, c - 1)) / (2.0f * grid.cell_m);
      const float gy = (at(r + 1, c) - at(r - 1, c)) / (2.0f * grid.cell_m);
      const float norm = std::sqrt(gx * gx + gy * gy);
      if (!(norm > 1e-6f)) continue;
      const float x = grid.x_min_m + (static_cast<float>(c) + 0.5f) * grid.cell_m;
      const float y = grid.y_min_m + (static_cast<float>(r) + 0.5f) * grid.cell_m;
      // Descent direction -grad U / |grad U|, centred on the cell.
      const float dx = -gx / norm;
      const float dy = -gy / norm;
      const cv::Point2f from = t.to_pixel(x - 0.5f * length_m * dx, y - 0.5f * length_m * dy);
      const cv::Point2f to = t.to_pixel(x + 0.5f * length_m * dx, y + 0.5f * length_m * dy);
      cv::arrowedLine(roi, to_point(from), to_point(to), colour::kGradient, 1, cv::LINE_8, 0, 0.35);
    }
  }
}

void draw_dashed_circle(cv::Mat& roi, const cv::Point& centre, int radius, const cv::Scalar& c) {
  for (int a = 0; a < 360; a += 12) {
    cv::ellipse(roi, centre, cv::Size(radius, radius), 0.0, a, a + 7, c, 2, cv::LINE_8);
  }
}

}  // namespace

int heat_index(float v, float lo, float hi) {
  if (!std::isfinite(v)) return 0;
  const float span = hi - lo;
  if (!(span > 0.0f)) return 0;
  const float f = (v - lo) / span;
  return std::max(0, std::min(255, static_cast<int>(std::lround(f * 255.0f))));
}

cv::Vec3b heat_colour(int index) {
  return viridis_table().at<cv::Vec3b>(std::max(0, std::min(255, index)));
}

cv::Size frame_size(const RenderOptions& options) {
  return cv::Size(options.view_px + options.panel_px + (options.world_panel ? options.world_px : 0),
                  options.view_px + kKeyStripPx);
}

HeatRange draw_robot_view(cv::Mat roi, const ViewModel& model, const RenderOptions& options) {
  roi.setTo(colour::kBackground);
  const ViewTransform t(options);
  const cv::Point origin = to_point(t.to_pixel(0.0f, 0.0f));
  HeatRange range;
  if (options.heat_map && !model.field.empty())
    range = draw_heat_map(roi, model.field, t, options.contours);
  const int rings = options.rings ? static_cast<int>(options.view_radius_m * 1.5f) : 0;
  for (int ring = 1; ring <= rings; ++ring) {
    cv::circle(roi, origin, static_cast<int>(std::lround(t.scale() * static_cast<float>(ring))),
               cv::Scalar(95, 85, 85), 1, cv::LINE_8);
    put_text(roi, std::to_string(ring) + " m", origin.x + 3,
             origin.y - static_cast<int>(t.scale() * static_cast<float>(ring)) - 3,
             cv::Scalar(150, 140, 140), 0.38);
  }
  if (options.gradient && !model.field.empty()) {
    draw_gradient(roi, model.field, t, options.arrow_every_cells);
  }
  if (options.safety_radius) {
    draw_dashed_circle(roi, origin,
                       static_cast<int>(std::lround(t.scale() * model.safety_radius_m)),
                       colour::kSafety);
  }
  const pasillo::msg::NavTelemetry* nav = model.telemetry ? &*model.telemetry : nullptr;
  if (options.axis && nav != nullptr && nav->axis_valid() && std::isfinite(nav->axis_angle_rad())) {
    const float l = 3.0f * options.view_radius_m;
    const float c = std::cos(nav->axis_angle_rad());
    const float s = std::sin(nav->axis_angle_rad());
    cv::line(roi, to_point(t.to_pixel(-l * c, -l * s)), to_point(t.to_pixel(l * c, l * s)),
             colour::kAxis, 2, cv::LINE_8);
  }
  if (options.gaps && nav != nullptr) {
    for (size_t i = 0; i < nav->gaps().size(); ++i) {
      const pasillo::msg::NavGap& g = nav->gaps()[i];
      if (!finite(g.end_lo()) || !finite(g.end_hi())) continue;
      const bool chosen = static_cast<int32_t>(i) == nav->chosen_gap();
      const cv::Scalar& c = g.candidate() ? colour::kGap : colour::kGapNarrow;
      const cv::Point lo = to_point(t.to_pixel(g.end_lo().x_m(), g.end_lo().y_m()));
      const cv::Point hi = to_point(t.to_pixel(g.end_hi().x_m(), g.end_hi().y_m()));
      cv::line(roi, lo, hi, c, chosen ? 3 : 1, cv::LINE_8);
      cv::circle(roi, lo, 5, c, 2, cv::LINE_8);
      cv::circle(roi, hi, 5, c, 2, cv::LINE_8);
    }
  }
  if (options.scan && model.scan) {
    const sensor_msgs::msg::LaserScan& s = *model.scan;
    for (size_t i = 0; i < s.ranges().size(); ++i) {
      const float r = s.ranges()[i];
      if (!std::isfinite(r) || r < s.range_min() || r > s.range_max()) continue;
      const float a = s.angle_min() + static_cast<float>(i) * s.angle_increment();
      if (!std::isfinite(a)) continue;
      cv::circle(roi, to_point(t.to_pixel(r * std::cos(a), r * std::sin(a))), 2, colour::kScan,
                 cv::FILLED, cv::LINE_8);
    }
  }
  if (options.obstacles && nav != nullptr) {
    // What the firmware saw inside R (no scan topic in standalone mode): the thesis's
    // ground station showed the obstacles being detected.
    for (const pasillo::msg::Point2& p : nav->obstacles()) {
      if (!finite(p)) continue;
      const cv::Point c = to_point(t.to_pixel(p.x_m(), p.y_m()));
      cv::circle(roi, c, 6, colour::kObstacle, cv::FILLED, cv::LINE_8);
    }
  }
  const bool chosen =
      options.gaps && nav != nullptr && nav->chosen_gap() >= 0 && finite(nav->chosen_point());
  if (chosen) {
    cv::line(roi, origin,
             to_point(t.to_pixel(nav->chosen_point().x_m(), nav->chosen_point().y_m())),
             colour::kChosen, 1, cv::LINE_8);
  }
  if (options.footprint) {
    cv::circle(roi, origin, std::max(2, static_cast<int>(t.scale() * model.vehicle_radius_m)),
               colour::kFootprint, 2, cv::LINE_8);
    cv::line(roi, origin, to_point(t.to_pixel(model.vehicle_radius_m, 0.0f)), colour::kFootprint, 2,
             cv::LINE_8);
  }
  if (options.yaw_arrow && (model.yaw || nav != nullptr)) {
    const float yaw = model.yaw ? model.yaw->yaw_rad() : nav->yaw_rad();
    if (std::isfinite(yaw)) {
      const cv::Point tip = to_point(
          t.to_pixel(options.yaw_arrow_m * std::cos(yaw), options.yaw_arrow_m * std::sin(yaw)));
      cv::arrowedLine(roi, origin, tip, colour::kYaw, 3, cv::LINE_8, 0, 0.2);
    }
  }
  // The chosen point on top of the yaw arrow, which often passes through it.
  if (chosen) {
    const cv::Point p = to_point(t.to_pixel(nav->chosen_point().x_m(), nav->chosen_point().y_m()));
    cv::circle(roi, p, 7, colour::kChosen, cv::FILLED, cv::LINE_8);
  }
  const char* grid_text = model.field.origin == GridOrigin::kNavigator ? "grid: navigator"
                          : model.field.origin == GridOrigin::kViewer
                              ? "grid: viewer (navigator config)"
                              : "grid: none";
  put_text(roi, "robot frame: x forward (up), y left; rings 1 m", 8, 18);
  put_text(roi, grid_text, 8, roi.rows - 10);
  return range;
}

cv::Mat render_view(const ViewModel& model, const RenderOptions& options) {
  const cv::Size size = frame_size(options);
  cv::Mat frame(size, CV_8UC3, cv::Scalar(28, 24, 24));
  const HeatRange range =
      draw_robot_view(frame(cv::Rect(0, 0, options.view_px, options.view_px)), model, options);
  // Once the node answered or a key was pressed: a node without a parameter service hides nothing.
  if (model.tuning && !model.tuning->node.empty() &&
      (!model.tuning->params.empty() || !model.tuning->status.empty())) {
    draw_tuning_box(frame(cv::Rect(0, 0, options.view_px, options.view_px)), *model.tuning);
  }
  const std::vector<std::string> keys = model.playback ? bag_key_help() : key_help();
  for (size_t i = 0; i < keys.size(); ++i) {
    put_text(frame, keys[i], 10 + static_cast<int>(i / 3) * (options.view_px / 2),
             options.view_px + 18 + static_cast<int>(i % 3) * 17, cv::Scalar(180, 180, 180), 0.42);
  }
  draw_status_panel(frame(cv::Rect(options.view_px, 0, options.panel_px, size.height)), model,
                    range);
  if (options.world_panel) {
    draw_world_panel(
        frame(cv::Rect(options.view_px + options.panel_px, 0, options.world_px, size.height)),
        model);
  }
  return frame;
}

void put_text(cv::Mat& img, const std::string& text, int x, int y, const cv::Scalar& c,
              double scale) {
  cv::putText(img, text, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
}

}  // namespace viewer
}  // namespace pasillo
