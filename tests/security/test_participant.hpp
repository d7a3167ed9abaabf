// A participant of a security test on a given domain: the secure profile with
// an identity and a security material folder, or the plain loopback profile
// (an outsider). Samplers and writers as in tests/kit/loopback_domain.hpp, and
// the environment that puts a child component on the same footing.
#ifndef PASILLO_TESTS_SECURITY_TEST_PARTICIPANT_HPP
#define PASILLO_TESTS_SECURITY_TEST_PARTICIPANT_HPP

#include <stdlib.h>

#include <memory>
#include <string>
#include <vector>

#include "components/common/dds/node.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace sectest {

/// The profiles folder of the source tree.
inline std::string profiles_dir() {
  return std::string(PASILLO_SOURCE_DIR) + "/deploy/profiles";
}

/// Environment entries that run a child component on `domain_id` with the secure profile
/// and the material of `security_dir` (its identity: its own name, unless --identity).
inline std::vector<std::string> secure_env(int domain_id, const std::string& security_dir) {
  std::vector<std::string> env = kit::component_env(domain_id, profiles_dir());
  env.push_back("PASILLO_DDS_PROFILE=secure");
  env.push_back("PASILLO_SECURITY_DIR=" + security_dir);
  return env;
}

/// One participant of this test process.
class TestParticipant {
 public:
  /// Secure participant `identity` with the material in `security_dir`; an empty
  /// `security_dir` makes a plain loopback participant. PASILLO_SECURITY_DIR of this
  /// process is set to `security_dir` while the participant is created (from the test's
  /// main thread: the profile's ${PASILLO_SECURITY_DIR} is expanded then). Throws
  /// dds::DdsError when Fast DDS refuses the participant.
  TestParticipant(int domain_id, const std::string& identity, const std::string& security_dir) {
    dds::NodeOptions options;
    options.name = "test-" + identity;
    options.identity = identity;
    options.profiles_dir = profiles_dir();
    options.domain_id = domain_id;
    options.profile = security_dir.empty() ? "loopback" : "secure";
    if (!security_dir.empty()) ::setenv("PASILLO_SECURITY_DIR", security_dir.c_str(), 1);
    node_ = std::make_unique<dds::Node>(options);
  }

  dds::Node& node() { return *node_; }

  /// A sampler of `topic` with the data_reader QoS profile `qos`.
  template <class PubSubType>
  std::shared_ptr<kit::Sampler<PubSubType>> sample(const std::string& topic,
                                                   const std::string& qos) {
    auto sampler = kit::make_sampler<PubSubType>(*node_, topic, qos);
    samplers_.push_back(sampler);
    return sampler;
  }

  /// A writer of `topic` with the data_writer QoS profile `qos`; throws dds::DdsError
  /// when the access control refuses it.
  template <class PubSubType>
  dds::Writer<PubSubType>* writer(const std::string& topic, const std::string& qos) {
    return node_->make_writer<PubSubType>(topic, qos);
  }

 private:
  std::vector<std::shared_ptr<void>> samplers_;  // outlive the node (its callbacks use them)
  std::unique_ptr<dds::Node> node_;
};

}  // namespace sectest
}  // namespace pasillo

#endif  // PASILLO_TESTS_SECURITY_TEST_PARTICIPANT_HPP
