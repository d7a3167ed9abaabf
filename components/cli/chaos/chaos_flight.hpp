// One chaos flight: pasillo-sim (the world, started by the harness so that it
// outlives a supervisor restart) with the chaos monitor and the pilot, `pasillo
// launch deploy/launch/chaos_chain.yaml` (the chain), the planned faults at
// their times, then the verdict inputs: the sim's summary and findings, and
// what was left behind.
#ifndef PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_FLIGHT_HPP
#define PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_FLIGHT_HPP

#include <string>

#include "components/cli/chaos/chaos_net.hpp"
#include "components/cli/chaos/chaos_report.hpp"
#include "components/cli/chaos/chaos_schedule.hpp"

namespace pasillo {
namespace cli {
namespace chaos {

/// Where things are and how a flight runs.
struct FlightEnvironment {
  std::string bin_dir;            ///< the pasillo programs (the folder of `pasillo`)
  std::string source_dir;         ///< checkout: sim/scenarios, deploy/launch, deploy/config
  std::string logs_dir;           ///< a failed flight's logs are kept under it ("" : /tmp)
  bool viewer = true;             ///< run the headless viewer
  double pilot_reaction_s = 1.0;  ///< [s]
  double time_limit_s = 0.0;      ///< [s] 0: the scenario's
  double wait_for_link_s = 60.0;  ///< [s] chain start-up allowance
  NetCapabilities net;            ///< what the DDS faults may use
  bool keep_logs = false;         ///< keep the logs of passing flights too
  bool signed_link = false;       ///< sign the link with a fresh key per flight (--signed)
};

/// Asks the flight in progress to stop (async-signal-safe: for a SIGINT/SIGTERM handler).
void request_stop();
/// True once request_stop() was called.
bool stop_requested();

/// Flies plan; never throws (problems are in FlightResult::errors).
FlightResult fly(const FlightPlan& plan, const FlightEnvironment& env, const Bounds& bounds);

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_FLIGHT_HPP
