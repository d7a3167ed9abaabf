// The one scan-interval rule: the time dt between two navigated scans, from
// their sensor time stamps in whole milliseconds (the URG-04LX's resolution),
// for the yaw rate limit. SCIP stamps are unwrapped with
// core::scip::TimestampUnwrapper first; a host with ROS stamps rounds them to
// milliseconds with stamp_ms(). Every navigating host uses it (ScanPipeline).
#ifndef PASILLO_CORE_NAV_SCAN_INTERVAL_HPP
#define PASILLO_CORE_NAV_SCAN_INTERVAL_HPP

#include <stdint.h>

#include "core/common/status.hpp"

namespace pasillo {
namespace core {

/// Scan-interval parameters.
struct ScanIntervalConfig {
  float default_period_s = 0.1f;  ///< [s] dt of a first scan, a step back or a gap, (0, 10]
  uint32_t max_gap_ms = 1000u;    ///< [ms] a longer interval is a gap (restart), 1..60000

  /// Ok, or the offending field ("interval.<name>") and why.
  ConfigCheck validate() const;
};

/// A time stamp (seconds + nanoseconds, ROS builtin_interfaces/Time) rounded to
/// the nearest millisecond [ms]; negative seconds count as 0.
int64_t stamp_ms(int64_t sec, uint32_t nanosec);
/// A time stamp in seconds rounded to the nearest millisecond [ms] (logs) exactly as the
/// same stamp as a ROS Time (whole seconds, nanoseconds rounded) is by stamp_ms(); < 0 or
/// non-finite is 0.
int64_t seconds_to_ms(double stamp_s);

/// Decides dt for successive scans. interval_s() looks, accept() commits: a scan
/// the navigator rejects does not move the reference.
class ScanInterval {
 public:
  /// An invalid config makes every interval the default period of the defaults.
  explicit ScanInterval(const ScanIntervalConfig& config = ScanIntervalConfig());

  /// dt [s] of a scan stamped stamp_ms [ms] after the last accepted one: the
  /// default period for the first scan, a stamp not after the last (a repeat or
  /// a step back) or an interval over max_gap_ms; else the interval itself.
  float interval_s(int64_t stamp_ms) const;
  /// The scan stamped stamp_ms [ms] was navigated: the next interval starts there.
  void accept(int64_t stamp_ms);
  /// interval_s() then accept() [s].
  float next(int64_t stamp_ms);
  /// Forgets the last scan (the next one is a first scan).
  void reset() { started_ = false; }
  /// True after the first accept().
  bool started() const { return started_; }

 private:
  ScanIntervalConfig config_;
  bool started_;
  int64_t last_ms_;
};

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_NAV_SCAN_INTERVAL_HPP
