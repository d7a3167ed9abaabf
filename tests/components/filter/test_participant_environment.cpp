// The host environment applied to participant profiles: profile and identity
// choice, "pasillo.requires", ${VAR} expansion in properties, and the
// addresses of the lan and discovery profiles (deploy/profiles/*.xml).
#include <gtest/gtest.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "components/common/dds/node.hpp"
#include "components/common/dds/participant_environment.hpp"

namespace pasillo {
namespace dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps::rtps;

EnvLookup env_of(std::map<std::string, std::string> vars) {
  return [vars](const std::string& name) {
    auto it = vars.find(name);
    return it == vars.end() ? std::string() : it->second;
  };
}

fdds::DomainParticipantQos profile_qos(const std::string& profile) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const std::string path = std::string(PASILLO_SOURCE_DIR) + "/deploy/profiles/" + profile + ".xml";
  EXPECT_EQ(factory->load_XML_profiles_file(path), ReturnCode_t::RETCODE_OK) << path;
  fdds::DomainParticipantQos qos;
  EXPECT_EQ(factory->get_participant_qos_from_profile(profile, qos), ReturnCode_t::RETCODE_OK);
  return qos;
}

std::string error_of(fdds::DomainParticipantQos qos, const std::string& profile,
                     const EnvLookup& env) {
  try {
    apply_environment(qos, profile, "navigator", env);
  } catch (const DdsError& e) {
    return e.what();
  }
  return "";
}

std::shared_ptr<eprosima::fastdds::rtps::UDPv4TransportDescriptor> udp_of(
    const fdds::DomainParticipantQos& qos) {
  for (const auto& t : qos.transport().user_transports) {
    auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t);
    if (udp != nullptr) return udp;
  }
  return nullptr;
}

TEST(ParticipantEnvironment, ProfileComesFromTheOptionThenTheEnvironmentThenLoopback) {
  EXPECT_EQ(resolve_profile("lan", env_of({{"PASILLO_DDS_PROFILE", "discovery"}})), "lan");
  EXPECT_EQ(resolve_profile("", env_of({{"PASILLO_DDS_PROFILE", "discovery"}})), "discovery");
  EXPECT_EQ(resolve_profile("", env_of({})), "loopback");
}

TEST(ParticipantEnvironment, IdentityComesFromTheOptionThenTheEnvironmentThenTheName) {
  EXPECT_EQ(resolve_identity("observer", "pasillo-navigator", env_of({{"PASILLO_IDENTITY", "x"}})),
            "observer");
  EXPECT_EQ(resolve_identity("", "pasillo-navigator", env_of({{"PASILLO_IDENTITY", "x"}})), "x");
  EXPECT_EQ(resolve_identity("", "pasillo-navigator", env_of({})), "navigator");
  EXPECT_EQ(resolve_identity("", "two-host-test", env_of({})), "two-host-test");
}

TEST(ParticipantEnvironment, LanNeedsTheInterfaceAndThePeers) {
  const auto qos = profile_qos("lan");
  EXPECT_EQ(error_of(qos, "lan", env_of({{"PASILLO_DDS_PEERS", "10.77.0.1"}})),
            "profile 'lan' needs $PASILLO_DDS_INTERFACE (see docs/DEPLOYMENT.md)");
  EXPECT_EQ(error_of(qos, "lan", env_of({{"PASILLO_DDS_INTERFACE", "10.77.0.1"}})),
            "profile 'lan' needs $PASILLO_DDS_PEERS (see docs/DEPLOYMENT.md)");
  EXPECT_EQ(
      error_of(qos, "lan",
               env_of({{"PASILLO_DDS_INTERFACE", "wlan0"}, {"PASILLO_DDS_PEERS", "10.7.0.1"}})),
      "$PASILLO_DDS_INTERFACE: 'wlan0' is not an IPv4 address");
  EXPECT_EQ(error_of(qos, "lan",
                     env_of({{"PASILLO_DDS_INTERFACE", "10.77.0.1"},
                             {"PASILLO_DDS_PEERS", "10.77.0.1,ground.local"}})),
            "$PASILLO_DDS_PEERS: 'ground.local' is not an IPv4 address");
}

TEST(ParticipantEnvironment, LanUsesOnlyThisHostsAddressAndDiscoversThroughThePeers) {
  auto qos = profile_qos("lan");
  apply_environment(qos, "lan", "navigator",
                    env_of({{"PASILLO_DDS_INTERFACE", "10.77.0.1"},
                            {"PASILLO_DDS_PEERS", "10.77.0.1, 10.77.0.2"},
                            {"PASILLO_DISCOVERY_SERVER", "10.77.0.2:11811"}}));
  auto udp = udp_of(qos);
  ASSERT_NE(udp, nullptr);
  EXPECT_EQ(udp->interfaceWhiteList, std::vector<std::string>{"10.77.0.1"});
  const auto& builtin = qos.wire_protocol().builtin;
  ASSERT_EQ(builtin.metatrafficUnicastLocatorList.size(), 1u);
  EXPECT_EQ(frtps::IPLocator::ip_to_string(*builtin.metatrafficUnicastLocatorList.begin()),
            "10.77.0.1");
  ASSERT_EQ(qos.wire_protocol().default_unicast_locator_list.size(), 1u);
  ASSERT_EQ(builtin.initialPeersList.size(), 2u);
  auto peer = builtin.initialPeersList.begin();
  EXPECT_EQ(frtps::IPLocator::ip_to_string(*peer), "10.77.0.1");
  EXPECT_EQ(frtps::IPLocator::ip_to_string(*++peer), "10.77.0.2");
  EXPECT_TRUE(builtin.avoid_builtin_multicast);
  EXPECT_TRUE(builtin.discovery_config.m_DiscoveryServers.empty()) << "lan is not a client";
  EXPECT_EQ(builtin.discovery_config.leaseDuration.seconds, 1);
}

TEST(ParticipantEnvironment, DiscoveryIsAClientOfTheServersInTheEnvironment) {
  auto qos = profile_qos("discovery");
  EXPECT_EQ(error_of(qos, "discovery", env_of({{"PASILLO_DDS_INTERFACE", "10.77.0.1"}})),
            "profile 'discovery' needs $PASILLO_DISCOVERY_SERVER (see docs/DEPLOYMENT.md)");
  EXPECT_NE(error_of(qos, "discovery",
                     env_of({{"PASILLO_DDS_INTERFACE", "10.77.0.1"},
                             {"PASILLO_DISCOVERY_SERVER", "not-an-address"}}))
                .find("is not a ';'-separated list of IPv4:port"),
            std::string::npos);
  apply_environment(qos, "discovery", "navigator",
                    env_of({{"PASILLO_DDS_INTERFACE", "10.77.0.1"},
                            {"PASILLO_DDS_PEERS", "10.77.0.1,10.77.0.2"},
                            {"PASILLO_DISCOVERY_SERVER", "10.77.0.2:11811;10.77.0.1:11812"}}));
  const auto& discovery = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(discovery.discoveryProtocol, frtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(discovery.m_DiscoveryServers.size(), 2u);
  const auto& first = discovery.m_DiscoveryServers.front();
  std::ostringstream prefix;
  prefix << first.guidPrefix;
  EXPECT_EQ(prefix.str(), "44.53.00.5f.45.50.52.4f.53.49.4d.41") << "fastdds discovery -i 0";
  ASSERT_EQ(first.metatrafficUnicastLocatorList.size(), 1u);
  const auto& server = *first.metatrafficUnicastLocatorList.begin();
  EXPECT_EQ(frtps::IPLocator::ip_to_string(server), "10.77.0.2");
  EXPECT_EQ(server.port, 11811u);
  EXPECT_TRUE(qos.wire_protocol().builtin.initialPeersList.empty()) << "peers are for lan";
}

TEST(ParticipantEnvironment, PropertiesExpandVariablesAndTheIdentity) {
  fdds::DomainParticipantQos qos;
  qos.properties().properties().emplace_back(
      "dds.sec.auth.builtin.PKI-DH.identity_certificate",
      "file:${PASILLO_SECURITY_DIR}/identities/${PASILLO_IDENTITY}/cert.pem");
  qos.properties().properties().emplace_back("pasillo.requires", "PASILLO_SECURITY_DIR");
  EXPECT_EQ(error_of(qos, "secure", env_of({})),
            "profile 'secure' needs $PASILLO_SECURITY_DIR (see docs/DEPLOYMENT.md)");
  apply_environment(qos, "secure", "gateway", env_of({{"PASILLO_SECURITY_DIR", "/etc/pasillo/s"}}));
  std::string certificate;
  for (const auto& p : qos.properties().properties()) {
    if (p.name() == "dds.sec.auth.builtin.PKI-DH.identity_certificate") certificate = p.value();
  }
  EXPECT_EQ(certificate, "file:/etc/pasillo/s/identities/gateway/cert.pem");

  fdds::DomainParticipantQos missing_file;
  missing_file.properties().properties().emplace_back(
      "dds.sec.auth.builtin.PKI-DH.private_key",
      "file://${PASILLO_SECURITY_DIR}/identities/${PASILLO_IDENTITY}/key.pem");
  EXPECT_EQ(error_of(missing_file, "secure", env_of({{"PASILLO_SECURITY_DIR", "/nonexistent"}})),
            "property dds.sec.auth.builtin.PKI-DH.private_key: cannot read "
            "/nonexistent/identities/navigator/key.pem");

  fdds::DomainParticipantQos unterminated;
  unterminated.properties().properties().emplace_back("p", "file:${PASILLO_SECURITY_DIR");
  EXPECT_EQ(error_of(unterminated, "secure", env_of({{"PASILLO_SECURITY_DIR", "/s"}})),
            "property p: unterminated ${ in 'file:${PASILLO_SECURITY_DIR'");
  fdds::DomainParticipantQos unset;
  unset.properties().properties().emplace_back("p", "file:${NOT_SET}/x");
  EXPECT_EQ(error_of(unset, "secure", env_of({})),
            "property p needs $NOT_SET (see docs/DEPLOYMENT.md)");
}

TEST(ParticipantEnvironment, LoopbackIsUnchangedByAnEmptyEnvironment) {
  auto qos = profile_qos("loopback");
  const auto before = qos.wire_protocol().builtin.initialPeersList;
  apply_environment(qos, "loopback", "laser", env_of({}));
  EXPECT_EQ(qos.wire_protocol().builtin.initialPeersList, before);
  EXPECT_EQ(udp_of(qos)->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
}

}  // namespace
}  // namespace dds
}  // namespace pasillo
