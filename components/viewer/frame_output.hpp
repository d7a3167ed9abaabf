// Where rendered frames go besides the window: a PNG snapshot and an MJPG
// video (cv::VideoWriter, .avi, needs no ffmpeg) of a fixed frame size.
#ifndef PASILLO_COMPONENTS_VIEWER_FRAME_OUTPUT_HPP
#define PASILLO_COMPONENTS_VIEWER_FRAME_OUTPUT_HPP

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <cstdint>
#include <string>

namespace pasillo {
namespace viewer {

/// Writes frame to path (format from the extension); false with a reason in *error.
bool write_snapshot(const std::string& path, const cv::Mat& frame, std::string* error);

/// An MJPG video of a fixed frame size (frames of another size are scaled to it).
class VideoOutput {
 public:
  /// path empty: no video. fps [Hz] is the playback rate.
  VideoOutput(std::string path, double fps);
  ~VideoOutput();
  VideoOutput(const VideoOutput&) = delete;
  VideoOutput& operator=(const VideoOutput&) = delete;

  /// Creates the file for frames of size; false with a one-line reason in *error.
  bool open(cv::Size size, std::string* error);
  /// Appends one frame (nothing when not open).
  void write(const cv::Mat& frame);
  /// Finalises the file (also done by the destructor).
  void close();
  /// Frames written [frames].
  uint64_t frames() const { return frames_; }
  bool enabled() const { return !path_.empty(); }

 private:
  std::string path_;
  double fps_;
  cv::VideoWriter writer_;
  cv::Size size_;
  uint64_t frames_ = 0;
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_FRAME_OUTPUT_HPP
