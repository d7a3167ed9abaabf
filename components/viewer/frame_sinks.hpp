// FrameSinks: where each frame goes besides the window, the same for the live
// viewer and the recording player: the --video file, the --snapshot PNG after
// --snapshot-after frames, on SIGUSR1 (while the sinks live), on 'p' and at exit.
#ifndef PASILLO_COMPONENTS_VIEWER_FRAME_SINKS_HPP
#define PASILLO_COMPONENTS_VIEWER_FRAME_SINKS_HPP

#include <signal.h>
#include <spdlog/spdlog.h>
#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>

#include "components/viewer/frame_output.hpp"
#include "components/viewer/viewer_settings.hpp"

namespace pasillo {
namespace viewer {

class FrameSinks {
 public:
  /// Installs the SIGUSR1 handler (the previous one is back at destruction).
  FrameSinks(const ViewerSettings& settings, std::shared_ptr<spdlog::logger> log);
  ~FrameSinks();
  FrameSinks(const FrameSinks&) = delete;
  FrameSinks& operator=(const FrameSinks&) = delete;

  /// Creates the video for frames of size; false with a one-line reason in *error.
  bool open(cv::Size size, std::string* error);
  /// Frame number `frames` was drawn: to the video, and the snapshot when it is due.
  void add(const cv::Mat& frame, uint64_t frames);
  /// Writes the snapshot of frame now (nothing without --snapshot); why is logged.
  void snapshot(const cv::Mat& frame, uint64_t frames, const char* why);
  /// Finalises the video.
  void close() { video_.close(); }
  uint64_t video_frames() const { return video_.frames(); }
  /// 1 once a snapshot could not be written, else 0.
  int exit_status() const { return exit_status_; }

 private:
  std::shared_ptr<spdlog::logger> log_;
  std::string snapshot_path_;
  uint64_t snapshot_after_;
  VideoOutput video_;
  int exit_status_ = 0;
  struct sigaction previous_ {};
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_FRAME_SINKS_HPP
