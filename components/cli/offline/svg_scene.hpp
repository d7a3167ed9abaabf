// Renders one scan and what the navigator computed on it as an SVG picture:
// points, safety radius, principal axis, ND gaps, chosen point, yaw set-point.
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_SVG_SCENE_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_SVG_SCENE_HPP

#include <string>

#include "core/common/scan.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace cli {

/// What to draw beside the scan.
struct SvgSceneInfo {
  std::string title;           ///< caption line
  float safety_radius_m;       ///< [m] drawn as a dashed circle
  float vehicle_radius_m;      ///< [m] footprint
  float view_radius_m = 4.5f;  ///< [m] half extent of the picture
};

/// The SVG document for `scan` (filtered) and `result`.
std::string render_svg_scene(const core::ScanView& scan, const core::NavResult& result,
                             const SvgSceneInfo& info);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_SVG_SCENE_HPP
