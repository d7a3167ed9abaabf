// A recording's scan topic (/scan or /scan_filtered) as a ScanSource: each
// LaserScan decoded from its CDR bytes, viewed as a core scan by the one
// conversion of the DDS components (dds::to_scan_view), stamped as the navigator
// stamps it (dds::to_stamp_ms of header.stamp).
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_MCAP_SCAN_SOURCE_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_MCAP_SCAN_SOURCE_HPP

#include <string>
#include <vector>

#include "components/cli/offline/recording.hpp"
#include "components/cli/offline/scan_source.hpp"

namespace pasillo {
namespace cli {

class McapScanSource : public ScanSource {
 public:
  /// The scans of `topic` in log-time order. False with *error (one line naming
  /// the file and the topic) when the file is unreadable or has no such topic.
  bool open(const std::string& path, const std::string& topic, std::string* error);
  bool next(SourceScan* out, std::string* error) override;
  std::string format_name() const override { return "mcap " + topic_; }
  std::size_t skipped() const override { return 0; }
  std::string position(const SourceScan& scan) const override;
  bool filtered() const override { return topic_ == "/scan_filtered"; }

 private:
  Recording recording_;
  std::string topic_;
  const std::vector<mcap::RecordedMessage>* messages_ = nullptr;
  std::size_t index_ = 0;
};

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_MCAP_SCAN_SOURCE_HPP
