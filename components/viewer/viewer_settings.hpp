// The viewer's settings: the frame layout and layers (RenderOptions) and the
// whole ViewerSettings (window, snapshot, video, stop conditions, rates, world
// panel, the navigators' config), free of OpenCV and DDS so that their
// parameter tables (viewer_params.hpp) serve `pasillo config describe viewer`.
#ifndef PASILLO_COMPONENTS_VIEWER_VIEWER_SETTINGS_HPP
#define PASILLO_COMPONENTS_VIEWER_VIEWER_SETTINGS_HPP

#include <cstdint>
#include <string>

#include "core/common/status.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace viewer {

/// Layout and layers of a frame. Ranges and docs: kRenderParams (viewer.yaml's render:).
struct RenderOptions {
  uint16_t view_px = 720;          ///< [px] side of the square robot view
  float view_radius_m = 4.5f;      ///< [m] half the side of the robot view
  uint16_t panel_px = 360;         ///< [px] width of the status panel
  uint16_t world_px = 480;         ///< [px] width of the world panel
  bool world_panel = false;        ///< draw the simulated world panel (not a parameter: `world`)
  uint16_t arrow_every_cells = 6;  ///< [cells] spacing of the descent arrows
  float yaw_arrow_m = 1.6f;        ///< [m] length of the yaw set-point arrow
  // Layers, all on by default (tests switch them off to isolate one).
  bool heat_map = true;
  bool contours = true;  ///< iso-potential lines over the heat map
  bool rings = true;     ///< range rings every metre
  bool gradient = true;
  bool scan = true;
  bool safety_radius = true;
  bool axis = true;
  bool gaps = true;
  bool yaw_arrow = true;
  bool footprint = true;
  bool obstacles = true;  ///< NavTelemetry.obstacles (the firmware's, in standalone mode)
};

/// When the world panel is drawn.
enum class WorldPanel : uint8_t { kAuto = 0, kOn, kOff };

/// The viewer's settings (deploy/config/viewer.yaml and the command-line options). Ranges
/// and docs: kViewerParams.
struct ViewerSettings {
  bool window = true;           ///< open a window when $DISPLAY is set
  std::string snapshot_path;    ///< PNG written on 'p', SIGUSR1, after N frames and at exit
  uint64_t snapshot_after = 0;  ///< write the snapshot after this many frames, 0 = only at exit
  std::string video_path;       ///< MJPG .avi of every frame, empty = none
  double video_fps = 10.0;      ///< [Hz] playback rate of the video
  uint64_t max_frames = 0;      ///< stop after this many frames, 0 = no limit
  double duration_s = 0.0;      ///< [s] stop after this long, 0 = no limit
  double max_fps = 30.0;        ///< [Hz] frames drawn at most per second
  double min_fps = 4.0;         ///< [Hz] frames drawn at least per second (status refresh)
  WorldPanel world = WorldPanel::kAuto;  ///< auto: once rt/sim_state or rt/sim_world arrives
  std::string navigator_config;          ///< the navigators' YAML it came from (empty: defaults)
  core::NavigatorConfig navigator;  ///< the navigators' config: radii and the field to evaluate
  RenderOptions render;             ///< layout and layers

  /// ok, or the first key ("video_fps", "render.view_radius_m", ...) out of its range:
  /// kViewerParams' check, then the navigator's ("navigator.nd.margin_m").
  core::ConfigCheck validate() const;
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_VIEWER_SETTINGS_HPP
