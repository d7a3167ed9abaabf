// pasillo-sim's DDS messages: the scenario as rt/sim_world (walls, obstacles,
// goal region, centre line) and the flight as rt/sim_state.
#ifndef PASILLO_COMPONENTS_SIM_SIM_MESSAGES_HPP
#define PASILLO_COMPONENTS_SIM_SIM_MESSAGES_HPP

#include <string>

#include "components/sim/flight_judge.hpp"
#include "pasillo/msg/SimState.h"
#include "pasillo/msg/SimWorld.h"
#include "sim/scenario.hpp"
#include "sim/vehicle.hpp"

namespace pasillo {
namespace simproc {

/// The scenario's geometry for viewers; name is the scenario's label (family or file).
pasillo::msg::SimWorld make_world_message(const sim::Scenario& scenario, const std::string& name,
                                          double footprint_radius_m);

/// Fills *out (keeping its scenario string's storage) from the vehicle, the judge and the
/// pulse; speed_m_s is what the pilot holds now (0 while waiting for the link) [m/s].
void fill_state_message(const std::string& name, uint64_t seed, const sim::VehicleState& vehicle,
                        double speed_m_s, double pulse_us, const FlightStatus& status,
                        pasillo::msg::SimState* out);

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_SIM_MESSAGES_HPP
