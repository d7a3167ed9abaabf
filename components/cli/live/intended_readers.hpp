// Which of a writer's matched readers belong to the participants a command is
// meant for (e.g. pasillo-laser for rt/laser_cmd): a participant listener that
// learns every participant's name from discovery and the GUID of every reader
// the writers of this participant matched. A recorder or `pasillo topic echo`
// on the domain matches too, but its acknowledgment is not the component's.
#ifndef PASILLO_COMPONENTS_CLI_LIVE_INTENDED_READERS_HPP
#define PASILLO_COMPONENTS_CLI_LIVE_INTENDED_READERS_HPP

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace pasillo {
namespace cli {

/// "pasillo-laser, pasillo-gateway" (a topic table's readers field) as a list of names.
std::vector<std::string> participant_names(const std::string& comma_separated);

class IntendedReaders : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// `names`: the participant names whose readers count.
  explicit IntendedReaders(std::vector<std::string> names);

  /// Readers of an intended participant matched now [readers].
  int matched() const;
  /// The participant names of every reader matched now, sorted ("?" when unknown).
  std::vector<std::string> matched_participants() const;
  /// The intended names, comma separated (for messages).
  std::string wanted() const;

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publication_matched(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;

 private:
  std::string name_of(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;

  std::vector<std::string> names_;
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> participants_;
  std::set<eprosima::fastrtps::rtps::GUID_t> readers_;
};

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_LIVE_INTENDED_READERS_HPP
