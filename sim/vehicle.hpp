// The F450 as the simulator flies it: the pilot holds pitch, so the vehicle
// moves along its heading at a constant forward speed; the Naza turns at a
// yaw rate proportional to the yaw pulse's offset from neutral, reached with a
// first-order lag; an optional seeded lateral drift (Ornstein-Uhlenbeck
// velocity) stands for air currents and an imperfect hover.
#ifndef PASILLO_SIM_VEHICLE_HPP
#define PASILLO_SIM_VEHICLE_HPP

#include <cstdint>

#include "core/nav/navigator.hpp"
#include "sim/random.hpp"
#include "sim/world.hpp"

namespace pasillo {
namespace sim {

/// The vehicle's footprint radius: half the navigator's nd.vehicle_diameter_m (an
/// F450 with 10-inch propellers, 0.7 m), the one vehicle ND plans with and the
/// simulator judges collisions on [m].
inline double footprint_radius_m(const core::NavigatorConfig& navigator) {
  return 0.5 * static_cast<double>(navigator.nd.vehicle_diameter_m);
}

/// Vehicle parameters (the footprint is the navigator's: footprint_radius_m()); ranges and
/// docs: kVehicleParams (sim/sim_params.hpp), a scenario file's `vehicle:` section.
struct VehicleConfig {
  double speed_m_s = 0.5;           ///< [m/s] forward speed the pilot holds, >= 0
  double neutral_us = 1500.0;       ///< [us] yaw pulse with no turn
  double full_scale_us = 500.0;     ///< [us] offset of the full-rate pulse (1000/2000 us), > 0
  double max_yaw_rate_rad_s = 1.5;  ///< [rad/s] yaw rate at full pulse, > 0 (CCW above neutral)
  double yaw_lag_s = 0.2;           ///< [s] time constant of the yaw-rate response, >= 0
  double drift_sigma_m_s = 0.0;     ///< [m/s] standard deviation of the lateral drift, >= 0
  double drift_tau_s = 2.0;         ///< [s] correlation time of the drift, > 0

  /// ok, or the first member out of its range: kVehicleParams' check.
  core::ConfigCheck validate() const;
};

/// What the vehicle is doing.
struct VehicleState {
  Pose pose;              ///< [m, rad]
  double yaw_rate_rad_s;  ///< [rad/s] current yaw rate, CCW positive
  double drift_m_s;       ///< [m/s] current lateral drift velocity (to the left)
};

/// Kinematic vehicle; drift comes from its own seeded stream.
class Vehicle {
 public:
  /// Starts at rest at start; throws std::invalid_argument for a bad config.
  Vehicle(const VehicleConfig& config, const Pose& start, uint64_t seed);

  /// Yaw rate the pulse commands once the lag settles [rad/s] (clamped to full scale).
  double commanded_rate(double pulse_us) const;
  /// Advances dt_s [s] (> 0) with yaw pulse pulse_us [us] held.
  void step(double pulse_us, double dt_s);
  const VehicleState& state() const { return state_; }
  const VehicleConfig& config() const { return config_; }
  /// Forward speed from now on (a pilot braking or speeding up) [m/s], >= 0; the lateral
  /// drift scales with drift_scale [-] (0: a pilot holding station).
  void set_speed(double speed_m_s, double drift_scale = 1.0) {
    config_.speed_m_s = speed_m_s < 0.0 ? 0.0 : speed_m_s;
    drift_scale_ = drift_scale;
  }

 private:
  VehicleConfig config_;
  VehicleState state_;
  Random random_;
  double drift_scale_ = 1.0;
};

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_VEHICLE_HPP
