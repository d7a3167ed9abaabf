// The replay picture as a PNG through OpenCV (core, imgproc, imgcodecs only).
#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "components/cli/offline/yaw_plot.hpp"

namespace pasillo {
namespace cli {

bool yaw_png_available() {
  return true;
}

bool write_yaw_png(const YawPlotLayout& layout, const std::string& path, std::string* error) {
  cv::Mat img(layout.height, layout.width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (const PlotLine& line : layout.lines) {
    const cv::Scalar colour(line.rgb & 0xff, (line.rgb >> 8) & 0xff, (line.rgb >> 16) & 0xff);
    const int thickness = std::max(1, static_cast<int>(line.width + 0.5));
    for (std::size_t i = 1; i < line.points.size(); ++i) {
      if (line.dashed && i % 2 == 0) continue;  // every other segment of a dashed line
      const cv::Point a(static_cast<int>(line.points[i - 1].first),
                        static_cast<int>(line.points[i - 1].second));
      const cv::Point b(static_cast<int>(line.points[i].first),
                        static_cast<int>(line.points[i].second));
      cv::line(img, a, b, colour, thickness, cv::LINE_AA);
    }
  }
  for (const PlotText& t : layout.texts) {
    cv::putText(img, t.text, cv::Point(static_cast<int>(t.x), static_cast<int>(t.y)),
                cv::FONT_HERSHEY_SIMPLEX, t.size / 28.0, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  try {
    if (cv::imwrite(path, img)) return true;
  } catch (const cv::Exception&) {  // its message spans lines: the path says enough
  }
  *error = "--png: cannot write " + path;
  return false;
}

}  // namespace cli
}  // namespace pasillo
