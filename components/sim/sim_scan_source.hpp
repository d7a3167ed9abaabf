// The emulated URG-04LX's scans in pasillo-sim: each scan period the
// simulated sensor casts its rays in the world from the vehicle's current
// pose (read from a SharedPose, so the flight loop may move it meanwhile).
#ifndef PASILLO_COMPONENTS_SIM_SIM_SCAN_SOURCE_HPP
#define PASILLO_COMPONENTS_SIM_SIM_SCAN_SOURCE_HPP

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "components/sim/shared_pose.hpp"
#include "components/urg_emulator/scan_source.hpp"
#include "sim/urg_sensor.hpp"
#include "sim/world.hpp"

namespace pasillo {
namespace simproc {

/// A ScanSource over a simulated world; next_scan() runs on the emulator's thread.
class SimScanSource : public urg::ScanSource {
 public:
  /// Throws std::invalid_argument for a sensor config the emulator cannot serve (steps other
  /// than 44..725) or a bad sensor config.
  SimScanSource(std::shared_ptr<const sim::World> world, const sim::UrgSensorConfig& sensor,
                uint64_t seed, std::shared_ptr<const SharedPose> pose);

  /// Scans the world from the pose of now: kScanReadings raw values (0 no return, 1..19
  /// error codes, else [mm]). Never fails.
  bool next_scan(std::vector<uint32_t>* raw_mm_out, std::string* error) override;

  /// Scans made so far [scans] (any thread).
  uint64_t scans() const { return scans_.load(); }
  /// The noise and fault rates of sensor from the next scan on (any thread).
  void set_noise(const sim::UrgSensorConfig& sensor);

 private:
  std::shared_ptr<const sim::World> world_;
  std::shared_ptr<const SharedPose> pose_;
  sim::UrgSensor sensor_;
  sim::UrgScan scan_;
  std::atomic<uint64_t> scans_{0};
  std::mutex noise_mutex_;
  std::optional<sim::UrgSensorConfig> noise_;  // a change for the next scan
};

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_SIM_SCAN_SOURCE_HPP
