// DiagnosticsMonitor (see diagnostics_monitor.hpp).
#include "components/common/diagnostics/diagnostics_monitor.hpp"

#include <chrono>

#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace diagnostics {

DiagnosticsMonitor::DiagnosticsMonitor(dds::Node& node, double stale_after_s)
    : table_(stale_after_s) {
  node.make_reader<dds::DiagnosticsTopic>(
      [this](const diagnostic_msgs::msg::DiagnosticArray& array,
             const eprosima::fastdds::dds::SampleInfo&) { table_.add(array, now_s()); });
}

std::vector<NodeSnapshot> DiagnosticsMonitor::snapshot() const {
  return table_.snapshot(now_s());
}

double DiagnosticsMonitor::now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace diagnostics
}  // namespace pasillo
