// SimScanSource: one simulated URG-04LX scan at the pose of the moment.
#include "components/sim/sim_scan_source.hpp"

#include <stdexcept>
#include <utility>

namespace pasillo {
namespace simproc {

namespace {

const sim::UrgSensorConfig& checked(const sim::UrgSensorConfig& sensor) {
  if (sensor.start_step != urg::kFirstStep || sensor.end_step != urg::kLastStep) {
    throw std::invalid_argument("sensor steps must be 44..725 (the emulated URG-04LX's MS range)");
  }
  return sensor;
}

}  // namespace

SimScanSource::SimScanSource(std::shared_ptr<const sim::World> world,
                             const sim::UrgSensorConfig& sensor, uint64_t seed,
                             std::shared_ptr<const SharedPose> pose)
    : world_(std::move(world)), pose_(std::move(pose)), sensor_(checked(sensor), seed) {
  if (!world_ || !pose_) throw std::invalid_argument("SimScanSource needs a world and a pose");
}

void SimScanSource::set_noise(const sim::UrgSensorConfig& sensor) {
  std::lock_guard<std::mutex> lock(noise_mutex_);
  noise_ = sensor;
}

bool SimScanSource::next_scan(std::vector<uint32_t>* raw_mm_out, std::string* error) {
  (void)error;
  {
    std::lock_guard<std::mutex> lock(noise_mutex_);
    if (noise_) sensor_.set_noise(*noise_);
    noise_.reset();
  }
  sensor_.scan(*world_, pose_->get(), &scan_);
  *raw_mm_out = scan_.raw_mm;
  scans_.fetch_add(1);
  return true;
}

}  // namespace simproc
}  // namespace pasillo
