// The viewer on a recording (pasillo-viewer --bag FILE.mcap): the frames the live
// viewer draws, from the recording's messages at their recorded times. Headless,
// frames are drawn at recorded times (one every --bag-rate / --video-fps recorded
// seconds, as fast as the machine goes) so the same file gives the same frames and
// video; with a window, playback follows the wall clock times the rate, with the
// playback keys (bag_control.hpp). No DDS participant.
#ifndef PASILLO_COMPONENTS_VIEWER_BAG_APP_HPP
#define PASILLO_COMPONENTS_VIEWER_BAG_APP_HPP

#include <spdlog/spdlog.h>

#include <memory>
#include <string>

#include "components/viewer/viewer_settings.hpp"

namespace pasillo {
namespace viewer {

/// The --bag options.
struct BagOptions {
  std::string path;      ///< the MCAP file
  double rate = 1.0;     ///< [-] recorded seconds per second (per 1/video_fps frame headless)
  double start_s = 0.0;  ///< [s] from the first message
  bool loop = false;     ///< at the end, again from start_s
};

/// Plays the recording until its end (headless, without loop), 'q' or a signal; the
/// exit status (0 clean, 2 bad file or option, 1 failure while running).
int run_bag_viewer(const ViewerSettings& settings, const BagOptions& bag,
                   const std::shared_ptr<spdlog::logger>& log);

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_BAG_APP_HPP
