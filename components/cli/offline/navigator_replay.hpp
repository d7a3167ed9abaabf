// NavigatorReplay: what pasillo-navigator does with one rt/scan_filtered sample
// (NavigatorNode::on_scan) without DDS: the same conversions (dds::to_scan_view,
// dds::to_stamp_ms, dds::to_yaw_command) around the same core::ScanPipeline
// navigator stage, built as the node builds it; and its reaction to rt/nav_select
// (navigator::SelectionPolicy). Given the scans the recorded navigator consumed,
// its set-points are the recorded ones bit for bit.
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_NAVIGATOR_REPLAY_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_NAVIGATOR_REPLAY_HPP

#include <cstdint>
#include <memory>
#include <string>

#include "components/navigator/selection.hpp"
#include "core/nav/scan_pipeline.hpp"
#include "pasillo/msg/NavigatorSelect.h"
#include "pasillo/msg/YawCommand.h"
#include "sensor_msgs/msg/LaserScan.h"

namespace pasillo {
namespace cli {

class NavigatorReplay {
 public:
  /// config must be valid; id is the navigator id written as YawCommand.source.
  NavigatorReplay(const core::NavigatorConfig& config, const std::string& id);
  /// One scan as the navigator process takes it: true with *out (the command it
  /// writes, or would write when telemetry-only), false when it rejects the scan.
  bool step(const sensor_msgs::msg::LaserScan& msg, pasillo::msg::YawCommand* out);
  /// One rt/nav_select sample: a method change for this navigator switches the
  /// method as the process does. True when the role changed.
  bool select(const pasillo::msg::NavigatorSelect& msg);
  /// A restarted process: a fresh pipeline and sequence (the method of the config).
  void restart();
  const core::NavigatorConfig& config() const { return config_; }

 private:
  core::NavigatorConfig config_;
  std::string id_;
  std::unique_ptr<core::NavigatorWorkspace> workspace_;
  std::unique_ptr<core::ScanPipeline> pipeline_;
  std::unique_ptr<navigator::SelectionPolicy> policy_;
  core::NavResult result_{};
  uint32_t sequence_ = 0;
};

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_NAVIGATOR_REPLAY_HPP
