// `pasillo sim batch`: flies a scenario family's variants (or one scenario
// file) in process, faster than real time, and prints the summary as text
// or JSON; `--trajectory` writes the first run as CSV.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "components/cli/commands.hpp"
#include "components/common/config/config.hpp"
#include "sim/batch_runner.hpp"
#include "sim/sim_params.hpp"

namespace pasillo {
namespace cli {

namespace {

std::string scenario_dir(const SimBatchOptions& options) {
  if (!options.scenarios_dir.empty()) return options.scenarios_dir;
  const char* env = std::getenv("PASILLO_SIM_SCENARIOS_DIR");
  if (env != nullptr && *env != '\0') return env;
  return PASILLO_SIM_SCENARIO_DIR;
}

std::string config_path(const std::string& given, const char* name) {
  return given.empty() ? std::string(PASILLO_SIM_DEPLOY_CONFIG_DIR) + "/" + name : given;
}

nlohmann::json to_json(const sim::BatchSummary& s, const std::string& source) {
  nlohmann::json j;
  j["family"] = s.family;
  j["source"] = source;
  j["method"] = s.method;
  j["navigator"] = s.navigator;
  j["seed"] = s.seed;
  j["runs"] = s.runs;
  j["successes"] = s.successes;
  j["success_rate"] = s.success_rate();
  j["collisions"] = s.collisions;
  j["timeouts"] = s.timeouts;
  j["blocked_reported"] = s.blocked_reported;
  j["min_clearance_m"] = s.min_clearance_m;
  j["mean_time_s"] = s.mean_time_s;
  j["rms_centering_m"] =
      s.rms_centering_m < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(s.rms_centering_m);
  j["failing_seeds"] = s.failing_seeds;
  nlohmann::json outcomes = nlohmann::json::object();
  for (size_t i = 0; i < s.failing_seeds.size(); ++i) {
    outcomes[std::to_string(s.failing_seeds[i])] = s.failing_outcomes[i];
  }
  j["failing_outcomes"] = outcomes;
  j["simulated_s"] = s.simulated_s;
  j["wall_s"] = s.wall_s;
  j["sim_s_per_wall_s"] = s.wall_s > 0.0 ? s.simulated_s / s.wall_s : 0.0;
  return j;
}

void print_summary(const sim::BatchSummary& s) {
  std::printf("family %s, method %s, navigator %s, seeds %llu..%llu\n", s.family.c_str(),
              s.method.c_str(), s.navigator.c_str(), static_cast<unsigned long long>(s.seed),
              static_cast<unsigned long long>(s.seed + s.runs - (s.runs > 0 ? 1 : 0)));
  std::printf("  successes        %zu / %zu (%.1f %%)\n", s.successes, s.runs,
              100.0 * s.success_rate());
  std::printf("  collisions       %zu\n  timeouts         %zu\n  blocked reported %zu\n",
              s.collisions, s.timeouts, s.blocked_reported);
  std::printf("  min clearance    %.3f m\n  mean time        %.1f s (successful runs)\n",
              s.min_clearance_m, s.mean_time_s);
  if (s.rms_centering_m >= 0.0) {
    std::printf("  rms centring     %.3f m\n", s.rms_centering_m);
  } else {
    std::printf("  rms centring     - (no centre line)\n");
  }
  std::printf("  speed            %.0f simulated s per wall s (%.1f s simulated in %.2f s)\n",
              s.wall_s > 0.0 ? s.simulated_s / s.wall_s : 0.0, s.simulated_s, s.wall_s);
  for (size_t i = 0; i < s.failing_seeds.size(); ++i) {
    std::printf("  failed seed %llu: %s\n", static_cast<unsigned long long>(s.failing_seeds[i]),
                s.failing_outcomes[i].c_str());
  }
}

}  // namespace

int run_sim_batch(const SimBatchOptions& options) {
  if (options.family.empty() == options.scenario.empty()) {
    std::fprintf(stderr, "pasillo sim batch: error: give exactly one of --family or --scenario\n");
    return kExitBadInput;
  }
  sim::LoopConfig config;
  try {
    config.navigator =
        config::load_navigator_config(config_path(options.navigator_config, "navigator.yaml"));
    config.filter = config::load_filter_config(config_path(options.filter_config, "filter.yaml"));
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "pasillo sim batch: error: %s\n", e.what());
    return kExitBadInput;
  }
  if (!core::parse_method(options.method.c_str(), &config.navigator.method)) {
    std::fprintf(stderr,
                 "pasillo sim batch: error: --method '%s': expected axis, potential or nd\n",
                 options.method.c_str());
    return kExitBadInput;
  }
  if (!sim::parse_loop_navigator(options.navigator, &config.host)) {
    std::fprintf(stderr,
                 "pasillo sim batch: error: --navigator '%s': expected pipeline or firmware\n",
                 options.navigator.c_str());
    return kExitBadInput;
  }
  // The overrides are the vehicle's parameters: checked by its table (kVehicleParams).
  const struct {
    const char* option;
    const char* key;
    double value;
  } overrides[] = {{"--speed-m-s", "speed_m_s", options.speed_m_s},
                   {"--max-yaw-rate-rad-s", "max_yaw_rate_rad_s", options.max_yaw_rate_rad_s}};
  for (const auto& o : overrides) {
    if (std::isnan(o.value)) continue;  // not given: the scenario's
    sim::VehicleConfig vehicle;
    core::ParamValue v{o.value, 0};
    const core::ConfigCheck check = core::param_set(sim::kVehicleParams, &vehicle, o.key, v);
    if (!check.is_ok()) {
      std::fprintf(stderr, "pasillo sim batch: error: %s %g: %s\n", o.option, o.value,
                   check.reason);
      return kExitBadInput;
    }
  }
  config.speed_m_s = std::isnan(options.speed_m_s) ? -1.0 : options.speed_m_s;
  config.max_yaw_rate_rad_s =
      std::isnan(options.max_yaw_rate_rad_s) ? -1.0 : options.max_yaw_rate_rad_s;

  const std::string path = options.scenario.empty()
                               ? scenario_dir(options) + "/" + options.family + ".yaml"
                               : options.scenario;
  try {
    const sim::ScenarioFamily family = sim::ScenarioFamily::load(path);
    if (!options.trajectory.empty()) {
      std::vector<sim::StepRecord> records;
      sim::run_closed_loop(family.instantiate(options.seed), config, options.seed, &records);
      if (!sim::write_trajectory_csv(options.trajectory, records)) {
        std::fprintf(stderr, "pasillo sim batch: error: --trajectory '%s': cannot write the file\n",
                     options.trajectory.c_str());
        return kExitBadInput;
      }
    }
    const sim::BatchSummary summary =
        options.scenario.empty() ? sim::run_batch(family, config, options.seed, options.runs)
                                 : sim::run_scenario(family.instantiate(options.seed), config,
                                                     options.seed, options.runs);
    if (options.format == "json") {
      std::printf("%s\n", to_json(summary, path).dump().c_str());
    } else {
      print_summary(summary);
    }
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "pasillo sim batch: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pasillo sim batch: error: %s: %s\n", path.c_str(), e.what());
    return kExitBadInput;
  }
  return 0;
}

}  // namespace cli
}  // namespace pasillo
