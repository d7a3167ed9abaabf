// `pasillo chaos`: options, the network namespace, the plan, the flights, the report.
#include "components/cli/chaos/chaos_command.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "components/cli/chaos/chaos_flight.hpp"
#include "components/cli/chaos/chaos_net.hpp"
#include "components/cli/chaos/chaos_report.hpp"
#include "components/cli/chaos/chaos_schedule.hpp"
#include "components/cli/launch/supervisor.hpp"

namespace pasillo {
namespace cli {

namespace {

void on_stop_signal(int) {
  chaos::request_stop();
}

std::string source_dir(const ChaosOptions& o) {
  if (!o.source_dir.empty()) return o.source_dir;
  if (const char* env = std::getenv("PASILLO_SOURCE_DIR")) return env;
  return PASILLO_CHAOS_SOURCE_DIR;
}

}  // namespace

CLI::App* add_chaos_command(CLI::App& app, ChaosOptions* o) {
  CLI::App* c = app.add_subcommand(
      "chaos",
      "fly scenarios in real time with the real processes while a seeded schedule injects "
      "faults (docs/RELIABILITY.md)");
  c->add_option("--seed", o->seed, "the schedule's seed (default 1)");
  c->add_option("--flights", o->flights, "flights (default 3)")->check(CLI::Range(1, 100000));
  c->add_option("--faults-per-flight", o->faults_per_flight, "faults per flight (default 3)")
      ->check(CLI::Range(0, 10));
  c->add_option("--first-flight", o->first_flight,
                "start at this flight of the schedule (replays one: --first-flight N --flights 1)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--families", o->families,
                "scenario families flown in turn (default gallery,pipe,t_junction,l_corner,cross,"
                "gap,two_obstacles)")
      ->delimiter(',');
  c->add_option("--variant-seeds", o->variant_seeds, "scenario seeds drawn from (default 1..20)")
      ->delimiter(',');
  c->add_option("--kinds", o->kinds, "fault kinds drawn from (default all; see --list-kinds)")
      ->delimiter(',');
  c->add_flag("--list-kinds", o->list_kinds, "print the fault kinds and exit");
  c->add_flag("--no-faults", o->no_faults,
              "fly the same scenarios and seeds without injecting (a baseline for a failure)");
  c->add_flag("--signed", o->signed_link,
              "sign the gateway <-> firmware link with a fresh key per flight; the default "
              "kinds then include link_replay");
  c->add_flag("--no-viewer", o->no_viewer, "no viewer process (viewer faults are skipped)");
  c->add_option("--pilot-reaction-s", o->pilot_reaction_s,
                "the simulated pilot's reaction time [s] (default 1)")
      ->check(CLI::Range(0.0, 10.0));
  c->add_option("--time-limit-s", o->time_limit_s, "flight time limit [s] (default: scenario's)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--neutral-bound-ms", o->neutral_bound_ms,
                "last command -> neutral pulse, at most [ms] (default 300)")
      ->check(CLI::PositiveNumber);
  c->add_option("--recovery-bound-s", o->recovery_bound_s,
                "fault lifted -> steering again, at most [s] (default 15)")
      ->check(CLI::PositiveNumber);
  c->add_option("--json", o->json_path, "write the report as JSON here");
  c->add_option("--logs", o->logs_dir, "keep failed flights' logs here");
  c->add_flag("--keep-logs", o->keep_logs, "keep every flight's logs");
  c->add_option("--source-dir", o->source_dir,
                "checkout with sim/scenarios and deploy/ (default $PASILLO_SOURCE_DIR, else the "
                "build's)");
  c->add_flag("--no-netns", o->no_netns,
              "stay in this network namespace (the DDS faults are skipped)");
  return c;
}

int run_chaos(const ChaosOptions& o) {
  if (o.list_kinds) {
    for (const std::string& k : chaos::all_fault_kinds()) {
      std::printf("%-24s %s\n", k.c_str(), chaos::fault_family(k).c_str());
    }
    for (const std::string& k : chaos::signed_link_fault_kinds()) {
      std::printf("%-24s %s (--signed only)\n", k.c_str(), chaos::fault_family(k).c_str());
    }
    return 0;
  }
  chaos::ScheduleOptions s;
  s.seed = o.seed;
  s.flights = o.first_flight + o.flights;
  s.faults_per_flight = o.faults_per_flight;
  s.families = o.families.empty()
                   ? std::vector<std::string>{"gallery", "pipe", "t_junction",   "l_corner",
                                              "cross",   "gap",  "two_obstacles"}
                   : o.families;
  s.variant_seeds = o.variant_seeds;
  s.kinds = o.kinds.empty() ? chaos::all_fault_kinds() : o.kinds;
  if (o.kinds.empty() && o.signed_link) {
    for (const std::string& k : chaos::signed_link_fault_kinds()) s.kinds.push_back(k);
  }
  if (!o.signed_link) {
    for (const std::string& k : chaos::signed_link_fault_kinds()) {
      if (std::find(s.kinds.begin(), s.kinds.end(), k) != s.kinds.end()) {
        std::fprintf(stderr,
                     "pasillo chaos: --kinds: %s needs --signed (an unsigned link cannot refuse "
                     "a replay: docs/LINK.md)\n",
                     k.c_str());
        return 2;
      }
    }
  }
  std::vector<chaos::FlightPlan> plans;
  try {
    plans = chaos::plan_flights(s);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "pasillo chaos: --kinds: %s\n", e.what());
    return 2;
  }
  if (o.no_faults) {
    for (chaos::FlightPlan& p : plans) p.faults.clear();
  }
  chaos::FlightEnvironment env;
  env.bin_dir = launch::executable_dir();
  if (env.bin_dir.empty()) env.bin_dir = ".";
  env.source_dir = source_dir(o);
  for (const std::string& f : s.families) {
    if (!std::ifstream(env.source_dir + "/sim/scenarios/" + f + ".yaml")) {
      std::fprintf(stderr, "pasillo chaos: --families: %s/sim/scenarios/%s.yaml: no such file\n",
                   env.source_dir.c_str(), f.c_str());
      return 2;
    }
  }
  env.logs_dir = o.logs_dir;
  env.keep_logs = o.keep_logs;
  env.signed_link = o.signed_link;
  env.viewer = !o.no_viewer;
  env.pilot_reaction_s = o.pilot_reaction_s;
  env.time_limit_s = o.time_limit_s;
  if (o.no_netns) {
    env.net.why = "--no-netns: DDS faults skipped";
  } else {
    env.net = chaos::enter_private_network();
  }
  if (!env.net.why.empty()) std::fprintf(stderr, "pasillo chaos: %s\n", env.net.why.c_str());
  if (!env.net.delayer.empty()) {
    std::fprintf(stderr, "pasillo chaos: dds_delay and dds_reorder by %s\n",
                 env.net.delayer.c_str());
  }
  // Orphans of a killed supervisor are reparented here, so that none outlives the run.
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  ::signal(SIGPIPE, SIG_IGN);
  struct sigaction stop = {};
  stop.sa_handler = on_stop_signal;
  sigemptyset(&stop.sa_mask);
  ::sigaction(SIGINT, &stop, nullptr);
  ::sigaction(SIGTERM, &stop, nullptr);
  chaos::Bounds bounds;
  bounds.neutral_s = o.neutral_bound_ms / 1e3;
  bounds.recovery_s = o.recovery_bound_s;
  std::vector<chaos::FlightResult> results;
  bool failed = false;
  for (size_t i = static_cast<size_t>(o.first_flight); i < plans.size() && !chaos::stop_requested();
       ++i) {
    std::fprintf(stderr, "pasillo chaos: flight %zu: %s seed %llu, %zu faults\n", i,
                 plans[i].family.c_str(), static_cast<unsigned long long>(plans[i].variant_seed),
                 plans[i].faults.size());
    results.push_back(chaos::fly(plans[i], env, bounds));
    const std::vector<chaos::FlightResult> one{results.back()};
    const std::string text = chaos::format_text(one, bounds, o.seed);
    std::fprintf(stderr, "%s", text.substr(0, text.find("\nchaos run")).c_str());
    std::fprintf(stderr, "\n");
    if (!chaos::violations(results.back(), bounds).empty()) failed = true;
    if (!o.json_path.empty()) {  // rewritten after every flight: a long run is never lost
      std::ofstream(o.json_path) << chaos::format_json(results, bounds, o.seed);
    }
  }
  std::printf("%s", chaos::format_text(results, bounds, o.seed).c_str());
  return failed ? 1 : 0;
}

}  // namespace cli
}  // namespace pasillo
