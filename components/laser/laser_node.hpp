// LaserNode: the URG-04LX driver process' node. A driver thread drives a
// ScipSession through INIT, START and STOP, publishes rt/scan and
// rt/laser_state (and the mount once on rt/tf_static), obeys rt/laser_cmd, and reconnects with
// back-off after a device loss or repeated bad frames. The state it reports (uninitialised ->
// stopped -> sending) is core::scip::Session's: the node keeps no state
// machine of its own; without a session (device closed) it is uninitialised.
#ifndef PASILLO_COMPONENTS_LASER_LASER_NODE_HPP
#define PASILLO_COMPONENTS_LASER_LASER_NODE_HPP

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "components/common/config/config.hpp"
#include "components/common/dds/node.hpp"
#include "components/common/diagnostics/diagnostics_params.hpp"
#include "components/common/params/param_server.hpp"
#include "components/laser/laser_diagnostics.hpp"
#include "components/laser/scip_session.hpp"
#include "components/laser/serial_link.hpp"
#include "core/link/messages.hpp"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/LaserStatePubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tf2_msgs/msg/TFMessagePubSubTypes.h"

namespace pasillo {
namespace laser {

/// Driver settings beyond the SCIP session's.
struct LaserOptions {
  std::string device;                               ///< serial device (or the emulator's pty link)
  std::string frame_id = "laser";                   ///< LaserScan.header.frame_id
  std::string parent_frame_id = "base_link";        ///< rt/tf_static: the mount's parent frame
  config::LaserMount mount;                         ///< rt/tf_static: parent -> frame_id
  double backoff_min_s = 0.2;                       ///< first reconnect delay [s]
  double backoff_max_s = 5.0;                       ///< longest reconnect delay [s]
  diagnostics::LaserDiagnosticsConfig diagnostics;  ///< rt/diagnostics thresholds
};

/// What the driver has done [counts].
struct LaserCounters {
  uint64_t published;      ///< scans written to rt/scan
  uint64_t rejected;       ///< frames the parser rejected
  uint64_t reconnects;     ///< reconnections after an error
  uint64_t open_failures;  ///< failed opens of the device (retried with back-off)
};

class LaserNode {
 public:
  /// Creates the DDS entities and starts the driver thread; throws dds::DdsError.
  LaserNode(const LaserOptions& options, const core::scip::SessionConfig& session,
            const dds::NodeOptions& node_options, std::shared_ptr<spdlog::logger> logger);
  /// Stops the driver thread (QT to the sensor when streaming), then the DDS entities.
  ~LaserNode();
  LaserNode(const LaserNode&) = delete;
  LaserNode& operator=(const LaserNode&) = delete;

  /// The session's state as last reported on rt/laser_state.
  core::link::LaserStateCode state() const { return state_.load(); }
  LaserCounters counters() const;

 private:
  void run();
  void start_param_server();
  bool initialise(std::string* error);
  core::link::LaserStateCode session_state() const;
  void drop_session();
  void report(const std::string& error);
  void publish_state(const std::string& error);
  void publish_mount();
  void publish_scan(const ScanSample& sample);
  void on_command(const pasillo::msg::LaserCommand& msg);
  bool wait_or_stop(double seconds);

  LaserOptions options_;
  core::scip::SessionConfig session_config_;  // autostart: init and start at launch
  std::shared_ptr<spdlog::logger> log_;
  std::atomic<core::link::LaserStateCode> state_{core::link::LaserStateCode::kUninitialised};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<uint8_t> commands_;
  SerialLink link_;
  std::unique_ptr<ScipSession> session_;
  sensor_msgs::msg::LaserScan scan_msg_;
  uint64_t rejected_base_ = 0;
  std::atomic<uint64_t> published_{0};
  std::atomic<uint64_t> rejected_{0};
  std::atomic<uint64_t> reconnects_{0};
  std::atomic<uint64_t> open_failures_{0};
  std::string open_error_said_;  // the open failure already told on stderr ("" after an open)
  std::string last_error_;       // error of the current state
  std::chrono::steady_clock::time_point last_state_{};  // last rt/laser_state sample
  std::unique_ptr<dds::Node> node_;
  dds::Writer<sensor_msgs::msg::LaserScanPubSubType>* scan_writer_ = nullptr;
  dds::Writer<pasillo::msg::LaserStatePubSubType>* state_writer_ = nullptr;
  dds::Writer<tf2_msgs::msg::TFMessagePubSubType>* tf_static_writer_ = nullptr;
  dds::Reader<pasillo::msg::LaserCommandPubSubType>* command_reader_ = nullptr;
  std::unique_ptr<LaserDiagnostics> diagnostics_;  // rt/diagnostics (before node_ goes)
  std::thread thread_;
  std::unique_ptr<params::ParamServer> params_;  // deleted after node_ (its reader calls it)
};

}  // namespace laser
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_LASER_LASER_NODE_HPP
