// ViewerNode: the viewer's DDS side. Readers keep the latest sample of every
// topic the viewer shows (telemetry per navigator, the simulated trajectory);
// writers send the keys' rt/nav_select and rt/laser_cmd samples.
#ifndef PASILLO_COMPONENTS_VIEWER_VIEWER_NODE_HPP
#define PASILLO_COMPONENTS_VIEWER_VIEWER_NODE_HPP

#include <spdlog/spdlog.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "components/common/dds/node.hpp"
#include "components/viewer/view_model.hpp"
#include "pasillo/msg/FirmwareTelemetryPubSubTypes.h"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/LaserStatePubSubTypes.h"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/NavigatorSelectPubSubTypes.h"
#include "pasillo/msg/SimStatePubSubTypes.h"
#include "pasillo/msg/SimWorldPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"

namespace pasillo {
namespace viewer {

/// Samples received since start, per topic [samples].
struct ViewerCounters {
  uint64_t scans = 0;
  uint64_t telemetry = 0;
  uint64_t yaw = 0;
  uint64_t laser_state = 0;
  uint64_t firmware = 0;
  uint64_t link = 0;
  uint64_t sim_state = 0;
  uint64_t sim_world = 0;
};

/// The viewer process' node.
class ViewerNode {
 public:
  /// Creates the participant, readers and writers; throws dds::DdsError.
  ViewerNode(const dds::NodeOptions& options, std::shared_ptr<spdlog::logger> logger);
  ~ViewerNode();
  ViewerNode(const ViewerNode&) = delete;
  ViewerNode& operator=(const ViewerNode&) = delete;

  /// Waits up to timeout for a scan or telemetry sample newer than the last update();
  /// true when one is there.
  bool wait_for_data(std::chrono::milliseconds timeout);
  /// Copies the latest samples into *model (telemetry of the yaw owner, else the latest);
  /// keeps model's field, stats and notice.
  void update(ViewModel* model);
  /// Counters since start.
  ViewerCounters counters() const;

  /// Every navigator switches to method (a broadcast on rt/nav_select).
  void send_method(uint8_t method);
  /// Navigator id becomes the active writer of rt/yaw_cmd.
  void send_navigator(const std::string& id);
  /// A LaserCommand_Constants::* command on rt/laser_cmd.
  void send_laser(uint8_t command);

 private:
  std::shared_ptr<spdlog::logger> log_;
  mutable std::mutex mutex_;
  std::condition_variable data_cv_;
  bool fresh_ = false;
  ViewerCounters counters_;
  std::optional<sensor_msgs::msg::LaserScan> scan_;
  std::map<std::string, pasillo::msg::NavTelemetry> telemetry_;  // per navigator id
  std::string last_telemetry_source_;
  std::optional<pasillo::msg::YawCommand> yaw_;
  std::optional<pasillo::msg::LaserState> laser_;
  std::optional<pasillo::msg::FirmwareTelemetry> firmware_;
  std::optional<pasillo::msg::LinkStatus> link_;
  std::optional<pasillo::msg::SimState> sim_;
  std::optional<pasillo::msg::SimWorld> world_;
  std::vector<WorldPoint> trajectory_;
  // Receive times of the periodic topics (telemetry per navigator id).
  std::chrono::steady_clock::time_point scan_at_{};
  std::map<std::string, std::chrono::steady_clock::time_point> telemetry_at_;
  std::chrono::steady_clock::time_point yaw_at_{};
  std::chrono::steady_clock::time_point firmware_at_{};
  std::chrono::steady_clock::time_point link_at_{};
  std::chrono::steady_clock::time_point sim_at_{};
  std::unique_ptr<dds::Node> node_;
  dds::Writer<pasillo::msg::NavigatorSelectPubSubType>* select_writer_ = nullptr;
  dds::Writer<pasillo::msg::LaserCommandPubSubType>* laser_writer_ = nullptr;
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_VIEWER_NODE_HPP
