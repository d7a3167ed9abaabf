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
#include "components/viewer/viewer_settings.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace viewer {

/// Runs the viewer until a stop condition; the exit status (0 clean, 2 bad option or
/// DDS set-up, 1 failure while running).
int run_viewer(const ViewerSettings& settings, const dds::NodeOptions& options,
               const std::shared_ptr<spdlog::logger>& log);

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_VIEWER_APP_HPP
