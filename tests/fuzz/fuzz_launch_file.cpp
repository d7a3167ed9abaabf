// libFuzzer target: any bytes as a launch file (deploy/**/launch/*.yaml), read by
// load_launch_file as `pasillo launch` does. It gives processes that the supervisor
// can start (a name, a program, timeouts in range) or throws LaunchError with one
// line naming the file; any other exception, crash or sanitizer report is a finding.
#include <stddef.h>
#include <stdint.h>

#include <string>

#include "components/cli/launch/launch_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = pasillo::fuzz::write_input(data, size, "launch.yaml");
  try {
    const pasillo::launch::LaunchFile file =
        pasillo::launch::load_launch_file(path, {}, "/tmp/pasillo_fuzz_run");
    PASILLO_FUZZ_CHECK(!file.processes.empty());
    for (const pasillo::launch::ProcessSpec& p : file.processes) {
      PASILLO_FUZZ_CHECK(!p.name.empty() && !p.argv.empty());
      PASILLO_FUZZ_CHECK(p.ready_timeout_s >= 0.1 && p.ready_timeout_s <= 600.0);
      PASILLO_FUZZ_CHECK(p.stop_timeout_s >= 0.1 && p.stop_timeout_s <= 120.0);
      PASILLO_FUZZ_CHECK(p.max_restarts >= -1);
    }
  } catch (const pasillo::launch::LaunchError& e) {
    pasillo::fuzz::check_one_line_error(e.what(), path);
  }
  return 0;
}
