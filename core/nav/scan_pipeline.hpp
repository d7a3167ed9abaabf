// The one navigation pipeline of every host (thesis 4.2.3 and 5.3.1.1):
// median filter, then the scan interval from the sensor stamp, the navigator
// (principal axis, avoidance method) and the yaw set-point, over caller-owned
// storage. The two stages can run apart: the firmware's decode and navigation
// tasks, or the pasillo-filter and pasillo-navigator processes, where the
// navigator process gets already filtered scans (navigate()); both stages are
// the same calls as step(), so the set-point is the same.
#ifndef PASILLO_CORE_NAV_SCAN_PIPELINE_HPP
#define PASILLO_CORE_NAV_SCAN_PIPELINE_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/scan.hpp"
#include "core/common/status.hpp"
#include "core/filter/median_filter.hpp"
#include "core/nav/navigator.hpp"
#include "core/nav/scan_interval.hpp"

namespace pasillo {
namespace core {

/// Everything the pipeline is configured with.
struct PipelineConfig {
  MedianFilterConfig filter;    ///< median filter (filter stage)
  NavigatorConfig navigator;    ///< navigator and yaw set-point (navigator stage)
  ScanIntervalConfig interval;  ///< scan interval rule (navigator stage)

  /// Ok, or the offending field and why.
  ConfigCheck validate() const;
};

/// Median filter + scan interval + navigator, on caller storage.
class ScanPipeline {
 public:
  /// nd: ND storage (every method steers with it alone); field: optional
  /// potential field kept for viewers (navigator().potential_field()).
  ScanPipeline(const PipelineConfig& config, NdWorkspace& nd, PotentialWorkspace* field = nullptr);

  /// Filter stage: the median filter of raw into filtered[0..raw.count) (capacity
  /// floats); core::median_filter's statuses.
  Status filter(const ScanView& raw, float* filtered, size_t capacity,
                MedianFilterStats* stats = nullptr) const;
  /// Navigator stage on an already filtered scan with sensor stamp stamp_ms [ms]
  /// (unwrapped SCIP ms, or stamp_ms() of a ROS stamp). dt from ScanInterval;
  /// a rejected scan (not kOk) leaves the interval's reference where it was.
  Status navigate(const ScanView& filtered, int64_t stamp_ms, NavResult* out);
  /// Both stages: filter raw into filtered (capacity floats), then navigate.
  Status step(const ScanView& raw, int64_t stamp_ms, float* filtered, size_t capacity,
              NavResult* out);
  /// dt used by the last navigate() [s].
  float last_dt_s() const { return last_dt_s_; }
  /// Forgets the set-point, the ND hysteresis and the last stamp.
  void reset();
  /// The navigator stage (method switch, potential field for viewers).
  Navigator& navigator() { return navigator_; }
  /// The filter stage's configuration (the navigator's is navigator().config()).
  const MedianFilterConfig& filter_config() const { return filter_; }

 private:
  // No copy of the whole PipelineConfig: the navigator keeps its own (firmware RAM).
  MedianFilterConfig filter_;
  Navigator navigator_;
  ScanInterval interval_;
  float last_dt_s_;
};

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_SCAN_PIPELINE_HPP
