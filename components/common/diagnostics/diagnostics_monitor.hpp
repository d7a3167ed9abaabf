// DiagnosticsMonitor: subscribes rt/diagnostics on a component's dds::Node and
// keeps a DiagnosticsTable on the steady clock (a node silent for the timeout
// reads STALE). Used by the viewer's status panel; `pasillo doctor` keeps its own watch
// (components/cli/doctor/diagnostics_watch), by participant and with clock offsets.
#ifndef PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_MONITOR_HPP
#define PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_MONITOR_HPP

#include <vector>

#include "components/common/dds/node.hpp"
#include "components/common/diagnostics/diagnostics_table.hpp"

namespace pasillo {
namespace diagnostics {

/// The latest rt/diagnostics of every node.
class DiagnosticsMonitor {
 public:
  /// Makes the rt/diagnostics reader on `node` (throws dds::DdsError); its callback uses this
  /// monitor, so delete the node (its readers) first. stale_after_s [s]
  /// (3 s: three missed 1 Hz arrays, as the ROS aggregator's default timeout is 5 s).
  explicit DiagnosticsMonitor(dds::Node& node, double stale_after_s = 3.0);
  /// Every node's statuses now (level, message, values, age).
  std::vector<NodeSnapshot> snapshot() const;
  /// Arrays received so far.
  uint64_t received() const { return table_.arrays(); }
  /// Monotonic seconds used for the ages [s].
  static double now_s();

 private:
  DiagnosticsTable table_;
};

}  // namespace diagnostics
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_MONITOR_HPP
