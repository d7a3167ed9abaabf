// A scan log (BreezySLAM, CARMEN, CSV; plain or gzip) as a ScanSource: the log's
// stamps in seconds rounded to milliseconds (core::seconds_to_ms).
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_LOG_SCAN_SOURCE_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_LOG_SCAN_SOURCE_HPP

#include <memory>
#include <string>
#include <utility>

#include "components/cli/offline/scan_source.hpp"
#include "core/nav/scan_interval.hpp"

namespace pasillo {
namespace cli {

class LogScanSource : public ScanSource {
 public:
  explicit LogScanSource(std::unique_ptr<logs::ScanLogReader> reader)
      : reader_(std::move(reader)) {}
  bool next(SourceScan* out, std::string* error) override {
    if (!reader_->next(&out->scan, error)) return false;
    out->stamp_ms = core::seconds_to_ms(out->scan.stamp_s);
    return true;
  }
  std::string format_name() const override { return logs::log_format_name(reader_->format()); }
  std::size_t skipped() const override { return reader_->skipped_lines(); }
  std::string position(const SourceScan& scan) const override {
    return reader_->path() + ":" + std::to_string(scan.scan.line);
  }
  bool filtered() const override { return false; }

 private:
  std::unique_ptr<logs::ScanLogReader> reader_;
};

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_LOG_SCAN_SOURCE_HPP
