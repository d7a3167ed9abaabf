// DiagnosticsPublisher: what a component adds to publish rt/diagnostics (ROS 2
// diagnostic_msgs/DiagnosticArray): its tasks, on a DiagnosticsUpdater run by
// the publisher's own thread every check period (10 Hz), the array written once
// per second and at once on a level change. Owned by the component's node,
// made after its dds::Node and stopped before anything its tasks read.
#ifndef PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_PUBLISHER_HPP
#define PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_PUBLISHER_HPP

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "components/common/dds/node.hpp"
#include "components/common/diagnostics/updater.hpp"
#include "diagnostic_msgs/msg/DiagnosticArrayPubSubTypes.h"

namespace pasillo {
namespace diagnostics {

/// Publication periods.
struct PublisherOptions {
  double period_s = 1.0;  ///< regular publication [s]
  double check_s = 0.1;   ///< tasks run this often; a level change is published at once [s]
};

/// A node's rt/diagnostics writer and its thread.
class DiagnosticsPublisher {
 public:
  /// Makes the rt/diagnostics writer on `node` (throws dds::DdsError); start() after add().
  DiagnosticsPublisher(dds::Node& node, const std::string& node_name,
                       const std::string& hardware_id,
                       const PublisherOptions& options = PublisherOptions());
  /// Stops the thread.
  ~DiagnosticsPublisher();
  DiagnosticsPublisher(const DiagnosticsPublisher&) = delete;
  DiagnosticsPublisher& operator=(const DiagnosticsPublisher&) = delete;

  /// Adds a task (before start()); status "<node_name>: <what>".
  void add(const std::string& what, DiagnosticsUpdater::Task task);
  /// Changes the statuses' hardware id; any thread.
  void set_hardware_id(const std::string& id) { updater_.set_hardware_id(id); }
  /// Starts the thread.
  void start();
  /// Stops the thread (idempotent); call before the tasks' data goes away.
  void stop();
  /// Arrays written so far.
  uint64_t published() const { return published_.load(); }

 private:
  void run();

  PublisherOptions options_;
  DiagnosticsUpdater updater_;
  dds::Writer<diagnostic_msgs::msg::DiagnosticArrayPubSubType>* writer_ = nullptr;
  diagnostic_msgs::msg::DiagnosticArray array_;
  std::atomic<uint64_t> published_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

/// The diagnostics node name of a component: its security identity as the Node resolves
/// it (options.identity, else $PASILLO_IDENTITY, else the name without "pasillo-").
std::string node_name_of(const dds::NodeOptions& options);
/// This host's name (the hardware id of components with no device of their own).
std::string host_name();

}  // namespace diagnostics
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_PUBLISHER_HPP
