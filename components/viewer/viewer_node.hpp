// ViewerNode: the viewer's DDS side. Readers hand every sample to LatestSamples
// (the same handlers the recording player calls) with its steady-clock receive
// time; writers send the keys' rt/nav_select and rt/laser_cmd samples; a ParamClient
// asks the navigators' parameter servers, and rt/param_events are kept for the loop.
#ifndef PASILLO_COMPONENTS_VIEWER_VIEWER_NODE_HPP
#define PASILLO_COMPONENTS_VIEWER_VIEWER_NODE_HPP

#include <spdlog/spdlog.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "components/common/dds/node.hpp"
#include "components/common/diagnostics/diagnostics_monitor.hpp"
#include "components/common/diagnostics/diagnostics_publisher.hpp"
#include "components/common/params/param_client.hpp"
#include "components/viewer/latest_samples.hpp"
#include "components/viewer/view_model.hpp"
#include "pasillo/msg/FirmwareTelemetryPubSubTypes.h"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/LaserStatePubSubTypes.h"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/NavigatorSelectPubSubTypes.h"
#include "pasillo/msg/ParamEventPubSubTypes.h"
#include "pasillo/msg/SimStatePubSubTypes.h"
#include "pasillo/msg/SimWorldPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"

namespace pasillo {
namespace viewer {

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
  /// The client of the navigators' parameters; null when the participant may not ask
  /// (permissions issued before rt/param_request existed).
  params::ParamClient* param_client() { return param_client_.get(); }
  /// The rt/param_events samples received since the last call.
  std::vector<pasillo::msg::ParamEvent> take_param_events();

 private:
  // A reader of Topic whose samples go to samples_.*handler; wakes: wait_for_data returns.
  template <class Topic>
  void follow(void (LatestSamples::*handler)(const typename Topic::Type&, SampleTime), bool wakes);

  std::shared_ptr<spdlog::logger> log_;
  mutable std::mutex mutex_;
  std::condition_variable data_cv_;
  bool fresh_ = false;
  LatestSamples samples_;  // the handlers every DDS callback calls, under mutex_
  std::unique_ptr<diagnostics::DiagnosticsMonitor> monitor_;  // rt/diagnostics (node_ goes first)
  std::unique_ptr<dds::Node> node_;
  dds::Writer<pasillo::msg::NavigatorSelectPubSubType>* select_writer_ = nullptr;
  dds::Writer<pasillo::msg::LaserCommandPubSubType>* laser_writer_ = nullptr;
  std::unique_ptr<diagnostics::DiagnosticsPublisher> diagnostics_;  // "viewer: topics"
  std::unique_ptr<params::ParamClient> param_client_;
  std::vector<pasillo::msg::ParamEvent> param_events_;  // under mutex_
  void start_params();
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_VIEWER_NODE_HPP
