// Where `pasillo nav offline` takes its scans from: a scan log (scan_log.hpp) or a
// recording's scan topic (mcap_scan_source.hpp), one scan at a time with the
// stamp the core's scan-interval rule gets.
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_SCAN_SOURCE_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_SCAN_SOURCE_HPP

#include <cstddef>
#include <cstdint>
#include <string>

#include "components/common/scan_log.hpp"

namespace pasillo {
namespace cli {

/// One scan and the millisecond stamp of the core's scan-interval rule.
struct SourceScan {
  logs::LoggedScan scan;  ///< ranges, geometry, stamp [s]; `line` is the position in the source
  int64_t stamp_ms = 0;   ///< [ms] as the on-board host rounds it
};

class ScanSource {
 public:
  virtual ~ScanSource() = default;
  /// The next scan; false at the end (*error empty) or on an error (*error one line).
  virtual bool next(SourceScan* scan, std::string* error) = 0;
  /// "breezyslam-dat", "carmen", "csv", "mcap /scan", ...
  virtual std::string format_name() const = 0;
  /// Entries that are not scans and were skipped (log lines, undecodable messages).
  virtual std::size_t skipped() const = 0;
  /// Where a scan is, for error messages: "FILE:LINE", "FILE: /scan message N".
  virtual std::string position(const SourceScan& scan) const = 0;
  /// True when the scans are already median-filtered (a recorded /scan_filtered):
  /// only the navigator stage runs.
  virtual bool filtered() const = 0;
};

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_SCAN_SOURCE_HPP
