// FrameSinks: video, snapshots and SIGUSR1 (see frame_sinks.hpp).
#include "components/viewer/frame_sinks.hpp"

#include <atomic>
#include <utility>

namespace pasillo {
namespace viewer {
namespace {

std::atomic<bool> g_snapshot_requested{false};

extern "C" void on_snapshot_signal(int) {
  g_snapshot_requested.store(true);
}

}  // namespace

FrameSinks::FrameSinks(const ViewerSettings& settings, std::shared_ptr<spdlog::logger> log)
    : log_(std::move(log)),
      snapshot_path_(settings.snapshot_path),
      snapshot_after_(settings.snapshot_after),
      video_(settings.video_path, settings.video_fps) {
  g_snapshot_requested.store(false);
  struct sigaction action {};
  action.sa_handler = on_snapshot_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGUSR1, &action, &previous_);
}

FrameSinks::~FrameSinks() {
  sigaction(SIGUSR1, &previous_, nullptr);
}

bool FrameSinks::open(cv::Size size, std::string* error) {
  return video_.open(size, error);
}

void FrameSinks::add(const cv::Mat& frame, uint64_t frames) {
  video_.write(frame);
  if (snapshot_after_ > 0 && frames == snapshot_after_) snapshot(frame, frames, "after");
  if (g_snapshot_requested.exchange(false)) snapshot(frame, frames, "signal");
}

void FrameSinks::snapshot(const cv::Mat& frame, uint64_t frames, const char* why) {
  if (snapshot_path_.empty() || frame.empty()) return;
  std::string reason;
  if (write_snapshot(snapshot_path_, frame, &reason)) {
    log_->info("snapshot path={} frame={} why={}", snapshot_path_, frames, why);
  } else {
    log_->error("snapshot_failed {}", reason);
    exit_status_ = 1;
  }
}

}  // namespace viewer
}  // namespace pasillo
