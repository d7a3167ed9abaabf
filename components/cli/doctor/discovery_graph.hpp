// The participant listener of `pasillo doctor`: every remote participant (with
// the identity it announced, participant_identity.hpp) and every remote writer
// and reader (topic, type, QoS) that discovery reports, and the participants
// whose authentication failed. Thread-safe: Fast DDS calls it on its own threads.
#ifndef PASILLO_COMPONENTS_CLI_DOCTOR_DISCOVERY_GRAPH_HPP
#define PASILLO_COMPONENTS_CLI_DOCTOR_DISCOVERY_GRAPH_HPP

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "components/cli/doctor/doctor_model.hpp"

namespace pasillo {
namespace doctor {

/// GUID prefix of a GUID, as ParticipantRecord::guid_prefix writes it.
std::string prefix_text(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);

/// Collects discovery; snapshot() copies what it saw.
class DiscoveryGraph : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  DiscoveryGraph();
  /// Ignores the participant with this prefix (doctor's own ones).
  void ignore(const std::string& own_prefix);

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void onParticipantAuthentication(
      eprosima::fastdds::dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;

  /// Participants (first sighting order) and endpoints seen so far.
  std::vector<ParticipantRecord> participants() const;
  std::vector<EndpointRecord> endpoints() const;
  /// GUID prefixes of participants whose authentication failed.
  std::set<std::string> unauthorized() const;

 private:
  void upsert_endpoint(EndpointRecord record);

  mutable std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
  std::set<std::string> own_prefixes_;
  std::vector<ParticipantRecord> participants_;
  std::map<std::string, EndpointRecord> endpoints_;  // by GUID
  std::set<std::string> unauthorized_;
};

}  // namespace doctor
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_DOCTOR_DISCOVERY_GRAPH_HPP
