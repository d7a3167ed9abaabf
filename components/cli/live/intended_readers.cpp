// Matched readers by participant name (see intended_readers.hpp).
#include "components/cli/live/intended_readers.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

#include <algorithm>

namespace pasillo {
namespace cli {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

std::vector<std::string> participant_names(const std::string& comma_separated) {
  std::vector<std::string> out;
  std::string name;
  for (const char c : comma_separated + ",") {
    if (c == ',') {
      if (!name.empty()) out.push_back(name);
      name.clear();
    } else if (c != ' ') {
      name += c;
    }
  }
  return out;
}

IntendedReaders::IntendedReaders(std::vector<std::string> names) : names_(std::move(names)) {}

void IntendedReaders::on_participant_discovery(fdds::DomainParticipant* /*participant*/,
                                               rtps::ParticipantDiscoveryInfo&& info) {
  std::lock_guard<std::mutex> lock(mutex_);
  const rtps::GuidPrefix_t& prefix = info.info.m_guid.guidPrefix;
  if (info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT ||
      info.status == rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT) {
    participants_[prefix] = info.info.m_participantName.to_string();
  } else if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
             info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
    participants_.erase(prefix);
  }
}

void IntendedReaders::on_publication_matched(fdds::DataWriter* /*writer*/,
                                             const fdds::PublicationMatchedStatus& info) {
  rtps::GUID_t reader;
  rtps::iHandle2GUID(reader, info.last_subscription_handle);
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.current_count_change > 0) readers_.insert(reader);
  if (info.current_count_change < 0) readers_.erase(reader);
}

std::string IntendedReaders::name_of(const rtps::GuidPrefix_t& prefix) const {
  auto it = participants_.find(prefix);
  return it == participants_.end() ? "?" : it->second;
}

int IntendedReaders::matched() const {
  std::lock_guard<std::mutex> lock(mutex_);
  int count = 0;
  for (const rtps::GUID_t& reader : readers_) {
    const std::string name = name_of(reader.guidPrefix);
    count += std::find(names_.begin(), names_.end(), name) != names_.end() ? 1 : 0;
  }
  return count;
}

std::vector<std::string> IntendedReaders::matched_participants() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const rtps::GUID_t& reader : readers_) out.push_back(name_of(reader.guidPrefix));
  std::sort(out.begin(), out.end());
  return out;
}

std::string IntendedReaders::wanted() const {
  std::string out;
  for (const std::string& n : names_) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace cli
}  // namespace pasillo
