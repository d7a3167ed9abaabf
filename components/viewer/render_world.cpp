// The world panel (simulation): walls, circular obstacles, goal region, centre
// line, the trajectory so far and the vehicle with its footprint and heading.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "components/viewer/render_parts.hpp"

namespace pasillo {
namespace viewer {
namespace {

// World frame (x right, y up) to panel pixels, fitted to a bounding box.
class WorldTransform {
 public:
  WorldTransform(double x0, double y0, double x1, double y1, const cv::Rect& area) {
    const double w = std::max(x1 - x0, 1.0);
    const double h = std::max(y1 - y0, 1.0);
    scale_ = std::min(area.width / w, area.height / h);
    ox_ = area.x + 0.5 * (area.width - w * scale_) - x0 * scale_;
    oy_ = area.y + 0.5 * (area.height + h * scale_) + y0 * scale_;
  }
  cv::Point at(double x, double y) const {
    return cv::Point(static_cast<int>(std::lround(ox_ + x * scale_)),
                     static_cast<int>(std::lround(oy_ - y * scale_)));
  }
  double scale() const { return scale_; }

 private:
  double scale_ = 1.0;
  double ox_ = 0.0;
  double oy_ = 0.0;
};

struct Bounds {
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = std::numeric_limits<double>::infinity();
  double x1 = -std::numeric_limits<double>::infinity();
  double y1 = -std::numeric_limits<double>::infinity();
  void add(double x, double y, double r = 0.0) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x - r);
    y0 = std::min(y0, y - r);
    x1 = std::max(x1, x + r);
    y1 = std::max(y1, y + r);
  }
  bool valid() const { return x1 >= x0 && y1 >= y0; }
};

}  // namespace

void draw_world_panel(cv::Mat roi, const ViewModel& m) {
  roi.setTo(cv::Scalar(22, 22, 22));
  put_text(roi, "world (simulation)", 10, 22, cv::Scalar(255, 255, 255), 0.55);
  Bounds b;
  if (m.world) {
    for (const auto& w : m.world->walls()) {
      b.add(w.a().x_m(), w.a().y_m());
      b.add(w.b().x_m(), w.b().y_m());
    }
    for (const auto& c : m.world->circles())
      b.add(c.centre().x_m(), c.centre().y_m(), c.radius_m());
    for (const auto& p : m.world->goal()) b.add(p.x_m(), p.y_m());
  }
  for (const WorldPoint& p : m.trajectory) b.add(p.x_m, p.y_m, 0.5);
  if (m.sim) b.add(m.sim->x_m(), m.sim->y_m(), 0.5);
  if (!b.valid()) {
    put_text(roi, "no rt/sim_world or rt/sim_state yet", 10, 48, cv::Scalar(130, 130, 130));
    return;
  }
  const WorldTransform t(b.x0 - 0.3, b.y0 - 0.3, b.x1 + 0.3, b.y1 + 0.3,
                         cv::Rect(10, 40, roi.cols - 20, roi.rows - 170));
  if (m.world) {
    const auto& goal = m.world->goal();
    if (goal.size() >= 3) {
      std::vector<cv::Point> poly;
      for (const auto& p : goal) poly.push_back(t.at(p.x_m(), p.y_m()));
      cv::fillPoly(roi, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(40, 110, 40));
    }
    const auto& line = m.world->centre_line();
    for (size_t i = 1; i < line.size(); ++i) {
      cv::line(roi, t.at(line[i - 1].x_m(), line[i - 1].y_m()), t.at(line[i].x_m(), line[i].y_m()),
               cv::Scalar(170, 110, 60), 1, cv::LINE_AA);
    }
    for (const auto& w : m.world->walls()) {
      cv::line(roi, t.at(w.a().x_m(), w.a().y_m()), t.at(w.b().x_m(), w.b().y_m()),
               cv::Scalar(235, 235, 235), 2, cv::LINE_AA);
    }
    for (const auto& c : m.world->circles()) {
      cv::circle(roi, t.at(c.centre().x_m(), c.centre().y_m()),
                 std::max(1, static_cast<int>(c.radius_m() * t.scale())), cv::Scalar(160, 160, 160),
                 cv::FILLED, cv::LINE_AA);
    }
  }
  for (size_t i = 1; i < m.trajectory.size(); ++i) {
    cv::line(roi, t.at(m.trajectory[i - 1].x_m, m.trajectory[i - 1].y_m),
             t.at(m.trajectory[i].x_m, m.trajectory[i].y_m), colour::kGap, 2, cv::LINE_AA);
  }
  int y = roi.rows - 120;
  if (m.sim) {
    const pasillo::msg::SimState& s = *m.sim;
    const float radius = m.world ? m.world->footprint_radius_m() : m.vehicle_radius_m;
    const cv::Point p = t.at(s.x_m(), s.y_m());
    const cv::Scalar c = s.collision() ? colour::kAxis : colour::kFootprint;
    cv::circle(roi, p, std::max(3, static_cast<int>(radius * t.scale())), c, 2, cv::LINE_AA);
    cv::line(roi, p,
             t.at(s.x_m() + 0.8 * std::cos(s.yaw_rad()), s.y_m() + 0.8 * std::sin(s.yaw_rad())), c,
             2, cv::LINE_AA);
    char buf[160];
    std::snprintf(buf, sizeof(buf), "%s seed %u  t %.1f s", s.scenario().c_str(), s.seed(),
                  s.sim_time_s());
    put_text(roi, buf, 10, y);
    std::snprintf(buf, sizeof(buf), "progress %.0f %%  speed %.2f m/s  pulse %u us",
                  100.0 * s.progress(), s.speed_m_s(), static_cast<unsigned>(s.pulse_us()));
    put_text(roi, buf, 10, y + 18);
    std::snprintf(buf, sizeof(buf), "clearance %.2f m (min %.2f m)", s.clearance_m(),
                  s.min_clearance_m());
    put_text(roi, buf, 10, y + 36);
    const std::string flags = std::string(s.collision() ? "COLLISION  " : "") +
                              (s.goal_reached() ? "goal reached  " : "") +
                              (s.finished() ? "finished" : "");
    if (!flags.empty())
      put_text(roi, flags, 10, y + 54, s.collision() ? colour::kAxis : colour::kYaw);
  } else {
    put_text(roi, "no rt/sim_state yet", 10, y, cv::Scalar(130, 130, 130));
  }
}

}  // namespace viewer
}  // namespace pasillo
