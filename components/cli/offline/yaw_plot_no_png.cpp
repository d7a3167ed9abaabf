// Without OpenCV at configure time: no PNG (the SVG is always there).
#include "components/cli/offline/yaw_plot.hpp"

namespace pasillo {
namespace cli {

bool yaw_png_available() {
  return false;
}

bool write_yaw_png(const YawPlotLayout&, const std::string& path, std::string* error) {
  *error = "--png " + path + ": this build has no OpenCV (use --svg)";
  return false;
}

}  // namespace cli
}  // namespace pasillo
