// FilterNode: rt/scan -> core::median_filter -> rt/scan_filtered, with the same
// header, angles, range limits and intensities; counts every rejected scan. Its
// parameters (node "filter") are served on rt/param_request, applied between two scans.
#ifndef PASILLO_COMPONENTS_FILTER_FILTER_NODE_HPP
#define PASILLO_COMPONENTS_FILTER_FILTER_NODE_HPP

#include <spdlog/spdlog.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "components/common/dds/node.hpp"
#include "components/common/diagnostics/scan_consumer_diagnostics.hpp"
#include "components/common/params/param_server.hpp"
#include "core/filter/median_filter.hpp"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"

namespace pasillo {
namespace filter {

/// What the node has done since it started [scans].
struct FilterCounters {
  uint64_t received;      ///< scans taken from rt/scan
  uint64_t published;     ///< scans written to rt/scan_filtered
  uint64_t invalid;       ///< scans rejected (bad shape or a filter error)
  uint64_t write_failed;  ///< filtered scans Fast DDS refused to write
  uint64_t lost;          ///< samples lost on rt/scan before reaching the reader
};

/// The filter process' node: one reader, one writer, one median filter.
class FilterNode {
 public:
  /// Creates the participant and the topics; throws dds::DdsError. config must be valid;
  /// config_file is what `pasillo param set --save` rewrites ("" = none).
  FilterNode(const core::MedianFilterConfig& config, const dds::NodeOptions& options,
             std::shared_ptr<spdlog::logger> logger, const std::string& config_file = "",
             const diagnostics::ScanConsumerDiagnosticsConfig& diagnostics = {});
  /// Deletes the DDS entities (readers first), then logs the counters.
  ~FilterNode();
  FilterNode(const FilterNode&) = delete;
  FilterNode& operator=(const FilterNode&) = delete;

  /// Counters so far.
  FilterCounters counters() const;

 private:
  void on_scan(const sensor_msgs::msg::LaserScan& msg);
  void reject(const char* reason, const sensor_msgs::msg::LaserScan& msg);

  core::MedianFilterConfig config_;
  std::shared_ptr<spdlog::logger> log_;
  std::mutex mutex_;
  std::vector<float> ranges_;
  sensor_msgs::msg::LaserScan out_;
  std::atomic<uint64_t> received_{0};
  std::atomic<uint64_t> published_{0};
  std::atomic<uint64_t> invalid_{0};
  std::atomic<uint64_t> write_failed_{0};
  std::unique_ptr<dds::Node> node_;
  dds::Writer<sensor_msgs::msg::LaserScanPubSubType>* writer_ = nullptr;
  dds::Reader<sensor_msgs::msg::LaserScanPubSubType>* reader_ = nullptr;
  std::unique_ptr<params::ParamServer> params_;  // after node_: deleted once node_ is gone
  std::unique_ptr<diagnostics::ScanConsumerDiagnostics> diagnostics_;  // rt/diagnostics
};

}  // namespace filter
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_FILTER_FILTER_NODE_HPP
