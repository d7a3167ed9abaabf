// What `pasillo chaos` measured: per flight (outcome, collisions, the monitor's
// findings, every fault's recovery, leftovers) and over the run (share reaching
// the goal, neutral latency and recovery time per fault kind as p50/p99/max), as
// text and JSON, and the verdict against the bounds.
#ifndef PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_REPORT_HPP
#define PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_REPORT_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "components/cli/chaos/chaos_schedule.hpp"

namespace pasillo {
namespace cli {
namespace chaos {

/// One fault as injected and as the simulator's monitor judged it.
struct FaultResult {
  PlannedFault planned;
  bool injected = false;    ///< false: the flight ended first, or the kind was skipped
  std::string skipped;      ///< why it was not injected ("" if it was)
  bool outage = false;      ///< the chain stopped steering because of it
  bool recovered = false;   ///< steering again afterwards
  double recovery_s = 0.0;  ///< [s] fault lifted -> steering again (0 when masked)
  bool cut_short = false;   ///< the flight ended during the fault's outage (not judged)
};

/// One flight.
struct FlightResult {
  FlightPlan plan;
  std::string outcome;  ///< pasillo-sim's: goal, collision, timeout, ...; "error" when no summary
  bool success = false;
  int collisions = 0;
  double time_s = 0.0;
  double min_clearance_m = 0.0;
  std::vector<double> neutral_latency_s;  ///< [s] one per outage
  uint32_t late_neutral = 0;
  /// [s] latencies measured while the simulator stalled (host overloaded): reported, not judged
  std::vector<double> stalled_latency_s;
  uint32_t stalls = 0;      ///< the simulator's loop gaps of 50 ms or more
  uint32_t late_skips = 0;  ///< the simulator fell 0.5 s behind
  uint32_t foreign_pulses = 0;
  uint32_t old_commands = 0;          ///< navigator set-points older than the newest (out of order)
  uint32_t stale_commands = 0;        ///< navigator set-points older than the bound on arrival
  uint32_t refused_setpoints = 0;     ///< set-points the firmware may not act on (signing)
  uint64_t replayed_bytes = 0;        ///< link_replay: old bytes delivered to the firmware
  std::vector<double> command_age_s;  ///< [s] age of each fresh command at the firmware
  std::vector<double> stale_age_s;    ///< [s] age of each stale command at the firmware
  uint32_t outages = 0;
  uint32_t pilot_takeovers = 0;
  double pilot_s = 0.0;
  std::vector<FaultResult> faults;
  std::vector<std::string> leftovers;  ///< processes, /dev/shm files, folders left behind
  std::vector<std::string> errors;     ///< harness problems (a process that never started...)
  std::string log_dir;                 ///< kept logs of a failed flight ("" when removed)
};

/// The bounds a flight is held to.
struct Bounds {
  double neutral_s = 0.3;    ///< [s] last fresh command -> neutral pulse
  double recovery_s = 15.0;  ///< [s] fault lifted -> steering again
};

/// A fault whose outage was still on when the flight ended sooner than the recovery bound
/// after it cannot be judged (the goal came first): marked cut short, not "not recovered"
/// (run 2029 flight 26: a supervisor_restart 1.06 s before the goal; one takes 1.0-1.1 s).
void settle_cut_short(FlightResult* flight, const Bounds& bounds);

/// The bounds this flight broke, one line each (empty: it passed).
std::vector<std::string> violations(const FlightResult& flight, const Bounds& bounds);

/// p in [0, 100] of values (nearest rank); 0 for none.
double percentile(std::vector<double> values, double p);

/// The run as text: a line per flight, then the aggregate table.
std::string format_text(const std::vector<FlightResult>& flights, const Bounds& bounds,
                        uint64_t seed);
/// The run as JSON (flights, aggregate, bounds, seed).
std::string format_json(const std::vector<FlightResult>& flights, const Bounds& bounds,
                        uint64_t seed);

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_REPORT_HPP
