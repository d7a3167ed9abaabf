// Participant environment: profile and identity choice, required variables,
// ${VAR} expansion in properties, and the host's addresses (see the header).
#include "components/common/dds/participant_environment.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <unistd.h>

#include <cstdlib>
#include <memory>
#include <sstream>
#include <vector>

#include "components/common/dds/node.hpp"

namespace pasillo {
namespace dds {

namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps::rtps;

namespace {

constexpr const char* kRequiresProperty = "pasillo.requires";

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) {
    const size_t first = part.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    const size_t last = part.find_last_not_of(" \t");
    parts.push_back(part.substr(first, last - first + 1));
  }
  return parts;
}

// A dotted IPv4 address (no host names: a vehicle network must not depend on DNS).
frtps::Locator_t ipv4_locator(const std::string& address, const std::string& variable) {
  frtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  if (!frtps::IPLocator::isIPv4(address) || !frtps::IPLocator::setIPv4(locator, address)) {
    throw DdsError("$" + variable + ": '" + address + "' is not an IPv4 address");
  }
  return locator;
}

// Replaces every ${NAME} in `value`; `what` names the property in errors.
std::string expand(const std::string& value, const std::string& what, const std::string& identity,
                   const EnvLookup& env) {
  std::string out;
  size_t pos = 0;
  while (pos < value.size()) {
    const size_t open = value.find("${", pos);
    if (open == std::string::npos) {
      out += value.substr(pos);
      break;
    }
    const size_t close = value.find('}', open + 2);
    if (close == std::string::npos) {
      throw DdsError("property " + what + ": unterminated ${ in '" + value + "'");
    }
    out += value.substr(pos, open - pos);
    const std::string name = value.substr(open + 2, close - open - 2);
    const std::string replacement = name == "PASILLO_IDENTITY" ? identity : env(name);
    if (replacement.empty()) {
      throw DdsError("property " + what + " needs $" + name + " (see docs/DEPLOYMENT.md)");
    }
    out += replacement;
    pos = close + 1;
  }
  return out;
}

void check_required(const fdds::DomainParticipantQos& qos, const std::string& profile,
                    const EnvLookup& env) {
  for (const auto& property : qos.properties().properties()) {
    if (property.name() != kRequiresProperty) continue;
    for (const std::string& variable : split(property.value(), ',')) {
      if (env(variable).empty()) {
        throw DdsError("profile '" + profile + "' needs $" + variable +
                       " (see docs/DEPLOYMENT.md)");
      }
    }
  }
}

void set_interface(fdds::DomainParticipantQos& qos, const std::string& address) {
  const frtps::Locator_t locator = ipv4_locator(address, "PASILLO_DDS_INTERFACE");
  bool any_udp = false;
  for (auto& transport : qos.transport().user_transports) {
    auto udp =
        std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(transport);
    if (udp == nullptr) continue;
    udp->interfaceWhiteList = {address};
    any_udp = true;
  }
  if (!any_udp) {
    throw DdsError("$PASILLO_DDS_INTERFACE is set but the profile has no UDPv4 user transport");
  }
  auto& builtin = qos.wire_protocol().builtin;
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(locator);
  qos.wire_protocol().default_unicast_locator_list.clear();
  qos.wire_protocol().default_unicast_locator_list.push_back(locator);
}

void set_peers(fdds::DomainParticipantQos& qos, const std::string& list) {
  auto& peers = qos.wire_protocol().builtin.initialPeersList;
  peers.clear();
  for (const std::string& address : split(list, ',')) {
    peers.push_back(ipv4_locator(address, "PASILLO_DDS_PEERS"));
  }
  if (peers.empty()) throw DdsError("$PASILLO_DDS_PEERS lists no address");
}

void set_discovery_servers(fdds::DomainParticipantQos& qos, const std::string& list) {
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  eprosima::fastdds::rtps::RemoteServerList_t servers;
  if (!eprosima::fastdds::rtps::load_environment_server_info(list, servers) || servers.empty()) {
    throw DdsError("$PASILLO_DISCOVERY_SERVER: '" + list +
                   "' is not a ';'-separated list of IPv4:port (position = server id)");
  }
  discovery.m_DiscoveryServers = servers;
}

}  // namespace

EnvLookup process_environment() {
  return [](const std::string& name) {
    const char* value = std::getenv(name.c_str());
    return value == nullptr ? std::string() : std::string(value);
  };
}

std::string resolve_profile(const std::string& requested, const EnvLookup& env) {
  if (!requested.empty()) return requested;
  const std::string from_env = env("PASILLO_DDS_PROFILE");
  return from_env.empty() ? std::string(kDefaultProfile) : from_env;
}

std::string resolve_identity(const std::string& requested, const std::string& name,
                             const EnvLookup& env) {
  if (!requested.empty()) return requested;
  const std::string from_env = env("PASILLO_IDENTITY");
  if (!from_env.empty()) return from_env;
  const std::string prefix = "pasillo-";
  return name.compare(0, prefix.size(), prefix) == 0 ? name.substr(prefix.size()) : name;
}

void apply_environment(fdds::DomainParticipantQos& qos, const std::string& profile,
                       const std::string& identity, const EnvLookup& env) {
  check_required(qos, profile, env);
  for (auto& property : qos.properties().properties()) {
    if (property.value().find("${") == std::string::npos) continue;
    property.value(expand(property.value(), property.name(), identity, env));
    // A certificate, key or signed document that is not there: say which, not
    // "cannot create a participant".
    const std::string& value = property.value();
    if (value.rfind("file://", 0) == 0 && ::access(value.c_str() + 7, R_OK) != 0) {
      throw DdsError("property " + property.name() + ": cannot read " + value.substr(7));
    }
  }
  const std::string interface_address = env("PASILLO_DDS_INTERFACE");
  if (!interface_address.empty()) set_interface(qos, interface_address);
  // A host's environment file names both its peers and its Discovery Server;
  // each profile takes what its discovery protocol uses.
  const auto protocol = qos.wire_protocol().builtin.discovery_config.discoveryProtocol;
  const bool client = protocol == frtps::DiscoveryProtocol_t::CLIENT ||
                      protocol == frtps::DiscoveryProtocol_t::SUPER_CLIENT;
  const std::string peers = env("PASILLO_DDS_PEERS");
  if (!peers.empty() && protocol == frtps::DiscoveryProtocol_t::SIMPLE) set_peers(qos, peers);
  const std::string servers = env("PASILLO_DISCOVERY_SERVER");
  if (!servers.empty() && client) set_discovery_servers(qos, servers);
}

}  // namespace dds
}  // namespace pasillo
