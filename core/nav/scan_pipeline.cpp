// ScanPipeline: the filter stage, then interval + navigator on the filtered scan.
#include "core/nav/scan_pipeline.hpp"

namespace pasillo {
namespace core {

ConfigCheck PipelineConfig::validate() const {
  ConfigCheck check = filter.validate();
  if (!check.is_ok()) return check;
  check = navigator.validate();
  if (!check.is_ok()) return check;
  return interval.validate();
}

ScanPipeline::ScanPipeline(const PipelineConfig& config, NdWorkspace& nd, PotentialWorkspace* field)
    : filter_(config.filter),
      navigator_(config.navigator, nd, field),
      interval_(config.interval),
      last_dt_s_(0.0f) {}

Status ScanPipeline::filter(const ScanView& raw, float* filtered, size_t capacity,
                            MedianFilterStats* stats) const {
  return median_filter(raw, filter_, filtered, capacity, stats);
}

Status ScanPipeline::navigate(const ScanView& filtered, int64_t stamp_ms, NavResult* out) {
  const float dt = interval_.interval_s(stamp_ms);
  const Status s = navigator_.step(filtered, dt, out);
  if (s == Status::kOk) {
    interval_.accept(stamp_ms);
    last_dt_s_ = dt;
  }
  return s;
}

Status ScanPipeline::step(const ScanView& raw, int64_t stamp_ms, float* filtered, size_t capacity,
                          NavResult* out) {
  const Status s = filter(raw, filtered, capacity);
  if (s != Status::kOk) return s;
  ScanView view = raw;
  view.range_m = filtered;
  return navigate(view, stamp_ms, out);
}

void ScanPipeline::reset() {
  navigator_.reset();
  interval_.reset();
}

}  // namespace core
}  // namespace pasillo
