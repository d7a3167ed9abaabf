// SVG rendering of a scan and a navigator result; robot frame x forward is
// drawn upwards, y left is drawn to the left (as seen from above).
#include "components/cli/offline/svg_scene.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace pasillo {
namespace cli {
namespace {

constexpr int kSizePx = 640;

class Canvas {
 public:
  explicit Canvas(float view_radius_m) : scale_(0.5f * kSizePx / view_radius_m) {}
  // Robot frame to pixels: x forward -> up, y left -> left.
  float px(core::Point2 p) const { return 0.5f * kSizePx - p.y * scale_; }
  float py(core::Point2 p) const { return 0.62f * kSizePx - p.x * scale_; }
  float scale() const { return scale_; }

 private:
  float scale_;
};

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buffer[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return buffer;
}

std::string line(const Canvas& c, core::Point2 a, core::Point2 b, const char* id,
                 const char* style) {
  return format("<line id=\"%s\" x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" style=\"%s\"/>\n",
                id, static_cast<double>(c.px(a)), static_cast<double>(c.py(a)),
                static_cast<double>(c.px(b)), static_cast<double>(c.py(b)), style);
}

core::Point2 polar(float r, float a) {
  return core::Point2{r * std::cos(a), r * std::sin(a)};
}

}  // namespace

std::string render_svg_scene(const core::ScanView& scan, const core::NavResult& result,
                             const SvgSceneInfo& info) {
  const Canvas c(info.view_radius_m);
  const core::Point2 origin{0.0f, 0.0f};
  std::string svg = format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d "
      "%d\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"#fbfbf8\"/>\n",
      kSizePx, kSizePx, kSizePx, kSizePx);
  // Field of view edges.
  const float fov_r = info.view_radius_m * 1.5f;
  svg += line(c, origin, polar(fov_r, scan.angle_min_rad), "fov_min",
              "stroke:#bbbbbb;stroke-width:1;stroke-dasharray:2,4");
  svg += line(c, origin, polar(fov_r, scan.angle_max_rad()), "fov_max",
              "stroke:#bbbbbb;stroke-width:1;stroke-dasharray:2,4");
  // Safety radius and vehicle footprint.
  svg += format(
      "<circle id=\"safety_radius\" cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" "
      "style=\"fill:none;stroke:#e08a00;stroke-width:1.5;stroke-dasharray:6,4\"/>\n",
      static_cast<double>(c.px(origin)), static_cast<double>(c.py(origin)),
      static_cast<double>(info.safety_radius_m * c.scale()));
  svg += format(
      "<circle id=\"vehicle\" cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" "
      "style=\"fill:#dde6f0;stroke:#335577;stroke-width:1.5\"/>\n",
      static_cast<double>(c.px(origin)), static_cast<double>(c.py(origin)),
      static_cast<double>(info.vehicle_radius_m * c.scale()));
  // Scan points.
  svg += "<g id=\"scan\" fill=\"#222222\">\n";
  for (std::size_t i = 0; i < scan.count; ++i) {
    if (!scan.is_usable(i)) continue;
    const core::Point2 p = polar(scan.range_m[i], scan.angle_at(i));
    svg += format("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"1.6\"/>\n", static_cast<double>(c.px(p)),
                  static_cast<double>(c.py(p)));
  }
  svg += "</g>\n";
  // Principal axis (red, as the thesis's fig. 4.1), both ways.
  if (result.axis.valid) {
    const float a = result.axis.angle_rad;
    svg += line(c, polar(-info.view_radius_m, a), polar(info.view_radius_m, a), "principal_axis",
                "stroke:#d62020;stroke-width:2");
  }
  // ND gaps: end points and the minimum-distance segment; the chosen one in green.
  if (result.method == core::Method::kNd) {
    for (std::size_t g = 0; g < result.nd.gap_count; ++g) {
      const core::NdGap& gap = result.nd.gaps[g];
      const bool chosen = static_cast<int32_t>(g) == result.nd.chosen;
      const char* style = chosen ? "stroke:#1a9e3a;stroke-width:2.5"
                                 : (gap.candidate ? "stroke:#3a7bd5;stroke-width:1.5"
                                                  : "stroke:#999999;stroke-width:1");
      svg += line(c, gap.closest_lo_m, gap.closest_hi_m, chosen ? "chosen_gap" : "gap", style);
      for (const core::Point2& e : {gap.end_lo_m, gap.end_hi_m}) {
        svg += format("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" style=\"fill:none;%s\"/>\n",
                      static_cast<double>(c.px(e)), static_cast<double>(c.py(e)), style);
      }
    }
    if (result.nd.chosen >= 0) {
      const core::Point2 p = result.nd.chosen_point_m;
      svg += format(
          "<circle id=\"chosen_point\" cx=\"%.1f\" cy=\"%.1f\" r=\"5\" style=\"fill:#1a9e3a\"/>\n",
          static_cast<double>(c.px(p)), static_cast<double>(c.py(p)));
    }
  }
  // Yaw set-point arrow (fig. 4.7).
  const core::Point2 tip = polar(1.5f, result.yaw_rad);
  svg += line(c, origin, tip, "yaw_setpoint", "stroke:#111111;stroke-width:3");
  const core::Point2 left = polar(1.3f, result.yaw_rad + 0.08f);
  const core::Point2 right = polar(1.3f, result.yaw_rad - 0.08f);
  svg += format("<polygon points=\"%.1f,%.1f %.1f,%.1f %.1f,%.1f\" fill=\"#111111\"/>\n",
                static_cast<double>(c.px(tip)), static_cast<double>(c.py(tip)),
                static_cast<double>(c.px(left)), static_cast<double>(c.py(left)),
                static_cast<double>(c.px(right)), static_cast<double>(c.py(right)));
  // Caption and legend.
  svg += format(
      "<text x=\"12\" y=\"22\" font-family=\"sans-serif\" font-size=\"14\">%s</text>\n"
      "<text x=\"12\" y=\"42\" font-family=\"sans-serif\" font-size=\"12\">method %s, situation "
      "%s, yaw %.1f deg</text>\n",
      info.title.c_str(), core::method_name(result.method), core::situation_name(result.situation),
      static_cast<double>(result.yaw_rad) * 180.0 / 3.14159265358979323846);
  svg += format(
      "<text x=\"12\" y=\"%d\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#444\">"
      "red: principal axis; orange: safety radius; black: yaw set-point</text>\n"
      "<text x=\"12\" y=\"%d\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#444\">"
      "gaps (minimum-distance segment): green chosen, blue wide enough, grey too narrow</text>\n"
      "</svg>\n",
      kSizePx - 28, kSizePx - 12);
  return svg;
}

}  // namespace cli
}  // namespace pasillo
