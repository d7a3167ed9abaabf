// Who a participant is, announced to every other participant: propagated
// participant properties (Fast DDS PropertyPolicy with propagate = true, sent in
// the clear SPDP announcement) naming the host, pid, program, component, profile
// and security identity. `pasillo doctor` reads them back from discovery.
#ifndef PASILLO_COMPONENTS_COMMON_DDS_PARTICIPANT_IDENTITY_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_PARTICIPANT_IDENTITY_HPP

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <string>

namespace pasillo {
namespace dds {

/// What a pasillo participant says about itself (empty fields: not announced).
struct ParticipantIdentity {
  std::string host;       ///< host name ($PASILLO_HOST, else gethostname())
  std::string pid;        ///< process id
  std::string program;    ///< executable name (pasillo-laser, pasillo, ...)
  std::string component;  ///< participant name (pasillo-laser, pasillo-topic-list, ...)
  std::string profile;    ///< participant profile (loopback, secure, lan, ...)
  std::string identity;   ///< security identity under the secure profile, else empty
};

/// Property names in the announcement ("pasillo.host", ...).
extern const char* const kHostProperty;
extern const char* const kPidProperty;
extern const char* const kProgramProperty;
extern const char* const kComponentProperty;
extern const char* const kProfileProperty;
extern const char* const kIdentityProperty;

/// This process's identity: `host` when not empty, else $PASILLO_HOST, else gethostname();
/// pid and program of this process.
ParticipantIdentity local_identity(const std::string& host, const std::string& component,
                                   const std::string& profile, const std::string& identity);
/// Adds the identity to `qos` as propagated properties.
void announce_identity(eprosima::fastdds::dds::DomainParticipantQos& qos,
                       const ParticipantIdentity& identity);
/// The identity a discovered participant announced (all empty for a non-pasillo one).
ParticipantIdentity announced_identity(const eprosima::fastrtps::rtps::ParticipantProxyData& data);

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_PARTICIPANT_IDENTITY_HPP
