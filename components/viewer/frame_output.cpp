// PNG snapshots and the MJPG video of the viewer.
#include "components/viewer/frame_output.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <exception>

namespace pasillo {
namespace viewer {

bool write_snapshot(const std::string& path, const cv::Mat& frame, std::string* error) {
  try {
    if (cv::imwrite(path, frame)) return true;
    *error = "--snapshot " + path + ": cannot write the image";
  } catch (const std::exception& e) {
    *error = "--snapshot " + path + ": " + e.what();
  }
  return false;
}

VideoOutput::VideoOutput(std::string path, double fps) : path_(std::move(path)), fps_(fps) {}

VideoOutput::~VideoOutput() {
  close();
}

bool VideoOutput::open(cv::Size size, std::string* error) {
  if (path_.empty()) return true;
  size_ = size;
  bool ok = false;
  try {
    ok = writer_.open(path_, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps_, size_, true);
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) *error = "--video " + path_ + ": cannot create an MJPG video there";
  return ok;
}

void VideoOutput::write(const cv::Mat& frame) {
  if (!writer_.isOpened()) return;
  if (frame.size() == size_) {
    writer_.write(frame);
  } else {
    cv::Mat scaled;
    cv::resize(frame, scaled, size_, 0.0, 0.0, cv::INTER_AREA);
    writer_.write(scaled);
  }
  ++frames_;
}

void VideoOutput::close() {
  if (writer_.isOpened()) writer_.release();
}

}  // namespace viewer
}  // namespace pasillo
