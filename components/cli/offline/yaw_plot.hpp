// The picture of a replay: recorded and replayed yaw set-points over time (upper
// panel) and their difference (lower panel), the first divergence marked. One
// layout (YawPlotLayout), drawn as SVG text or, when the build has OpenCV's
// core/imgproc/imgcodecs (not the viewer), as a PNG.
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_YAW_PLOT_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_YAW_PLOT_HPP

#include <optional>
#include <string>
#include <vector>

namespace pasillo {
namespace cli {

/// What is drawn; NaN in a series means "no value at this scan".
struct YawPlot {
  std::string title;
  std::vector<double> t_s;               ///< [s] since the first scan
  std::vector<double> recorded_deg;      ///< [deg] recorded set-point
  std::vector<double> replayed_deg;      ///< [deg] replayed set-point
  std::optional<double> divergence_t_s;  ///< [s] first divergence
};

/// A line in pixel coordinates of the picture.
struct PlotLine {
  std::vector<std::pair<double, double>> points;  ///< [px] x right, y down
  unsigned rgb;                                   ///< 0xRRGGBB
  double width;                                   ///< [px]
  bool dashed;
};
struct PlotText {
  double x, y;  ///< [px] baseline start
  std::string text;
  double size;  ///< [px]
};

/// The picture as lines and texts (shared by the SVG and the PNG).
struct YawPlotLayout {
  int width = 1200, height = 700;
  std::vector<PlotLine> lines;
  std::vector<PlotText> texts;
};

YawPlotLayout layout_yaw_plot(const YawPlot& plot);
/// The layout as an SVG document.
std::string render_yaw_svg(const YawPlotLayout& layout);
/// True when this build can write PNGs (OpenCV found at configure time).
bool yaw_png_available();
/// Writes the layout as a PNG; false with *error (one line).
bool write_yaw_png(const YawPlotLayout& layout, const std::string& path, std::string* error);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_YAW_PLOT_HPP
