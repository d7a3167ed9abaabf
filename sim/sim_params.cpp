// The simulator's parameter tables (see the header) and the models' validate().
#include "sim/sim_params.hpp"

#include <stddef.h>

namespace pasillo {
namespace sim {

namespace {

using core::closed;
using core::ConfigCheck;
using core::open_closed;
using core::param;
using core::ParamEntry;

const ParamEntry kVehicleEntries[] = {
    param(PASILLO_PARAM_SLOT(VehicleConfig, speed_m_s), "m/s", closed(0.0f, 10.0f),
          "forward speed the pilot holds (pitch held, along the heading)"),
    param(PASILLO_PARAM_SLOT(VehicleConfig, neutral_us), "us", closed(1000.0f, 2000.0f),
          "yaw pulse that commands no turn"),
    param(PASILLO_PARAM_SLOT(VehicleConfig, full_scale_us), "us", open_closed(0.0f, 1000.0f),
          "pulse offset from neutral of the full yaw rate (1000/2000 us)"),
    param(PASILLO_PARAM_SLOT(VehicleConfig, max_yaw_rate_rad_s), "rad/s", closed(0.01f, 20.0f),
          "yaw rate at a full-scale pulse (CCW above neutral)"),
    param(PASILLO_PARAM_SLOT(VehicleConfig, yaw_lag_s), "s", closed(0.0f, 5.0f),
          "time constant of the first-order yaw-rate response", "0 = none"),
    param(PASILLO_PARAM_SLOT(VehicleConfig, drift_sigma_m_s), "m/s", closed(0.0f, 2.0f),
          "standard deviation of the lateral drift (Ornstein-Uhlenbeck velocity)", "0 = off"),
    param(PASILLO_PARAM_SLOT(VehicleConfig, drift_tau_s), "s", closed(0.01f, 100.0f),
          "correlation time of the drift"),
};

ConfigCheck urg_rules(const void* object) {
  const UrgSensorConfig& c = *static_cast<const UrgSensorConfig*>(object);
  if (c.end_step > 768u) return ConfigCheck::fail("end_step", "must be <= 768 (URG-04LX)");
  if (c.start_step > c.end_step) return ConfigCheck::fail("start_step", "must be <= end_step");
  return ConfigCheck::ok();
}

const ParamEntry kUrgSensorEntries[] = {
    param(PASILLO_PARAM_SLOT(UrgSensorConfig, sigma_near_m), "m", closed(0.0f, 1.0f),
          "noise sigma up to near_limit_m (data sheet +/-10 mm read as 2 sigma)"),
    param(PASILLO_PARAM_SLOT(UrgSensorConfig, near_limit_m), "m", open_closed(0.0f, 5.0f),
          "where the relative noise starts (data sheet: 1 m)"),
    param(PASILLO_PARAM_SLOT(UrgSensorConfig, sigma_relative), "", closed(0.0f, 1.0f),
          "noise sigma per metre beyond near_limit_m (data sheet +/-1 % read as 2 sigma)"),
    param(PASILLO_PARAM_SLOT(UrgSensorConfig, spurious_rate), "", closed(0.0f, 1.0f),
          "chance a reading is a random short return"),
    param(PASILLO_PARAM_SLOT(UrgSensorConfig, error_rate), "", closed(0.0f, 1.0f),
          "chance a reading is an error code 1..19"),
};

const ParamEntry kSimModelEntries[] = {
    core::param_group("vehicle", offsetof(SimModelConfig, vehicle), kVehicleParams,
                      "the vehicle model (sim/vehicle.hpp)"),
    core::param_group("sensor", offsetof(SimModelConfig, sensor), kUrgSensorParams,
                      "the URG-04LX model's noise and faults (sim/urg_sensor.hpp)"),
};

}  // namespace

const core::ParamTable kVehicleParams = {
    "VehicleConfig", kVehicleEntries, sizeof kVehicleEntries / sizeof kVehicleEntries[0], nullptr};
const core::ParamTable kUrgSensorParams = {"UrgSensorConfig", kUrgSensorEntries,
                                           sizeof kUrgSensorEntries / sizeof kUrgSensorEntries[0],
                                           urg_rules};
const core::ParamTable kSimModelParams = {"SimModelConfig", kSimModelEntries,
                                          sizeof kSimModelEntries / sizeof kSimModelEntries[0],
                                          nullptr};

core::ConfigCheck VehicleConfig::validate() const {
  return core::params_check(kVehicleParams, this);
}

core::ConfigCheck UrgSensorConfig::validate() const {
  return core::params_check(kUrgSensorParams, this);
}

}  // namespace sim
}  // namespace pasillo
