// DiagnosticsWatch: the rt/diagnostics reader and what it keeps.
#include "components/cli/doctor/diagnostics_watch.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/Time_t.h>

#include "components/cli/doctor/discovery_graph.hpp"

namespace pasillo {
namespace doctor {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

double seconds_of(const rtps::Time_t& t) {
  return static_cast<double>(t.seconds()) + static_cast<double>(t.nanosec()) * 1e-9;
}

}  // namespace

DiagnosticsWatch::DiagnosticsWatch(dds::Node& node) : start_(std::chrono::steady_clock::now()) {
  node.make_reader<dds::DiagnosticsTopic>(
      [this](const diagnostic_msgs::msg::DiagnosticArray& array,
             const eprosima::fastdds::dds::SampleInfo& info) { add(array, info); });
}

void DiagnosticsWatch::add(const diagnostic_msgs::msg::DiagnosticArray& array,
                           const eprosima::fastdds::dds::SampleInfo& info) {
  rtps::Time_t received = info.reception_timestamp;
  if (received == eprosima::fastrtps::c_TimeZero) rtps::Time_t::now(received);
  const double offset_s = seconds_of(received) - seconds_of(info.source_timestamp);
  const std::string prefix = prefix_text(rtps::iHandle2GUID(info.publication_handle).guidPrefix);
  const double at = elapsed_s();
  std::lock_guard<std::mutex> lock(mutex_);
  DiagnosticsSource& source = sources_[prefix];
  if (source.arrays == 0) source.first_s = at;
  ++source.arrays;
  source.last_s = at;
  source.offsets_s.push_back(offset_s);
  for (const auto& status : array.status()) {
    StatusRecord& record = statuses_[{prefix, status.name()}];
    record.participant = prefix;
    record.name = status.name();
    record.level = status.level();
    record.message = status.message();
    record.hardware_id = status.hardware_id();
    record.values.clear();
    for (const auto& kv : status.values()) record.values.emplace_back(kv.key(), kv.value());
  }
}

std::vector<StatusRecord> DiagnosticsWatch::statuses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<StatusRecord> out;
  for (const auto& entry : statuses_) out.push_back(entry.second);
  return out;
}

std::map<std::string, DiagnosticsSource> DiagnosticsWatch::sources() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sources_;
}

double DiagnosticsWatch::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace doctor
}  // namespace pasillo
