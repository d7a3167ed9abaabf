// DiagnosticsUpdater (ROS diagnostic_updater's Updater, without the middleware):
// a node's named tasks, each filling one DiagnosticStatus "<node>: <what>";
// update() runs them all and says when the array is due: once per period, and
// at once when any status' level changed since the last publication. Time is
// passed in, so tests need no sleeps.
#ifndef PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_UPDATER_HPP
#define PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_UPDATER_HPP

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "components/common/diagnostics/status_builder.hpp"
#include "diagnostic_msgs/msg/DiagnosticArray.h"

namespace pasillo {
namespace diagnostics {

/// The tasks of one node and the publication rule.
class DiagnosticsUpdater {
 public:
  /// Fills one status; runs on the updater's thread.
  using Task = std::function<void(StatusBuilder&)>;

  /// node_name: the prefix of every status name; hardware_id: every status' device or
  /// host; period_s: the regular publication period [s].
  DiagnosticsUpdater(std::string node_name, std::string hardware_id, double period_s = 1.0);

  /// Adds a task; its status is named "<node>: <what>".
  void add(const std::string& what, Task task);
  /// Changes the hardware id of every status (the laser's serial, once known); any thread.
  void set_hardware_id(const std::string& hardware_id);
  /// Runs every task at now_s [s] into *array's statuses; true when it is due for
  /// publication (the first call, a period since the last one, or a level change).
  bool update(double now_s, diagnostic_msgs::msg::DiagnosticArray* array);

  /// The node name (status name prefix).
  const std::string& node_name() const { return node_name_; }
  /// Number of tasks.
  std::size_t size() const { return tasks_.size(); }

 private:
  struct Entry {
    std::string name;
    Task task;
    uint8_t published_level = 0xFF;  // none yet
  };
  std::string node_name_;
  mutable std::mutex mutex_;
  std::string hardware_id_;
  double period_s_;
  bool published_once_ = false;
  double last_publish_s_ = 0.0;
  std::vector<Entry> tasks_;
};

}  // namespace diagnostics
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_UPDATER_HPP
