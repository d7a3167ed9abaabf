// `pasillo chaos`: flies scenario families in real time with the real
// processes while a seeded schedule injects faults (docs/RELIABILITY.md,
// "Chaos flights"); per flight and over the run: goal share, collisions,
// neutral latency, recovery time per fault kind, leftovers; text and JSON.
#ifndef PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_COMMAND_HPP
#define PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_COMMAND_HPP

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace pasillo {
namespace cli {

/// Options of `pasillo chaos`.
struct ChaosOptions {
  uint64_t seed = 1;          ///< the one seed of the schedule
  int flights = 3;            ///< flights to fly
  int faults_per_flight = 3;  ///< faults in each flight
  int first_flight = 0;       ///< replay from this flight index (same schedule)
  /// default: gallery, pipe, t_junction, l_corner, cross, gap, two_obstacles
  std::vector<std::string> families;
  std::vector<uint64_t> variant_seeds;               ///< scenario seeds drawn from (default 1..20)
  std::vector<std::string> kinds;                    ///< fault kinds (default: all)
  bool no_viewer = false;                            ///< no viewer process
  double pilot_reaction_s = 1.0;                     ///< [s]
  double time_limit_s = 0.0;                         ///< [s] 0: the scenario's
  double neutral_bound_ms = 300.0;                   ///< [ms]
  double recovery_bound_s = 15.0;                    ///< [s]
  std::string json_path;                             ///< JSON report ("" : none)
  std::string logs_dir = "/tmp/pasillo-chaos-logs";  ///< logs of failed flights
  bool keep_logs = false;                            ///< keep every flight's logs
  std::string source_dir;    ///< checkout ("" : $PASILLO_SOURCE_DIR, else the build's)
  bool no_netns = false;     ///< stay in the caller's network namespace (no DDS faults)
  bool list_kinds = false;   ///< print the fault kinds and exit
  bool no_faults = false;    ///< fly the schedule's scenarios without its faults
  bool signed_link = false;  ///< sign the link (a fresh key per flight); adds link_replay
};

/// Adds `chaos` to app; returns the subcommand (selected when parsed).
CLI::App* add_chaos_command(CLI::App& app, ChaosOptions* options);
/// Flies the run; 0 when every flight passed, 1 when one failed, 2 for bad options.
int run_chaos(const ChaosOptions& options);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_COMMAND_HPP
