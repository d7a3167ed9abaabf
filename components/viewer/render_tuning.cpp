// The tuning box in the robot view's lower right corner: the shown navigator's tuned
// parameters (the selected one marked), each with its unit, range and step, and the
// status line of the last change (red when refused, with the node's reason).
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "components/viewer/render_parts.hpp"

namespace pasillo {
namespace viewer {
namespace {

constexpr int kWidthPx = 460;      // box width [px]
constexpr int kRowPx = 16;         // line height [px]
constexpr std::size_t kWrap = 64;  // status characters per line

// The status text cut into lines of at most kWrap characters, at spaces when possible.
std::vector<std::string> wrap(const std::string& text) {
  std::vector<std::string> lines;
  std::string rest = text;
  while (rest.size() > kWrap) {
    std::size_t cut = rest.rfind(' ', kWrap);
    if (cut == std::string::npos || cut == 0) cut = kWrap;
    lines.push_back(rest.substr(0, cut));
    rest = rest.substr(cut == kWrap ? cut : cut + 1);
  }
  if (!rest.empty()) lines.push_back(rest);
  return lines;
}

std::string row_text(const TunedParam& p) {
  char step[32];
  std::snprintf(step, sizeof(step), "%g", p.step);
  return p.key + " " + p.value + (p.unit.empty() ? "" : " " + p.unit) + "  " + p.range +
         (p.read_only ? "  read only" : std::string("  step ") + step);
}

}  // namespace

void draw_tuning_box(cv::Mat roi, const TuningView& t) {
  const std::vector<std::string> status = wrap(t.status);
  const int rows = 1 + static_cast<int>(std::max<std::size_t>(t.params.size(), 1)) +
                   static_cast<int>(status.size());
  const int height = rows * kRowPx + 10;
  const cv::Rect box(roi.cols - kWidthPx - 6, roi.rows - height - 6, kWidthPx, height);
  cv::Mat area = roi(box);
  area.convertTo(area, -1, 0.35);  // darkened, the view still faintly behind
  cv::rectangle(roi, box, cv::Scalar(120, 120, 120), 1, cv::LINE_8);
  int y = box.y + kRowPx;
  const int x = box.x + 8;
  put_text(roi, "parameters of " + t.node + (t.waiting ? "  (asking...)" : ""), x, y,
           cv::Scalar(120, 200, 255), 0.42);
  if (t.params.empty()) {
    y += kRowPx;
    put_text(roi, "none yet (rt/param_request)", x, y, cv::Scalar(150, 150, 150), 0.4);
  }
  for (std::size_t i = 0; i < t.params.size(); ++i) {
    y += kRowPx;
    const bool selected = i == t.selected;
    put_text(roi, (selected ? "> " : "  ") + row_text(t.params[i]), x, y,
             selected ? colour::kSafety : colour::kText, 0.4);
  }
  for (const std::string& line : status) {
    y += kRowPx;
    put_text(roi, line, x, y, t.refused ? cv::Scalar(80, 80, 255) : cv::Scalar(90, 200, 90), 0.4);
  }
}

}  // namespace viewer
}  // namespace pasillo
