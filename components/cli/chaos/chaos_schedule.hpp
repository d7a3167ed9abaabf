// The seeded fault schedule of `pasillo chaos`: which scenario each flight
// flies and which faults hit it when, all drawn from one seed, so that a seed
// (and a flight index) reproduces a flight's schedule exactly.
#ifndef PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_SCHEDULE_HPP
#define PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_SCHEDULE_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace pasillo {
namespace cli {
namespace chaos {

/// Every fault kind the harness knows, in a fixed order: "ACTION:TARGET" for a process
/// (kill9, stop, restart of laser, filter, nav_active, nav_standby, gateway, viewer), the
/// simulator's laser_hangup, laser_noise, link_corrupt, link_drop, link_duplicate,
/// link_silence, the network's dds_loss and dds_blackout (nftables) and dds_delay and
/// dds_reorder (netem, else the NFQUEUE delayer: chaos_net.hpp), and supervisor_kill,
/// supervisor_restart.
const std::vector<std::string>& all_fault_kinds();
/// The kinds only a signed link is flown with (`pasillo chaos --signed`), drawn after
/// all_fault_kinds() so that an unsigned run's seeds keep their schedules: link_replay, an
/// attacker who jams the gateway and replays its traffic of 2 s before (an unsigned link
/// cannot refuse it: docs/LINK.md "What signing does not protect against").
const std::vector<std::string>& signed_link_fault_kinds();
/// The family of a kind: "process", "laser", "link", "dds" or "supervisor".
std::string fault_family(const std::string& kind);

/// One planned fault.
struct PlannedFault {
  uint32_t id = 0;          ///< unique in the run: flight * 100 + index
  std::string kind;         ///< one of all_fault_kinds()
  double at_s = 0.0;        ///< [s] after the flight starts
  double duration_s = 0.0;  ///< [s] held this long (0: a kill or a restart)
};

/// One planned flight.
struct FlightPlan {
  int index = 0;              ///< 0-based flight number
  std::string family;         ///< scenario family (sim/scenarios/FAMILY.yaml)
  uint64_t variant_seed = 1;  ///< pasillo-sim --seed
  std::vector<PlannedFault> faults;
};

/// How the run is drawn.
struct ScheduleOptions {
  uint64_t seed = 1;                    ///< the one seed
  int flights = 3;                      ///< flights to plan
  int faults_per_flight = 3;            ///< faults in each flight
  double first_fault_s = 4.0;           ///< [s] first fault this long after the start (+ 0..1 s)
  double spacing_s = 8.0;               ///< [s] between fault starts (+ 0..2 s)
  std::vector<std::string> families;    ///< flown in turn
  std::vector<uint64_t> variant_seeds;  ///< drawn from (empty: 1..20)
  std::vector<std::string> kinds;       ///< drawn from, every kind before any repeats
};

/// The flights of options; kinds are dealt round-robin from a seeded shuffle, so every
/// kind comes once before any comes twice. Throws std::invalid_argument for an unknown kind
/// or an empty family list.
std::vector<FlightPlan> plan_flights(const ScheduleOptions& options);

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_SCHEDULE_HPP
