// What a host's environment adds to a participant profile: the profile chosen
// by $PASILLO_DDS_PROFILE, this host's address ($PASILLO_DDS_INTERFACE), its
// peers ($PASILLO_DDS_PEERS), the Discovery Server ($PASILLO_DISCOVERY_SERVER)
// and ${VAR} references in the profile's properties (the secure profile's
// certificate paths). The XML profile stays the source of every other setting;
// a profile names the variables it cannot work without in the property
// "pasillo.requires". See docs/DEPLOYMENT.md.
#ifndef PASILLO_COMPONENTS_COMMON_DDS_PARTICIPANT_ENVIRONMENT_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_PARTICIPANT_ENVIRONMENT_HPP

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <functional>
#include <string>

namespace pasillo {
namespace dds {

/// Looks up an environment variable; empty when unset.
using EnvLookup = std::function<std::string(const std::string&)>;
/// The process environment (std::getenv).
EnvLookup process_environment();

/// The participant profile: `requested` when not empty, else $PASILLO_DDS_PROFILE, else
/// "loopback".
std::string resolve_profile(const std::string& requested, const EnvLookup& env);
/// The security identity: `requested` when not empty, else $PASILLO_IDENTITY, else the
/// participant name without its "pasillo-" prefix.
std::string resolve_identity(const std::string& requested, const std::string& name,
                             const EnvLookup& env);

/// Applies the environment to `qos` (loaded from profile `profile`): checks
/// "pasillo.requires", expands ${VAR} in property values (${PASILLO_IDENTITY} is
/// `identity`), and sets addresses from PASILLO_DDS_INTERFACE (any profile),
/// PASILLO_DDS_PEERS (profiles with simple discovery) and PASILLO_DISCOVERY_SERVER
/// (Discovery Server clients) when they are set. Throws DdsError naming the variable.
void apply_environment(eprosima::fastdds::dds::DomainParticipantQos& qos,
                       const std::string& profile, const std::string& identity,
                       const EnvLookup& env);

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_PARTICIPANT_ENVIRONMENT_HPP
