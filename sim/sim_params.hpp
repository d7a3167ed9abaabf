// The parameter tables of the simulator's models (core/common/params.hpp): the
// vehicle (VehicleConfig) and the URG-04LX's noise and faults (UrgSensorConfig),
// nested as a scenario file's `vehicle:` and `sensor:` sections. The scenario
// reader (sim/scenario.cpp), the models' validate(), `pasillo config describe
// sim` and docs/PARAMETERS.md derive from them. Defaults: the member initialisers.
#ifndef PASILLO_SIM_SIM_PARAMS_HPP
#define PASILLO_SIM_SIM_PARAMS_HPP

#include "core/common/params.hpp"
#include "sim/urg_sensor.hpp"
#include "sim/vehicle.hpp"

namespace pasillo {
namespace sim {

/// The model parameters a scenario file may set: its `vehicle:` and `sensor:` sections.
struct SimModelConfig {
  VehicleConfig vehicle;   ///< the F450 as flown (footprint: the navigator's nd.vehicle_diameter_m)
  UrgSensorConfig sensor;  ///< the URG-04LX's noise and faults
};

/// The description of VehicleConfig (a scenario file's `vehicle:`).
extern const core::ParamTable kVehicleParams;
/// The description of UrgSensorConfig's noise and faults (a scenario file's `sensor:`); the
/// scan geometry and encoding are the URG-04LX's own, checked by its rules.
extern const core::ParamTable kUrgSensorParams;
/// The description of SimModelConfig: groups `vehicle` and `sensor`.
extern const core::ParamTable kSimModelParams;

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_SIM_PARAMS_HPP
