// DiagnosticsTable: the consumer's side of rt/diagnostics without the
// middleware (the ROS aggregator's bookkeeping): the latest status per name with
// its arrival time; a status not refreshed for stale_after_s reads STALE; a
// summary per node (the worst level of its statuses). Time is passed in.
#ifndef PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_TABLE_HPP
#define PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_TABLE_HPP

#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "components/common/diagnostics/status_builder.hpp"
#include "diagnostic_msgs/msg/DiagnosticArray.h"

namespace pasillo {
namespace diagnostics {

/// One status as last received.
struct StatusSnapshot {
  std::string name;         ///< "<node>: <what>"
  Level level;              ///< STALE when older than the timeout, else as reported
  Level reported;           ///< the level the component sent
  std::string message;      ///< its message ("no update for N s" added when stale)
  std::string hardware_id;  ///< its hardware id
  std::vector<std::pair<std::string, std::string>> values;  ///< its key/values
  double age_s;                                             ///< since it arrived [s]
};

/// One node: its statuses and their worst level.
struct NodeSnapshot {
  std::string node;                      ///< the status names' prefix ("laser")
  Level level;                           ///< worst level of its statuses
  double age_s;                          ///< since its newest status arrived [s]
  std::vector<StatusSnapshot> statuses;  ///< by name
};

/// The node of a status name: the text before ": " (the whole name without one).
std::string node_of(const std::string& status_name);

/// Latest statuses and their staleness.
class DiagnosticsTable {
 public:
  /// stale_after_s: a status older than this reads STALE [s].
  explicit DiagnosticsTable(double stale_after_s = 3.0) : stale_after_s_(stale_after_s) {}
  /// Keeps every status of `array`, received at now_s [s]; any thread.
  void add(const diagnostic_msgs::msg::DiagnosticArray& array, double now_s);
  /// Every node, by name, at now_s [s].
  std::vector<NodeSnapshot> snapshot(double now_s) const;
  /// Arrays added so far.
  uint64_t arrays() const;

 private:
  struct Kept {
    diagnostic_msgs::msg::DiagnosticStatus status;
    double arrived_s;
  };
  double stale_after_s_;
  mutable std::mutex mutex_;
  std::map<std::string, Kept> latest_;
  uint64_t arrays_ = 0;
};

}  // namespace diagnostics
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_TABLE_HPP
