// plan_flights: one std::mt19937_64 from the seed draws, in order, every
// flight's variant seed, its faults' kinds (a shuffled deck, reshuffled when
// empty), times and durations.
#include "components/cli/chaos/chaos_schedule.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>

namespace pasillo {
namespace cli {
namespace chaos {

namespace {

const char* const kTargets[] = {"laser",       "filter",  "nav_active",
                                "nav_standby", "gateway", "viewer"};
const char* const kActions[] = {"kill9", "stop", "restart"};

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// How long a fault of this kind is held [s] (0: a kill or a restart).
double draw_duration(const std::string& kind, std::mt19937_64& rng) {
  if (kind.compare(0, 5, "stop:") == 0) return uniform(rng, 1.0, 3.0);
  if (kind == "laser_hangup") return uniform(rng, 1.0, 3.0);
  if (kind == "laser_noise") return uniform(rng, 1.0, 2.0);
  if (kind == "link_silence") return uniform(rng, 0.5, 2.0);
  if (kind.compare(0, 5, "link_") == 0) return uniform(rng, 1.0, 2.0);
  if (kind == "dds_blackout") return uniform(rng, 0.5, 2.0);
  if (kind.compare(0, 4, "dds_") == 0) return uniform(rng, 2.0, 4.0);
  return 0.0;
}

}  // namespace

const std::vector<std::string>& all_fault_kinds() {
  static const std::vector<std::string> kinds = [] {
    std::vector<std::string> k;
    for (const char* action : kActions) {
      for (const char* target : kTargets) k.push_back(std::string(action) + ":" + target);
    }
    for (const char* s : {"laser_hangup", "laser_noise", "link_corrupt", "link_drop",
                          "link_duplicate", "link_silence", "dds_loss", "dds_blackout", "dds_delay",
                          "dds_reorder", "supervisor_kill", "supervisor_restart"}) {
      k.push_back(s);
    }
    return k;
  }();
  return kinds;
}

const std::vector<std::string>& signed_link_fault_kinds() {
  static const std::vector<std::string> kinds = {"link_replay"};
  return kinds;
}

std::string fault_family(const std::string& kind) {
  if (kind.find(':') != std::string::npos) return "process";
  if (kind.compare(0, 6, "laser_") == 0) return "laser";
  if (kind.compare(0, 5, "link_") == 0) return "link";
  if (kind.compare(0, 4, "dds_") == 0) return "dds";
  return "supervisor";
}

std::vector<FlightPlan> plan_flights(const ScheduleOptions& options) {
  if (options.families.empty()) throw std::invalid_argument("no scenario family");
  std::vector<std::string> known = all_fault_kinds();
  for (const std::string& k : signed_link_fault_kinds()) known.push_back(k);
  for (const std::string& k : options.kinds) {
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      throw std::invalid_argument("unknown fault kind '" + k + "'");
    }
  }
  std::vector<uint64_t> variants = options.variant_seeds;
  if (variants.empty()) {
    for (uint64_t s = 1; s <= 20; ++s) variants.push_back(s);
  }
  std::mt19937_64 rng(options.seed);
  std::vector<std::string> deck;
  std::vector<FlightPlan> plans;
  for (int i = 0; i < options.flights; ++i) {
    FlightPlan plan;
    plan.index = i;
    plan.family = options.families[static_cast<size_t>(i) % options.families.size()];
    plan.variant_seed = variants[rng() % variants.size()];
    double t = options.first_fault_s + uniform(rng, 0.0, 1.0);
    for (int j = 0; j < options.faults_per_flight && !options.kinds.empty(); ++j) {
      if (deck.empty()) {
        deck = options.kinds;
        std::shuffle(deck.begin(), deck.end(), rng);
      }
      PlannedFault f;
      f.id = static_cast<uint32_t>(i * 100 + j);
      f.kind = deck.back();
      deck.pop_back();
      f.at_s = t;
      f.duration_s = draw_duration(f.kind, rng);
      plan.faults.push_back(f);
      t += options.spacing_s + uniform(rng, 0.0, 2.0);
    }
    plans.push_back(plan);
  }
  return plans;
}

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo
