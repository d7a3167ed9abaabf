// offered_qos_profiles YAML <-> Fast DDS QoS (see qos_yaml.hpp).
#include "components/cli/record/qos_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <sstream>

namespace pasillo {
namespace cli {

namespace fdds = eprosima::fastdds::dds;

namespace {

RmwDuration rmw_duration(const eprosima::fastrtps::Duration_t& d) {
  RmwDuration out;  // infinite
  if (d == eprosima::fastrtps::c_TimeInfinite) return out;
  out.sec = d.seconds;
  out.nsec = d.nanosec;
  return out;
}

eprosima::fastrtps::Duration_t dds_duration(const RmwDuration& d) {
  if (d.sec >= 2147483647) return eprosima::fastrtps::c_TimeInfinite;
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(d.sec), static_cast<uint32_t>(d.nsec));
}

void put_duration(std::ostringstream& out, const char* key, const RmwDuration& d) {
  out << "  " << key << ":\n    sec: " << d.sec << "\n    nsec: " << d.nsec << "\n";
}

RmwDuration read_duration(const YAML::Node& node) {
  RmwDuration d;
  if (node && node.IsMap()) {
    d.sec = node["sec"].as<int64_t>(d.sec);
    d.nsec = node["nsec"].as<uint64_t>(d.nsec);
  }
  return d;
}

}  // namespace

OfferedQos offered_qos(const fdds::WriterQos& qos) {
  OfferedQos out;
  out.reliability =
      qos.m_reliability.kind == fdds::BEST_EFFORT_RELIABILITY_QOS ? kBestEffort : kReliable;
  out.durability =
      qos.m_durability.kind == fdds::VOLATILE_DURABILITY_QOS ? kVolatile : kTransientLocal;
  out.deadline = rmw_duration(qos.m_deadline.period);
  out.lifespan = rmw_duration(qos.m_lifespan.duration);
  switch (qos.m_liveliness.kind) {
    case fdds::AUTOMATIC_LIVELINESS_QOS: out.liveliness = kLivelinessAutomatic; break;
    case fdds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS:
      out.liveliness = kLivelinessManualByNode;
      break;
    case fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS: out.liveliness = kLivelinessByTopic; break;
  }
  out.liveliness_lease_duration = rmw_duration(qos.m_liveliness.lease_duration);
  return out;
}

std::string offered_qos_yaml(const std::vector<OfferedQos>& writers) {
  std::ostringstream out;
  for (const OfferedQos& q : writers) {
    out << "- history: " << q.history << "\n  depth: " << q.depth
        << "\n  reliability: " << q.reliability << "\n  durability: " << q.durability << "\n";
    put_duration(out, "deadline", q.deadline);
    put_duration(out, "lifespan", q.lifespan);
    out << "  liveliness: " << q.liveliness << "\n";
    put_duration(out, "liveliness_lease_duration", q.liveliness_lease_duration);
    out << "  avoid_ros_namespace_conventions: false\n";
  }
  return out.str();
}

std::vector<OfferedQos> parse_offered_qos_yaml(const std::string& yaml) {
  std::vector<OfferedQos> out;
  try {
    const YAML::Node root = YAML::Load(yaml);
    if (!root.IsSequence()) return out;
    for (const YAML::Node& node : root) {
      OfferedQos q;
      q.history = node["history"].as<int>(q.history);
      q.depth = node["depth"].as<int>(q.depth);
      q.reliability = node["reliability"].as<int>(q.reliability);
      q.durability = node["durability"].as<int>(q.durability);
      q.deadline = read_duration(node["deadline"]);
      q.lifespan = read_duration(node["lifespan"]);
      q.liveliness = node["liveliness"].as<int>(q.liveliness);
      q.liveliness_lease_duration = read_duration(node["liveliness_lease_duration"]);
      out.push_back(q);
    }
  } catch (const YAML::Exception&) {
    out.clear();
  }
  return out;
}

fdds::DataWriterQos writer_qos(const OfferedQos& offered, int depth) {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = offered.reliability == kBestEffort ? fdds::BEST_EFFORT_RELIABILITY_QOS
                                                              : fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = offered.durability == kTransientLocal
                              ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                              : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind =
      offered.history == kHistoryKeepAll ? fdds::KEEP_ALL_HISTORY_QOS : fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth =
      offered.history == kHistoryKeepLast && offered.depth > 0 ? offered.depth : depth;
  qos.deadline().period = dds_duration(offered.deadline);
  qos.lifespan().duration = dds_duration(offered.lifespan);
  // Automatic whatever was offered: a player never asserts liveliness by hand.
  qos.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = dds_duration(offered.liveliness_lease_duration);
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

}  // namespace cli
}  // namespace pasillo
