// The viewer's main loop: takes the latest samples from the ViewerNode, draws
// a frame when new data came (at least a few times a second for the status),
// shows it in a window when there is a display, writes the video and the
// snapshot, handles the keys, and stops after --frames / --duration-s or on
// SIGINT/SIGTERM (SIGUSR1 writes a snapshot).
#ifndef PASILLO_COMPONENTS_VIEWER_VIEWER_APP_HPP
#define PASILLO_COMPONENTS_VIEWER_VIEWER_APP_HPP

#include <spdlog/spdlog.h>

#include <cstdint>
#include <memory>
#include <string>

#include "components/common/dds/node.hpp"
#include "components/viewer/render.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace viewer {

/// When the world panel is drawn.
enum class WorldPanel : uint8_t { kAuto = 0, kOn, kOff };

/// The viewer's settings (its command-line options).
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
  core::NavigatorConfig navigator;  ///< the navigators' config: radii and the field to evaluate
  RenderOptions render;             ///< layout and layers
};

/// Runs the viewer until a stop condition; the exit status (0 clean, 2 bad option or
/// DDS set-up, 1 failure while running).
int run_viewer(const ViewerSettings& settings, const dds::NodeOptions& options,
               const std::shared_ptr<spdlog::logger>& log);

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_VIEWER_APP_HPP
