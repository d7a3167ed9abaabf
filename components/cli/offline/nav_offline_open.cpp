// run_nav_offline(): picks the scan source of `pasillo nav offline` from the file's
// content (the MCAP magic: a recording, else a scan log) and runs the loop.
#include <cstdio>
#include <memory>
#include <string>

#include "components/cli/commands.hpp"
#include "components/cli/offline/log_scan_source.hpp"
#include "components/cli/offline/mcap_scan_source.hpp"
#include "components/cli/offline/nav_offline.hpp"

namespace pasillo {
namespace cli {

int run_nav_offline(const NavOfflineOptions& options) {
  std::string error;
  if (is_mcap_file(options.path)) {
    McapScanSource source;
    if (!source.open(options.path, options.scan_topic, &error)) {
      std::fprintf(stderr, "pasillo: error: %s\n", error.c_str());
      return kExitBadInput;
    }
    return run_nav_offline_on(options, source);
  }
  logs::LogOptions log_options;
  log_options.fov_deg = options.fov_deg;
  std::unique_ptr<logs::ScanLogReader> reader =
      logs::ScanLogReader::open(options.path, log_options, &error);
  if (!reader) {
    std::fprintf(stderr, "pasillo: error: %s\n", error.c_str());
    return kExitBadInput;
  }
  LogScanSource source(std::move(reader));
  return run_nav_offline_on(options, source);
}

}  // namespace cli
}  // namespace pasillo
