// FramePipeline: grid choice, rates and drawing of a frame (see frame_pipeline.hpp).
#include "components/viewer/frame_pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

namespace pasillo {
namespace viewer {
namespace {

constexpr size_t kBins = 10000;
constexpr double kBinMs = 0.1;
constexpr SampleTime kNavigatorGridHold = std::chrono::seconds(2);  // a navigator grid is kept

double seconds(SampleTime d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

RenderTimes::RenderTimes() : bins_(kBins, 0u) {}

void RenderTimes::add(double ms) {
  const double v = std::max(0.0, ms);
  const size_t bin = std::min(kBins - 1, static_cast<size_t>(v / kBinMs));
  ++bins_[bin];
  ++count_;
  sum_ += v;
  max_ = std::max(max_, v);
}

double RenderTimes::mean() const {
  return count_ == 0 ? 0.0 : sum_ / static_cast<double>(count_);
}

double RenderTimes::percentile(double p) const {
  if (count_ == 0) return 0.0;
  const uint64_t rank = static_cast<uint64_t>(p * static_cast<double>(count_ - 1)) + 1;
  uint64_t seen = 0;
  for (size_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= rank) return std::min(max_, static_cast<double>(i + 1) * kBinMs);
  }
  return max_;
}

FramePipeline::FramePipeline(const ViewerSettings& settings, std::shared_ptr<spdlog::logger> log)
    : log_(std::move(log)),
      world_(settings.world),
      render_(settings.render),
      estimator_(settings.navigator.potential) {
  render_.world_panel = settings.world == WorldPanel::kOn;
}

void FramePipeline::choose_field(ViewModel* model, SampleTime now) {
  // The navigator's grid when it sends one (kept between its --grid-every samples),
  // else the core's field of the latest scan.
  if (model->telemetry && model->telemetry->grid().rows() > 0 &&
      grid_from_telemetry(model->telemetry->grid(), &model->field)) {
    last_navigator_grid_ = now;
  } else if (model->scan &&
             (model->field.origin != GridOrigin::kNavigator || !last_navigator_grid_ ||
              now - *last_navigator_grid_ > kNavigatorGridHold)) {
    if (model->stats.scans_received != field_scan_ || model->field.origin != GridOrigin::kViewer) {
      const float goal = model->telemetry && model->telemetry->axis_valid()
                             ? model->telemetry->axis_angle_rad()
                             : 0.0f;
      estimator_.estimate(*model->scan, goal, &model->field);
      field_scan_ = model->stats.scans_received;
    }
  }
  if (model->field.origin != shown_origin_) {
    shown_origin_ = model->field.origin;
    log_->info("grid origin={}", shown_origin_ == GridOrigin::kNavigator ? "navigator"
                                 : shown_origin_ == GridOrigin::kViewer  ? "viewer"
                                                                         : "none");
  }
}

const cv::Mat& FramePipeline::draw(ViewModel* model, SampleTime now) {
  if (world_ == WorldPanel::kAuto && (model->sim || model->world)) render_.world_panel = true;
  choose_field(model, now);
  if (!rate_start_) rate_start_ = now;
  if (seconds(now - *rate_start_) >= 1.0) {
    const double span = seconds(now - *rate_start_);
    model->stats.scan_rate_hz =
        static_cast<double>(model->stats.scans_received - rate_scans_) / span;
    model->stats.render_fps = static_cast<double>(frames_ - rate_frames_) / span;
    rate_start_ = now;
    rate_scans_ = model->stats.scans_received;
    rate_frames_ = frames_;
  }
  const auto t0 = std::chrono::steady_clock::now();
  frame_ = render_view(*model, render_);
  const double render_ms =
      1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  times_.add(render_ms);
  model->stats.render_ms = render_ms;
  model->stats.frames_rendered = ++frames_;
  if (model->stats.scans_received != last_scan_drawn_) {
    ++scans_rendered_;
    last_scan_drawn_ = model->stats.scans_received;
  }
  return frame_;
}

}  // namespace viewer
}  // namespace pasillo
