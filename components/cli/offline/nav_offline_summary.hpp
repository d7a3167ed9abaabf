// What `pasillo nav offline` gathers over a log and how it prints it: the
// readable summary and the JSON object (--format json), the same numbers.
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_NAV_OFFLINE_SUMMARY_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_NAV_OFFLINE_SUMMARY_HPP

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "components/cli/commands.hpp"
#include "components/cli/offline/scan_source.hpp"
#include "core/eval/free_command.hpp"

namespace pasillo {
namespace cli {

/// Totals over the scans of one run.
struct NavOfflineSummary {
  std::size_t scans = 0;
  std::size_t non_finite_yaw = 0;
  std::map<std::string, std::size_t> situations;
  double sum_abs_yaw = 0.0;
  double max_abs_yaw = 0.0;
  double first_stamp_s = 0.0;
  double last_stamp_s = 0.0;
  std::vector<double> compute_us;
  core::FreeCommandConfig free_config;   ///< the metric's geometry (issue 16's defaults)
  core::FreeCommandTally free_commands;  ///< the free-command share
};

/// The readable summary.
void print_nav_offline_summary(std::FILE* out, const NavOfflineOptions& options,
                               const ScanSource& source, const NavOfflineSummary& s);
/// One JSON object with the summary's figures, and a newline.
void print_nav_offline_json(std::FILE* out, const NavOfflineOptions& options,
                            const ScanSource& source, const NavOfflineSummary& s);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_NAV_OFFLINE_SUMMARY_HPP
