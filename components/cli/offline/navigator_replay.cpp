// NavigatorReplay: NavigatorNode::on_scan and on_select without DDS (see navigator_replay.hpp).
#include "components/cli/offline/navigator_replay.hpp"

#include "components/common/dds/conversions.hpp"

namespace pasillo {
namespace cli {

NavigatorReplay::NavigatorReplay(const core::NavigatorConfig& config, const std::string& id)
    : config_(config), id_(id), workspace_(std::make_unique<core::NavigatorWorkspace>()) {
  restart();
}

void NavigatorReplay::restart() {
  // As NavigatorNode builds it: the default filter and scan-interval rule, this config.
  pipeline_ = std::make_unique<core::ScanPipeline>(
      core::PipelineConfig{core::MedianFilterConfig(), config_, core::ScanIntervalConfig()},
      workspace_->nd, &workspace_->potential);
  // Strengths do not change a set-point: the node's defaults.
  policy_ = std::make_unique<navigator::SelectionPolicy>(id_, config_.method, 10, 1000);
  sequence_ = 0;
}

bool NavigatorReplay::step(const sensor_msgs::msg::LaserScan& msg, pasillo::msg::YawCommand* out) {
  core::ScanView view{};
  if (dds::to_scan_view(msg, &view) != dds::ScanCheck::kOk) return false;
  const int64_t stamp_ms = dds::to_stamp_ms(msg.header().stamp());
  if (pipeline_->navigate(view, stamp_ms, &result_) != core::Status::kOk) return false;
  dds::to_yaw_command(result_, config_, msg.header().stamp(), id_, sequence_++, out);
  return true;
}

bool NavigatorReplay::select(const pasillo::msg::NavigatorSelect& msg) {
  const navigator::Role before = policy_->role();
  if (!policy_->apply(
          navigator::Selection{msg.target(), msg.method(), msg.active(), msg.strength()})) {
    return false;
  }
  if (policy_->role().method != before.method) {
    pipeline_->navigator().set_method(policy_->role().method);
  }
  return true;
}

}  // namespace cli
}  // namespace pasillo
