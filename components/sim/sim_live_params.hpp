// pasillo-sim's parameters at run time (docs/PARAMS_LIVE.md), node "sim": the vehicle
// and sensor models of the scenario (sim/sim_params.hpp's tables) and the simulated
// pilot (PilotConfig, described here once). What a flight may change while it flies:
// the forward speed (without --pilot: the pilot model holds its own cruise speed) and
// the laser's noise and fault rates; the vehicle's dynamics and the pilot stay as the
// run started, so that a flight is still its scenario and seed.
#ifndef PASILLO_COMPONENTS_SIM_SIM_LIVE_PARAMS_HPP
#define PASILLO_COMPONENTS_SIM_SIM_LIVE_PARAMS_HPP

#include <vector>

#include "components/common/params/param_update.hpp"
#include "components/sim/pilot_model.hpp"
#include "core/common/params.hpp"
#include "sim/urg_sensor.hpp"
#include "sim/vehicle.hpp"

namespace pasillo {
namespace simproc {

/// What pasillo-sim serves.
struct SimLiveParams {
  sim::VehicleConfig vehicle;   ///< the scenario's (with --speed-m-s)
  sim::UrgSensorConfig sensor;  ///< the scenario's noise and faults
  PilotConfig pilot;            ///< --pilot-reaction-s, --pilot-handback-s, ...

  /// ok, or the first member out of its range (the vehicle's and the sensor's checks).
  core::ConfigCheck validate() const;
};

/// The description of PilotConfig (`pilot.*`).
extern const core::ParamTable kPilotParams;
/// The description of SimLiveParams: groups vehicle, sensor and pilot.
extern const core::ParamTable kSimLiveParams;

/// The keys that cannot change in flight; pilot: the pilot model flies (--pilot), and its
/// cruise speed is the vehicle's speed at start.
std::vector<params::ReadOnlyRule> sim_read_only(bool pilot);

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_SIM_LIVE_PARAMS_HPP
