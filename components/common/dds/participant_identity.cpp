// Participant identity: the propagated properties written at creation and read from
// discovery (see the header).
#include "components/common/dds/participant_identity.hpp"

#include <errno.h>
#include <unistd.h>

#include <cstdlib>

namespace pasillo {
namespace dds {

const char* const kHostProperty = "pasillo.host";
const char* const kPidProperty = "pasillo.pid";
const char* const kProgramProperty = "pasillo.program";
const char* const kComponentProperty = "pasillo.component";
const char* const kProfileProperty = "pasillo.profile";
const char* const kIdentityProperty = "pasillo.identity";

namespace {

std::string host_name(const std::string& requested) {
  if (!requested.empty()) return requested;
  const char* env = std::getenv("PASILLO_HOST");
  if (env != nullptr && *env != '\0') return env;
  char buf[256] = {0};
  if (::gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

void add(eprosima::fastdds::dds::DomainParticipantQos& qos, const char* name,
         const std::string& value) {
  if (value.empty()) return;
  qos.properties().properties().emplace_back(name, value, true);
}

}  // namespace

ParticipantIdentity local_identity(const std::string& host, const std::string& component,
                                   const std::string& profile, const std::string& identity) {
  ParticipantIdentity id;
  id.host = host_name(host);
  id.pid = std::to_string(::getpid());
  id.program = program_invocation_short_name;
  id.component = component;
  id.profile = profile;
  id.identity = identity;
  return id;
}

void announce_identity(eprosima::fastdds::dds::DomainParticipantQos& qos,
                       const ParticipantIdentity& identity) {
  add(qos, kHostProperty, identity.host);
  add(qos, kPidProperty, identity.pid);
  add(qos, kProgramProperty, identity.program);
  add(qos, kComponentProperty, identity.component);
  add(qos, kProfileProperty, identity.profile);
  add(qos, kIdentityProperty, identity.identity);
}

ParticipantIdentity announced_identity(const eprosima::fastrtps::rtps::ParticipantProxyData& data) {
  ParticipantIdentity id;
  for (const auto& property : data.m_properties) {
    const std::string name = property.first();
    const std::string value = property.second();
    if (name == kHostProperty) id.host = value;
    if (name == kPidProperty) id.pid = value;
    if (name == kProgramProperty) id.program = value;
    if (name == kComponentProperty) id.component = value;
    if (name == kProfileProperty) id.profile = value;
    if (name == kIdentityProperty) id.identity = value;
  }
  return id;
}

}  // namespace dds
}  // namespace pasillo
