// libFuzzer target: any bytes as a scenario file (sim/scenarios/*.yaml), loaded by
// ScenarioFamily::load and instantiated for a few seeds, as `pasillo sim batch` and
// pasillo-sim do. Each step gives a world or throws ScenarioError with one line
// naming the file; any other exception, crash, hang or sanitizer report is a finding.
#include <stddef.h>
#include <stdint.h>

#include <cmath>
#include <string>

#include "sim/scenario.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

void check_world(const pasillo::sim::Scenario& s) {
  PASILLO_FUZZ_CHECK(std::isfinite(s.start.x) && std::isfinite(s.start.y) &&
                     std::isfinite(s.start.yaw));
  PASILLO_FUZZ_CHECK(std::isfinite(s.success.time_limit_s) && s.success.time_limit_s > 0.0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = pasillo::fuzz::write_input(data, size, "scenario.yaml");
  try {
    const pasillo::sim::ScenarioFamily family = pasillo::sim::ScenarioFamily::load(path);
    for (uint64_t seed : {0ull, 1ull, 12345ull}) {
      try {
        check_world(family.instantiate(seed));
      } catch (const pasillo::sim::ScenarioError& e) {
        pasillo::fuzz::check_one_line_error(e.what(), path);
      }
    }
  } catch (const pasillo::sim::ScenarioError& e) {
    pasillo::fuzz::check_one_line_error(e.what(), path);
  }
  return 0;
}
