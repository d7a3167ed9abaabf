// The loop of `pasillo nav offline` over any scan source (no DDS): the entry
// run_nav_offline() (commands.hpp) opens the source and calls it.
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_NAV_OFFLINE_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_NAV_OFFLINE_HPP

#include "components/cli/commands.hpp"
#include "components/cli/offline/scan_source.hpp"

namespace pasillo {
namespace cli {

/// Filter (unless source.filtered()) and navigator over every scan of source; the exit status.
int run_nav_offline_on(const NavOfflineOptions& options, ScanSource& source);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_NAV_OFFLINE_HPP
