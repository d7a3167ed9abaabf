// Batch evaluation: a family's variants for seeds S .. S+N-1, each flown once
// in closed loop, summarised (success rate, collisions, clearance, time,
// centring, failing seeds) with the simulation speed measured.
#ifndef PASILLO_SIM_BATCH_RUNNER_HPP
#define PASILLO_SIM_BATCH_RUNNER_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "sim/closed_loop.hpp"
#include "sim/scenario.hpp"

namespace pasillo {
namespace sim {

/// Summary of a batch.
struct BatchSummary {
  std::string family;                   ///< family name
  std::string method;                   ///< navigator method name
  std::string navigator;                ///< who navigated: "pipeline" or "firmware"
  uint64_t seed = 0;                    ///< first seed
  size_t runs = 0;                      ///< runs flown
  size_t successes = 0;                 ///< runs that met the criteria
  size_t collisions = 0;                ///< runs that ended in a collision
  size_t timeouts = 0;                  ///< runs that ran out of time
  size_t blocked_reported = 0;          ///< runs in which kBlocked was reported
  double min_clearance_m = 0.0;         ///< [m] smallest centre clearance over all runs
  double mean_time_s = 0.0;             ///< [s] mean time of the successful runs (0 when none)
  double rms_centering_m = -1.0;        ///< [m] RMS centre-line offset over all scans (< 0: none)
  std::vector<uint64_t> failing_seeds;  ///< seeds of the runs that failed
  std::vector<std::string> failing_outcomes;  ///< their outcomes, same order
  double simulated_s = 0.0;                   ///< [s] simulated time of all runs
  double wall_s = 0.0;                        ///< [s] wall-clock time of the batch
  /// Successes / runs (0 for no runs).
  double success_rate() const {
    return runs == 0 ? 0.0 : static_cast<double>(successes) / static_cast<double>(runs);
  }
};

/// Flies runs variants of family from seed first_seed (variant and noise seeded alike).
BatchSummary run_batch(const ScenarioFamily& family, const LoopConfig& config, uint64_t first_seed,
                       size_t runs);

/// Summary of a single concrete scenario flown runs times with noise seeds from first_seed.
BatchSummary run_scenario(const Scenario& scenario, const LoopConfig& config, uint64_t first_seed,
                          size_t runs);

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_BATCH_RUNNER_HPP
