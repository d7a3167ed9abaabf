// pasillo-sim's live parameter tables and read-only keys (see sim_live_params.hpp).
#include "components/sim/sim_live_params.hpp"

#include <stddef.h>

#include "sim/sim_params.hpp"

namespace pasillo {
namespace simproc {
namespace {

using core::closed;
using core::open_closed;
using core::param;

const core::ParamEntry kPilotEntries[] = {
    param(PASILLO_PARAM_SLOT(PilotConfig, reaction_s), "s", closed(0.0f, 10.0f),
          "alarm on the ground station -> sticks taken"),
    param(PASILLO_PARAM_SLOT(PilotConfig, brake_m_s2), "m/s^2", open_closed(0.0f, 20.0f),
          "deceleration to a stop once in control"),
    param(PASILLO_PARAM_SLOT(PilotConfig, handback_s), "s", closed(0.0f, 30.0f),
          "the chain steering this long -> control handed back"),
    param(PASILLO_PARAM_SLOT(PilotConfig, accelerate_m_s2), "m/s^2", open_closed(0.0f, 20.0f),
          "back to the cruise speed after the hand-back"),
};

const core::ParamEntry kSimLiveEntries[] = {
    core::param_group("vehicle", offsetof(SimLiveParams, vehicle), sim::kVehicleParams,
                      "the vehicle model (the scenario's vehicle:)"),
    core::param_group("sensor", offsetof(SimLiveParams, sensor), sim::kUrgSensorParams,
                      "the URG-04LX model's noise and faults (the scenario's sensor:)"),
    core::param_group("pilot", offsetof(SimLiveParams, pilot), kPilotParams,
                      "the simulated pilot of chaos flights (--pilot)"),
};

}  // namespace

const core::ParamTable kPilotParams = {"PilotConfig", kPilotEntries,
                                       sizeof kPilotEntries / sizeof kPilotEntries[0], nullptr};
const core::ParamTable kSimLiveParams = {
    "SimLiveParams", kSimLiveEntries, sizeof kSimLiveEntries / sizeof kSimLiveEntries[0], nullptr};

core::ConfigCheck SimLiveParams::validate() const {
  const core::ConfigCheck v = vehicle.validate();
  if (!v.is_ok()) return v;
  return sensor.validate();
}

std::vector<params::ReadOnlyRule> sim_read_only(bool pilot) {
  const char* fixed = "the vehicle model is fixed at start (the scenario's vehicle:)";
  std::vector<params::ReadOnlyRule> rules = {
      {"vehicle.neutral_us", fixed},
      {"vehicle.full_scale_us", fixed},
      {"vehicle.max_yaw_rate_rad_s", fixed},
      {"vehicle.yaw_lag_s", fixed},
      {"vehicle.drift_sigma_m_s", fixed},
      {"vehicle.drift_tau_s", fixed},
      {"pilot.", "the pilot model is fixed at start (--pilot-*)"}};
  if (pilot) rules.push_back({"vehicle.speed_m_s", "the pilot holds its cruise speed (--pilot)"});
  return rules;
}

}  // namespace simproc
}  // namespace pasillo
