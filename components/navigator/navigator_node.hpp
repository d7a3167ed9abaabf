// NavigatorNode: rt/scan_filtered -> core::ScanPipeline's navigator stage (the
// filter stage is pasillo-filter's) -> rt/yaw_cmd (EXCLUSIVE
// ownership, strength from the selection rules) and rt/nav_telemetry; obeys
// rt/nav_select at run time (method, role, strength) without a restart, and its
// parameters on rt/param_request (applied between two scans, same writer and strength).
#ifndef PASILLO_COMPONENTS_NAVIGATOR_NAVIGATOR_NODE_HPP
#define PASILLO_COMPONENTS_NAVIGATOR_NAVIGATOR_NODE_HPP

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/node.hpp"
#include "components/common/diagnostics/scan_consumer_diagnostics.hpp"
#include "components/common/params/param_server.hpp"
#include "components/navigator/command_hold.hpp"
#include "components/navigator/selection.hpp"
#include "core/nav/scan_pipeline.hpp"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/NavigatorSelectPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"

namespace pasillo {
namespace navigator {

/// Who this navigator is.
struct NavigatorIdentity {
  std::string id = "nav";          ///< written as YawCommand.source; target of rt/nav_select
  int32_t standby_strength = 10;   ///< ownership strength while not selected [-]
  int32_t active_strength = 1000;  ///< ownership strength once selected [-]
  uint32_t grid_every = 0;         ///< attach a potential grid every N scans, 0 = never [scans]
  HoldConfig hold;                 ///< copies of the last command for a lossy link
  std::string config_file;         ///< its YAML file (`pasillo param set --save`), "" = none
  diagnostics::ScanConsumerDiagnosticsConfig diagnostics;  ///< rt/diagnostics thresholds
};

/// Counters since start [samples].
struct NavigatorCounters {
  uint64_t scans;       ///< scans taken from rt/scan_filtered
  uint64_t commands;    ///< yaw commands written
  uint64_t invalid;     ///< scans rejected (bad shape or a core error)
  uint64_t selections;  ///< selections that changed the role
  uint64_t held;        ///< copies of the last command written by the hold
};

/// The navigator process' node.
class NavigatorNode {
 public:
  /// Creates the participant, readers and writers; throws dds::DdsError. config must be valid.
  NavigatorNode(const core::NavigatorConfig& config, const NavigatorIdentity& identity,
                const dds::NodeOptions& options, std::shared_ptr<spdlog::logger> logger);
  /// Deletes the DDS entities (a graceful stop hands rt/yaw_cmd over at once).
  ~NavigatorNode();
  NavigatorNode(const NavigatorNode&) = delete;
  NavigatorNode& operator=(const NavigatorNode&) = delete;

  NavigatorCounters counters() const;
  /// The current role (method, writes, strength).
  Role role() const;

 private:
  void on_scan(const sensor_msgs::msg::LaserScan& msg);
  void on_select(const pasillo::msg::NavigatorSelect& msg);
  void apply_strength(int32_t strength);
  void set_strength(int32_t strength);
  void worker_loop();
  std::chrono::microseconds hold_step();  // one copy if due; the wait until the next
  void replace_yaw_writer(int32_t strength);
  void start_param_server();
  void apply_config(const core::NavigatorConfig& next);

  core::NavigatorConfig config_;
  NavigatorIdentity identity_;
  std::shared_ptr<spdlog::logger> log_;
  mutable std::mutex mutex_;
  SelectionPolicy policy_;
  std::unique_ptr<core::NavigatorWorkspace> workspace_;
  std::unique_ptr<core::ScanPipeline> pipeline_;
  std::unique_ptr<core::NavResult> result_;
  std::vector<float> grid_;
  // Sent messages, filled in place on every scan: no allocation per sample.
  pasillo::msg::YawCommand yaw_msg_;
  pasillo::msg::NavTelemetry telemetry_msg_;
  uint32_t sequence_ = 0;
  std::atomic<uint64_t> scans_{0};
  std::atomic<uint64_t> commands_{0};
  std::atomic<uint64_t> invalid_{0};
  std::atomic<uint64_t> selections_{0};
  std::atomic<uint64_t> held_{0};
  CommandHold hold_;
  std::mutex stop_mutex_;
  std::condition_variable stop_cv_;
  bool stopping_ = false;
  std::optional<int32_t> pending_strength_;  // secure: a strength for worker_loop to apply
  std::thread worker_thread_;
  std::unique_ptr<dds::Node> node_;
  dds::Writer<pasillo::msg::YawCommandPubSubType>* yaw_writer_ = nullptr;
  dds::Writer<pasillo::msg::NavTelemetryPubSubType>* telemetry_writer_ = nullptr;
  dds::Reader<sensor_msgs::msg::LaserScanPubSubType>* scan_reader_ = nullptr;
  dds::Reader<pasillo::msg::NavigatorSelectPubSubType>* select_reader_ = nullptr;
  std::unique_ptr<params::ParamServer> params_;  // after node_: deleted once node_ is gone
  std::atomic<uint8_t> situation_{static_cast<uint8_t>(core::Situation::kNoValidData)};
  std::unique_ptr<diagnostics::ScanConsumerDiagnostics> diagnostics_;  // rt/diagnostics
  void add_diagnostics(const dds::NodeOptions& options);
};

}  // namespace navigator
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_NAVIGATOR_NAVIGATOR_NODE_HPP
