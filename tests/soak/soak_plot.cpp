// Drawing the soak's figure with OpenCV.
#include "tests/soak/soak_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace pasillo {
namespace soak {
namespace {

const cv::Scalar kBlack(0, 0, 0), kGrid(225, 225, 225), kWarmup(245, 235, 220);
// Distinct line colours (BGR), one per process in order.
const cv::Scalar kColours[] = {{180, 119, 31},  {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                               {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127},
                               {34, 189, 188},  {207, 190, 23}};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// A round tick step giving about `ticks` intervals over span.
double nice_step(double span, int ticks) {
  const double raw = span / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (raw <= m * p) return m * p;
  }
  return 10.0 * p;
}

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, std::fabs(v) < 10.0 && v != std::floor(v) ? "%.1f" : "%.0f", v);
  return s;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45,
          const cv::Scalar& colour = kBlack) {
  cv::putText(img, s, at, kFont, scale, colour, 1, cv::LINE_AA);
}

// One panel: value(row) of every process over time in `box`.
void panel(cv::Mat& img, cv::Rect box, const std::vector<std::string>& order,
           const std::map<std::string, std::vector<Row>>& rows,
           const std::function<double(const Row&)>& value, double t_max, double warmup_s,
           double t_scale, const std::string& t_label, const std::string& y_label) {
  double y_max = 0.0;
  for (const auto& [name, r] : rows) {
    for (const Row& row : r) y_max = std::max(y_max, value(row));
  }
  const double y_step = nice_step(std::max(y_max, 1e-3) * 1.05, 5);
  y_max = y_step * std::ceil(std::max(y_max, 1e-3) * 1.05 / y_step);
  auto px = [&](double t, double y) {
    return cv::Point(box.x + static_cast<int>(t / t_max * box.width),
                     box.y + box.height - static_cast<int>(y / y_max * box.height));
  };
  cv::rectangle(img, cv::Rect(px(0, y_max), px(std::min(warmup_s, t_max), 0)), kWarmup, cv::FILLED);
  for (double y = 0; y <= y_max + 1e-9; y += y_step) {
    cv::line(img, px(0, y), px(t_max, y), kGrid);
    text(img, number(y), px(0, y) + cv::Point(-48, 5));
  }
  const double t_step = nice_step(t_max * t_scale, 8) / t_scale;
  for (double t = 0; t <= t_max + 1e-9; t += t_step) {
    cv::line(img, px(t, 0), px(t, y_max), kGrid);
    text(img, number(t * t_scale), px(t, 0) + cv::Point(-10, 20));
  }
  cv::rectangle(img, box, kBlack);
  text(img, t_label, cv::Point(box.x + box.width / 2 - 40, box.y + box.height + 42), 0.5);
  text(img, y_label, cv::Point(box.x - 60, box.y - 10), 0.5);
  std::size_t colour = 0;
  for (const std::string& name : order) {
    const auto it = rows.find(name);
    const cv::Scalar c = kColours[colour++ % std::size(kColours)];
    if (it == rows.end() || it->second.empty()) continue;
    std::vector<cv::Point> line;
    for (const Row& row : it->second) line.push_back(px(row.t_s, value(row)));
    cv::polylines(img, line, false, c, 1, cv::LINE_AA);
  }
}

}  // namespace

bool write_plot(const std::string& png_path, const std::vector<std::string>& order,
                const std::map<std::string, std::vector<Row>>& rows, double warmup_s,
                const std::string& title, std::string* error) {
  const int width = 1400, height = 900, left = 90, right = 230, top = 60, gap = 90;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double t_max = 1.0;
  for (const auto& [name, r] : rows) {
    if (!r.empty()) t_max = std::max(t_max, r.back().t_s);
  }
  const bool minutes = t_max > 600.0;
  const double t_scale = minutes ? 1.0 / 60.0 : 1.0;
  const std::string t_label = minutes ? "time [min]" : "time [s]";
  const int panel_h = (height - top - gap - 60) / 2;
  const cv::Rect upper(left, top, width - left - right, panel_h);
  const cv::Rect lower(left, top + panel_h + gap, width - left - right, panel_h);
  text(img, title, cv::Point(left, 28), 0.6);
  panel(
      img, upper, order, rows, [](const Row& r) { return r.rss_kib / 1024.0; }, t_max, warmup_s,
      t_scale, t_label, "RSS [MiB]");
  panel(
      img, lower, order, rows, [](const Row& r) { return r.cpu_pct; }, t_max, warmup_s, t_scale,
      t_label, "CPU [% of one core]");
  // The legend, right of the panels.
  int y = top + 10;
  std::size_t colour = 0;
  for (const std::string& name : order) {
    const cv::Scalar c = kColours[colour++ % std::size(kColours)];
    cv::line(img, cv::Point(width - right + 20, y), cv::Point(width - right + 50, y), c, 2,
             cv::LINE_AA);
    text(img, name, cv::Point(width - right + 58, y + 5));
    y += 24;
  }
  cv::rectangle(img, cv::Rect(width - right + 20, y, 30, 14), kWarmup, cv::FILLED);
  text(img, "warm-up", cv::Point(width - right + 58, y + 12));
  try {
    if (cv::imwrite(png_path, img)) return true;
  } catch (const cv::Exception& e) {
    *error = e.what();
    return false;
  }
  *error = "cannot write " + png_path;
  return false;
}

}  // namespace soak
}  // namespace pasillo
