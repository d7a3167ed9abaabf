// DiagnosticsTable (see diagnostics_table.hpp).
#include "components/common/diagnostics/diagnostics_table.hpp"

#include <cstdio>

namespace pasillo {
namespace diagnostics {

std::string node_of(const std::string& status_name) {
  const std::size_t colon = status_name.find(": ");
  return colon == std::string::npos ? status_name : status_name.substr(0, colon);
}

void DiagnosticsTable::add(const diagnostic_msgs::msg::DiagnosticArray& array, double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++arrays_;
  for (const auto& s : array.status()) latest_[s.name()] = Kept{s, now_s};
}

uint64_t DiagnosticsTable::arrays() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return arrays_;
}

std::vector<NodeSnapshot> DiagnosticsTable::snapshot(double now_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<NodeSnapshot> nodes;
  for (const auto& entry : latest_) {
    const Kept& k = entry.second;
    StatusSnapshot s;
    s.name = k.status.name();
    s.reported = k.status.level() <= static_cast<uint8_t>(Level::kStale)
                     ? static_cast<Level>(k.status.level())
                     : Level::kError;
    s.age_s = now_s - k.arrived_s;
    s.level = s.age_s > stale_after_s_ ? Level::kStale : s.reported;
    s.message = k.status.message();
    if (s.level == Level::kStale && s.reported != Level::kStale) {
      char text[64];
      std::snprintf(text, sizeof text, "no update for %.1f s", s.age_s);
      s.message = std::string(text) + (s.message.empty() ? "" : " (last: " + s.message + ")");
    }
    s.hardware_id = k.status.hardware_id();
    for (const auto& kv : k.status.values()) s.values.emplace_back(kv.key(), kv.value());
    const std::string node = node_of(s.name);
    if (nodes.empty() || nodes.back().node != node) {
      // latest_ is sorted by name, so a node's statuses are together.
      nodes.push_back(NodeSnapshot{node, Level::kOk, s.age_s, {}});
    }
    NodeSnapshot& n = nodes.back();
    n.level = worst(n.level, s.level);
    if (s.age_s < n.age_s) n.age_s = s.age_s;
    n.statuses.push_back(std::move(s));
  }
  return nodes;
}

}  // namespace diagnostics
}  // namespace pasillo
