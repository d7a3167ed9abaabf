// The scan-interval rule: first scan, repeats, steps back and gaps take the
// default period; otherwise the stamp difference in milliseconds.
#include "core/nav/scan_interval.hpp"

#include "core/common/math.hpp"

namespace pasillo {
namespace core {

ConfigCheck ScanIntervalConfig::validate() const {
  if (!is_finite(default_period_s) || default_period_s <= 0.0f || default_period_s > 10.0f) {
    return ConfigCheck::fail("interval.default_period_s", "must be in (0, 10] s");
  }
  if (max_gap_ms < 1u || max_gap_ms > 60000u) {
    return ConfigCheck::fail("interval.max_gap_ms", "must be in 1..60000 ms");
  }
  return ConfigCheck::ok();
}

int64_t stamp_ms(int64_t sec, uint32_t nanosec) {
  if (sec < 0) return 0;
  return sec * 1000 + static_cast<int64_t>((nanosec + 500000u) / 1000000u);
}

int64_t seconds_to_ms(double stamp_s) {
  if (!(stamp_s >= 0.0) || stamp_s > 9.0e15) return 0;
  // Split as a ROS stamp is (whole seconds, nanoseconds rounded), then one rounding rule,
  // stamp_ms(): a log's stamp and the same stamp published as a ROS Time give the same
  // millisecond (260.1595 s: 260159.49999999997 ms rounded directly, 260160 ms here).
  int64_t sec = static_cast<int64_t>(stamp_s);
  int64_t nsec = static_cast<int64_t>((stamp_s - static_cast<double>(sec)) * 1e9 + 0.5);
  if (nsec >= 1000000000) {
    nsec -= 1000000000;
    ++sec;
  }
  return stamp_ms(sec, static_cast<uint32_t>(nsec));
}

ScanInterval::ScanInterval(const ScanIntervalConfig& config)
    : config_(config.validate().is_ok() ? config : ScanIntervalConfig()),
      started_(false),
      last_ms_(0) {}

float ScanInterval::interval_s(int64_t stamp) const {
  if (!started_ || stamp <= last_ms_) return config_.default_period_s;
  const int64_t delta = stamp - last_ms_;
  if (delta > static_cast<int64_t>(config_.max_gap_ms)) return config_.default_period_s;
  return static_cast<float>(delta) * 0.001f;
}

void ScanInterval::accept(int64_t stamp) {
  started_ = true;
  last_ms_ = stamp;
}

float ScanInterval::next(int64_t stamp) {
  const float dt = interval_s(stamp);
  accept(stamp);
  return dt;
}

}  // namespace core
}  // namespace pasillo
