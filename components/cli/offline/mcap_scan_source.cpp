// McapScanSource: LaserScans of a recording as log scans (see mcap_scan_source.hpp).
#include "components/cli/offline/mcap_scan_source.hpp"

#include "components/common/dds/conversions.hpp"
#include "components/common/dds/recorded_message.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace cli {

bool McapScanSource::open(const std::string& path, const std::string& topic, std::string* error) {
  topic_ = dds::recorded_topic_name(topic);
  if (!recording_.open(path)) {
    *error = recording_.error();
    return false;
  }
  messages_ = &recording_.messages(topic_);
  if (messages_->empty()) {
    *error =
        path + ": no " + topic_ + " messages (recorded topics: " + recording_.topic_list() + ")";
    return false;
  }
  const std::string schema = recording_.schema_name(topic_);
  if (schema != dds::ScanTopic::type_name) {
    *error =
        path + ": " + topic_ + " has schema '" + schema + "', not " + dds::ScanTopic::type_name;
    return false;
  }
  return true;
}

std::string McapScanSource::position(const SourceScan& scan) const {
  return recording_.path() + ": " + topic_ + " message " + std::to_string(scan.scan.line);
}

bool McapScanSource::next(SourceScan* out, std::string* error) {
  error->clear();
  if (index_ >= messages_->size()) return false;
  out->scan.line = ++index_;  // 1-based, in log-time order
  sensor_msgs::msg::LaserScan msg;
  if (!dds::decode_recorded<dds::ScanTopic::PubSubType>((*messages_)[index_ - 1], &msg)) {
    *error = position(*out) + ": cannot decode the CDR bytes as a LaserScan";
    return false;
  }
  core::ScanView view{};
  const dds::ScanCheck check = dds::to_scan_view(msg, &view);
  if (check != dds::ScanCheck::kOk) {
    *error = position(*out) + ": not a usable scan: " + dds::scan_check_name(check);
    return false;
  }
  logs::LoggedScan& scan = out->scan;
  scan.stamp_s = dds::to_seconds(msg.header().stamp());
  scan.angle_min_rad = view.angle_min_rad;
  scan.angle_increment_rad = view.angle_increment_rad;
  scan.range_min_m = view.range_min_m;
  scan.range_max_m = view.range_max_m;
  scan.range_m.assign(view.range_m, view.range_m + view.count);
  out->stamp_ms = dds::to_stamp_ms(msg.header().stamp());
  return true;
}

}  // namespace cli
}  // namespace pasillo
