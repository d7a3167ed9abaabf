// DiscoveryGraph: discovery callbacks into participant and endpoint records.
#include "components/cli/doctor/discovery_graph.hpp"

#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <algorithm>
#include <sstream>
#include <utility>

namespace pasillo {
namespace doctor {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

double seconds_of(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return std::numeric_limits<double>::infinity();
  return static_cast<double>(d.seconds) + static_cast<double>(d.nanosec) * 1e-9;
}

std::string guid_text(const rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

// The QoS that matching depends on, from either side's discovery data.
template <class Qos>
EndpointQos qos_of(const Qos& q) {
  EndpointQos out;
  out.reliable = q.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS;
  out.durability = static_cast<int>(q.m_durability.kind);
  out.exclusive = q.m_ownership.kind == fdds::EXCLUSIVE_OWNERSHIP_QOS;
  out.deadline_s = seconds_of(q.m_deadline.period);
  out.liveliness = static_cast<int>(q.m_liveliness.kind);
  out.lease_s = seconds_of(q.m_liveliness.lease_duration);
  out.destination_order = static_cast<int>(q.m_destinationOrder.kind);
  out.partitions = q.m_partition.names();
  for (const auto id : q.representation.m_value)
    out.representations.push_back(static_cast<int>(id));
  return out;
}

template <class ProxyData>
EndpointRecord endpoint_of(const ProxyData& data, bool writer) {
  EndpointRecord record;
  record.guid = guid_text(data.guid());
  record.participant = prefix_text(data.guid().guidPrefix);
  record.writer = writer;
  record.topic = data.topicName().to_string();
  record.type = data.typeName().to_string();
  record.qos = qos_of(data.m_qos);
  return record;
}

// The certificate subject in a PKI-DH identity token ("dds.cert.sn"), else "".
std::string certificate_subject(const rtps::ParticipantProxyData& data) {
  for (const auto& property : data.identity_token_.properties()) {
    if (property.name() == "dds.cert.sn") return property.value();
  }
  return "";
}

}  // namespace

std::string prefix_text(const rtps::GuidPrefix_t& prefix) {
  std::ostringstream out;
  out << prefix;
  return out.str();
}

DiscoveryGraph::DiscoveryGraph() : start_(std::chrono::steady_clock::now()) {}

void DiscoveryGraph::ignore(const std::string& own_prefix) {
  std::lock_guard<std::mutex> lock(mutex_);
  own_prefixes_.insert(own_prefix);
  participants_.erase(
      std::remove_if(participants_.begin(), participants_.end(),
                     [&](const ParticipantRecord& p) { return p.guid_prefix == own_prefix; }),
      participants_.end());
}

void DiscoveryGraph::on_participant_discovery(fdds::DomainParticipant* /*participant*/,
                                              rtps::ParticipantDiscoveryInfo&& info) {
  const std::string prefix = prefix_text(info.info.m_guid.guidPrefix);
  std::lock_guard<std::mutex> lock(mutex_);
  if (own_prefixes_.count(prefix) != 0) return;
  auto it = std::find_if(participants_.begin(), participants_.end(),
                         [&](const ParticipantRecord& p) { return p.guid_prefix == prefix; });
  if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
      info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
    if (it != participants_.end()) {
      it->state =
          info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT ? "dropped" : "left";
    }
    for (auto& endpoint : endpoints_) {
      if (endpoint.second.participant == prefix) endpoint.second.alive = false;
    }
    return;
  }
  if (it == participants_.end()) {
    ParticipantRecord record;
    record.guid_prefix = prefix;
    record.first_seen_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    participants_.push_back(record);
    it = participants_.end() - 1;
  }
  it->name = info.info.m_participantName.to_string();
  it->identity = dds::announced_identity(info.info);
  it->secure = !info.info.identity_token_.class_id().empty();
  it->certificate_subject = certificate_subject(info.info);
  it->state = "alive";
}

void DiscoveryGraph::onParticipantAuthentication(fdds::DomainParticipant* /*participant*/,
                                                 rtps::ParticipantAuthenticationInfo&& info) {
  if (info.status != rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) return;
  const std::string prefix = prefix_text(info.guid.guidPrefix);
  std::lock_guard<std::mutex> lock(mutex_);
  if (own_prefixes_.count(prefix) == 0) unauthorized_.insert(prefix);
}

void DiscoveryGraph::on_publisher_discovery(fdds::DomainParticipant* /*participant*/,
                                            rtps::WriterDiscoveryInfo&& info) {
  EndpointRecord record = endpoint_of(info.info, true);
  record.alive = info.status != rtps::WriterDiscoveryInfo::REMOVED_WRITER;
  upsert_endpoint(std::move(record));
}

void DiscoveryGraph::on_subscriber_discovery(fdds::DomainParticipant* /*participant*/,
                                             rtps::ReaderDiscoveryInfo&& info) {
  EndpointRecord record = endpoint_of(info.info, false);
  record.alive = info.status != rtps::ReaderDiscoveryInfo::REMOVED_READER;
  upsert_endpoint(std::move(record));
}

void DiscoveryGraph::upsert_endpoint(EndpointRecord record) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (own_prefixes_.count(record.participant) != 0) return;
  endpoints_[record.guid] = std::move(record);
}

std::vector<ParticipantRecord> DiscoveryGraph::participants() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<ParticipantRecord> out = participants_;
  for (ParticipantRecord& p : out) {
    for (const auto& e : endpoints_) {
      if (e.second.participant != p.guid_prefix) continue;
      ++(e.second.writer ? p.writers : p.readers);
    }
  }
  return out;
}

std::vector<EndpointRecord> DiscoveryGraph::endpoints() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<EndpointRecord> out;
  for (const auto& e : endpoints_) out.push_back(e.second);
  std::stable_sort(out.begin(), out.end(), [](const EndpointRecord& a, const EndpointRecord& b) {
    return a.topic != b.topic ? a.topic < b.topic : a.writer > b.writer;
  });
  return out;
}

std::set<std::string> DiscoveryGraph::unauthorized() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::set<std::string> out;
  for (const std::string& prefix : unauthorized_) {
    if (own_prefixes_.count(prefix) == 0) out.insert(prefix);
  }
  return out;
}

}  // namespace doctor
}  // namespace pasillo
