// FramePipeline: from a filled ViewModel to the frame, the same for the live
// viewer and the recording player: the world panel once the simulation shows
// up, the grid to draw (the navigator's when it sends one, held 2 s, else the
// viewer's own field of the latest scan), the rates over the last second, the
// drawing and its timing. Times are on the source's clock (steady time live,
// log time of the recording), so a recording gives the same frames each time.
#ifndef PASILLO_COMPONENTS_VIEWER_FRAME_PIPELINE_HPP
#define PASILLO_COMPONENTS_VIEWER_FRAME_PIPELINE_HPP

#include <spdlog/spdlog.h>
#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "components/viewer/field_estimate.hpp"
#include "components/viewer/latest_samples.hpp"
#include "components/viewer/render.hpp"
#include "components/viewer/viewer_settings.hpp"

namespace pasillo {
namespace viewer {

/// Render times [ms] for the summary, in fixed memory (a viewer runs for hours): a
/// histogram of 0.1 ms bins up to 1 s (percentiles to the bin's upper edge), with the
/// exact mean and maximum.
class RenderTimes {
 public:
  RenderTimes();
  void add(double ms);
  double mean() const;
  double max() const { return max_; }
  double percentile(double p) const;

 private:
  std::vector<uint32_t> bins_;
  uint64_t count_ = 0;
  double sum_ = 0.0;
  double max_ = 0.0;
};

class FramePipeline {
 public:
  FramePipeline(const ViewerSettings& settings, std::shared_ptr<spdlog::logger> log);

  /// Completes *model (field, world panel, rates against now) and draws it.
  const cv::Mat& draw(ViewModel* model, SampleTime now);
  /// The last frame drawn (empty before the first).
  const cv::Mat& frame() const { return frame_; }
  cv::Size size() const { return frame_size(render_); }
  uint64_t frames() const { return frames_; }
  /// Frames that showed a scan not drawn before [frames].
  uint64_t scans_rendered() const { return scans_rendered_; }
  const RenderTimes& times() const { return times_; }

 private:
  void choose_field(ViewModel* model, SampleTime now);

  std::shared_ptr<spdlog::logger> log_;
  WorldPanel world_;
  RenderOptions render_;
  FieldEstimator estimator_;
  cv::Mat frame_;
  uint64_t frames_ = 0;
  uint64_t scans_rendered_ = 0;
  uint64_t last_scan_drawn_ = 0;
  uint64_t field_scan_ = 0;
  std::optional<SampleTime> last_navigator_grid_;
  GridOrigin shown_origin_ = GridOrigin::kNone;
  std::optional<SampleTime> rate_start_;
  uint64_t rate_scans_ = 0;
  uint64_t rate_frames_ = 0;
  RenderTimes times_;
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_FRAME_PIPELINE_HPP
