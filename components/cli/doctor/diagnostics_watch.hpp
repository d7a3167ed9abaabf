// What doctor hears on rt/diagnostics during its listen window: the last status of
// each (participant, status name), when each participant's arrays arrived, and the
// offset of each sample's source timestamp from its reception (the sender's clock
// against ours). The one place that reads rt/diagnostics: a DiagnosticsMonitor
// (components/common/diagnostics) can take its place.
#ifndef PASILLO_COMPONENTS_CLI_DOCTOR_DIAGNOSTICS_WATCH_HPP
#define PASILLO_COMPONENTS_CLI_DOCTOR_DIAGNOSTICS_WATCH_HPP

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "components/common/dds/node.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace doctor {

/// The last report of one status of one participant.
struct StatusRecord {
  std::string participant;  ///< GUID prefix of the writer's participant
  std::string name;         ///< "laser: scan rate"
  int level = 0;            ///< DiagnosticStatus_Constants OK/WARN/ERROR/STALE
  std::string message;      ///< its one-line reason
  std::string hardware_id;  ///< device or host
  std::vector<std::pair<std::string, std::string>> values;  ///< its figures
};

/// The arrays one participant sent.
struct DiagnosticsSource {
  std::size_t arrays = 0;         ///< arrays received
  double first_s = 0.0;           ///< [s] first arrival since the window's start
  double last_s = 0.0;            ///< [s] last arrival since the window's start
  std::vector<double> offsets_s;  ///< [s] reception minus source timestamp, per sample
};

/// A reader of rt/diagnostics on `node`, recording from construction.
class DiagnosticsWatch {
 public:
  explicit DiagnosticsWatch(dds::Node& node);
  /// The last report of every (participant, status name), sorted.
  std::vector<StatusRecord> statuses() const;
  /// The arrays of each participant (by GUID prefix).
  std::map<std::string, DiagnosticsSource> sources() const;
  /// [s] since construction.
  double elapsed_s() const;

 private:
  void add(const diagnostic_msgs::msg::DiagnosticArray& array,
           const eprosima::fastdds::dds::SampleInfo& info);

  mutable std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
  std::map<std::pair<std::string, std::string>, StatusRecord> statuses_;
  std::map<std::string, DiagnosticsSource> sources_;
};

}  // namespace doctor
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_DOCTOR_DIAGNOSTICS_WATCH_HPP
