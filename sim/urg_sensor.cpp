// URG-04LX model: cast, add noise, quantise, encode limits, inject faults.
#include "sim/urg_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/scip/ranges.hpp"

namespace pasillo {
namespace sim {

core::ScanView UrgScan::view() const {
  return core::ScanView{range_m.data(),      range_m.size(), angle_min_rad,
                        angle_increment_rad, range_min_m,    range_max_m};
}

UrgSensor::UrgSensor(const UrgSensorConfig& config, uint64_t seed)
    : config_(config), geometry_{}, count_(0), random_(seed, 2) {
  const core::ConfigCheck check = config_.validate();
  if (!check.is_ok()) {
    throw std::invalid_argument(std::string("sensor.") + check.field + ": " + check.reason);
  }
  if (core::scip::scan_geometry(core::scip::kUrg04lxModel, config_.start_step, config_.end_step, 0,
                                2, &geometry_) != core::Status::kOk) {
    throw std::invalid_argument("sensor steps rejected by the URG-04LX angle model");
  }
  count_ = geometry_.count;
}

double UrgSensor::angle(size_t i) const {
  return static_cast<double>(geometry_.angle_min_rad) +
         static_cast<double>(i) * static_cast<double>(geometry_.angle_increment_rad);
}

double UrgSensor::true_range(const World& world, const Pose& pose, size_t i) const {
  return world.cast(Vec2{pose.x, pose.y}, pose.yaw + angle(i));
}

uint32_t UrgSensor::encode(double true_m) {
  if (config_.error_rate > 0.0 && random_.uniform() < config_.error_rate) {
    return 1 + static_cast<uint32_t>(random_.below(core::scip::kMinDistanceValue - 1));
  }
  if (!std::isfinite(true_m)) return 0;
  double d = true_m;
  if (config_.spurious_rate > 0.0 && random_.uniform() < config_.spurious_rate) {
    d = random_.uniform(config_.min_mm * 0.001, std::min(d, config_.max_mm * 0.001));
  } else {
    const double sigma =
        d <= config_.near_limit_m ? config_.sigma_near_m : config_.sigma_relative * d;
    d += sigma * random_.normal();
  }
  const double mm = std::round(d * 1000.0);
  if (mm > static_cast<double>(config_.max_mm)) return 0;
  if (mm < static_cast<double>(config_.min_mm)) return 1;  // too near: an error code, as the sensor
  return static_cast<uint32_t>(mm);
}

void UrgSensor::scan(const World& world, const Pose& pose, UrgScan* out) {
  out->raw_mm.resize(count_);
  out->range_m.resize(count_);
  for (size_t i = 0; i < count_; ++i) {
    out->raw_mm[i] = encode(true_range(world, pose, i));
    out->range_m[i] = core::scip::raw_to_metres(out->raw_mm[i]);
  }
  out->angle_min_rad = geometry_.angle_min_rad;
  out->angle_increment_rad = geometry_.angle_increment_rad;
  out->range_min_m = static_cast<float>(config_.min_mm) * 0.001f;
  out->range_max_m = static_cast<float>(config_.max_mm) * 0.001f;
}

}  // namespace sim
}  // namespace pasillo
