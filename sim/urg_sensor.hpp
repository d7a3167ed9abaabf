// The Hokuyo URG-04LX as the simulator sees it: 682 steps (PP: AMIN 44, AMAX
// 725, AFRT 384, ARES 1024), ray cast against the world, data-sheet noise,
// quantised to whole millimetres, 2-character encoding range 20..4095 mm, and
// spurious readings and error codes at configurable rates. Raw values (what
// SCIP would carry) and REP-117 metres (what the filter sees) both come out.
#ifndef PASILLO_SIM_URG_SENSOR_HPP
#define PASILLO_SIM_URG_SENSOR_HPP

#include <cstdint>
#include <vector>

#include "core/common/scan.hpp"
#include "core/common/status.hpp"
#include "core/scip/angle_model.hpp"
#include "sim/random.hpp"
#include "sim/world.hpp"

namespace pasillo {
namespace sim {

/// Sensor model parameters.
///
/// Noise: the data sheet gives an accuracy of +/-10 mm up to 1 m and +/-1 % of
/// the distance beyond; we read the tolerance as 2 sigma of a Gaussian, so
/// sigma = 5 mm up to 1 m and 0.5 % of the distance beyond (continuous at 1 m).
/// Ranges and docs of the noise and faults: kUrgSensorParams (sim/sim_params.hpp), a
/// scenario file's `sensor:` section; the steps, limits and period are the URG-04LX's.
struct UrgSensorConfig {
  uint32_t start_step = 44;       ///< first step (AMIN) [step]
  uint32_t end_step = 725;        ///< last step (AMAX) [step]
  uint32_t min_mm = 20;           ///< DMIN: nearer than this reads as an error code [mm]
  uint32_t max_mm = 4095;         ///< largest value of the 2-character encoding [mm]
  double sigma_near_m = 0.005;    ///< [m] noise sigma up to near_limit_m, >= 0
  double near_limit_m = 1.0;      ///< [m] where the relative noise starts
  double sigma_relative = 0.005;  ///< [-] noise sigma per metre beyond near_limit_m, >= 0
  double spurious_rate = 0.0;     ///< [-] chance a reading is a random short return, [0, 1]
  double error_rate = 0.0;        ///< [-] chance a reading is an error code 1..19, [0, 1]
  double scan_period_s = 0.1;     ///< [s] one scan every 100 ms (600 rpm)

  /// ok, or the first member out of its range (steps: start <= end <= 768):
  /// kUrgSensorParams' check.
  core::ConfigCheck validate() const;
};

/// One simulated scan.
struct UrgScan {
  std::vector<uint32_t> raw_mm;      ///< SCIP values: 0 no return, 1..19 error codes, else [mm]
  std::vector<float> range_m;        ///< REP-117 metres (+inf no return, NaN error) [m]
  core::ScanView view() const;       ///< view with the URG geometry (range_max 4.095 m)
  float angle_min_rad = 0.0f;        ///< angle of reading 0 [rad]
  float angle_increment_rad = 0.0f;  ///< [rad]
  float range_min_m = 0.02f;         ///< [m]
  float range_max_m = 4.095f;        ///< [m]
};

/// The simulated laser; noise comes from its own seeded stream.
class UrgSensor {
 public:
  /// Throws std::invalid_argument for steps outside the URG-04LX's 0..768 or bad rates.
  UrgSensor(const UrgSensorConfig& config, uint64_t seed);

  /// Scans the world from pose (sensor at the vehicle centre, x forward) into *out.
  void scan(const World& world, const Pose& pose, UrgScan* out);
  /// Ideal distance of step i (no noise, no encoding) from pose [m].
  double true_range(const World& world, const Pose& pose, size_t i) const;
  /// The raw value for a true distance [m], with noise, quantisation and range limits.
  uint32_t encode(double true_m);
  /// Number of readings per scan.
  size_t count() const { return count_; }
  /// Angle of reading i in the sensor frame [rad].
  double angle(size_t i) const;
  const UrgSensorConfig& config() const { return config_; }
  /// Takes config's noise and fault rates from the next reading on (the steps, limits and
  /// period stay; config passed validate()). A live change (pasillo param set sim ...).
  void set_noise(const UrgSensorConfig& config) {
    config_.sigma_near_m = config.sigma_near_m;
    config_.near_limit_m = config.near_limit_m;
    config_.sigma_relative = config.sigma_relative;
    config_.spurious_rate = config.spurious_rate;
    config_.error_rate = config.error_rate;
  }

 private:
  UrgSensorConfig config_;
  core::scip::ScanGeometry geometry_;
  size_t count_;
  Random random_;
};

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_URG_SENSOR_HPP
