// Batch loop and aggregation, with wall-clock timing of the whole batch.
#include "sim/batch_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace pasillo {
namespace sim {

namespace {

class Accumulator {
 public:
  Accumulator(const std::string& family, const LoopConfig& config, uint64_t seed) {
    s_.family = family;
    s_.method = core::method_name(config.navigator.method);
    s_.navigator = loop_navigator_name(config.host);
    s_.seed = seed;
    s_.min_clearance_m = std::numeric_limits<double>::infinity();
  }
  void add(const RunResult& r, uint64_t seed) {
    ++s_.runs;
    if (r.success) {
      ++s_.successes;
      time_sum_ += r.time_s;
    } else {
      s_.failing_seeds.push_back(seed);
      s_.failing_outcomes.push_back(r.outcome);
    }
    if (r.collision) ++s_.collisions;
    if (r.timeout) ++s_.timeouts;
    if (r.blocked_reported) ++s_.blocked_reported;
    s_.min_clearance_m = std::min(s_.min_clearance_m, r.min_clearance_m);
    sq_sum_ += r.centring_sum_sq_m2;
    samples_ += r.centring_samples;
    s_.simulated_s += r.time_s;
  }
  BatchSummary finish(double wall_s) {
    s_.mean_time_s = s_.successes == 0 ? 0.0 : time_sum_ / static_cast<double>(s_.successes);
    s_.rms_centering_m = samples_ == 0 ? -1.0 : std::sqrt(sq_sum_ / static_cast<double>(samples_));
    if (s_.runs == 0) s_.min_clearance_m = 0.0;
    s_.wall_s = wall_s;
    return s_;
  }

 private:
  BatchSummary s_;
  double time_sum_ = 0.0;
  double sq_sum_ = 0.0;
  size_t samples_ = 0;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

BatchSummary run_batch(const ScenarioFamily& family, const LoopConfig& config, uint64_t first_seed,
                       size_t runs) {
  const auto start = std::chrono::steady_clock::now();
  Accumulator acc(family.name(), config, first_seed);
  for (size_t i = 0; i < runs; ++i) {
    const uint64_t seed = first_seed + i;
    acc.add(run_closed_loop(family.instantiate(seed), config, seed), seed);
  }
  return acc.finish(seconds_since(start));
}

BatchSummary run_scenario(const Scenario& scenario, const LoopConfig& config, uint64_t first_seed,
                          size_t runs) {
  const auto start = std::chrono::steady_clock::now();
  Accumulator acc(scenario.family, config, first_seed);
  for (size_t i = 0; i < runs; ++i) {
    const uint64_t seed = first_seed + i;
    acc.add(run_closed_loop(scenario, config, seed), seed);
  }
  return acc.finish(seconds_since(start));
}

}  // namespace sim
}  // namespace pasillo
