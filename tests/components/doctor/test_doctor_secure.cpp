// A security mismatch named by `pasillo doctor`: a participant on the secure profile
// (identity `navigator`, the security tests' genuine material) seen by a doctor on the
// plain loopback profile, which cannot match it; doctor on the secure profile with the
// same material sees its endpoints instead, and names a plain participant and one of
// another CA (the rogue material) as participants it cannot match.
#include <gtest/gtest.h>

#include <string>

#include "components/common/dds/topics.hpp"
#include "tests/components/doctor/doctor_run.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/security/security_material.hpp"
#include "tests/security/test_participant.hpp"

namespace pasillo {
namespace {

using doctortest::DoctorChild;
using doctortest::DoctorRun;

TEST(DoctorSecure, APlainDoctorNamesTheSecureParticipantItCannotMatch) {
  kit::ShmGuard shm;
  const sectest::Material material = sectest::material();
  const int domain = kit::fresh_domain_id();
  sectest::TestParticipant navigator(domain, "navigator", material.genuine);
  navigator.writer<dds::NavTelemetryTopic::PubSubType>("rt/nav_telemetry", "telemetry");

  DoctorRun plain = DoctorChild({"--duration", "3", "--shm-dir", "/nonexistent-doctor-shm"},
                                kit::component_env(domain, sectest::profiles_dir()))
                        .finish();
  EXPECT_EQ(plain.status, 2) << plain.text();
  const auto f = plain.finding("security_mismatch", "test-navigator");
  ASSERT_FALSE(f.is_null()) << plain.text();
  const std::string message = f["message"];
  EXPECT_NE(message.find("runs DDS Security"), std::string::npos) << message;
  EXPECT_NE(message.find("navigator"), std::string::npos) << message;
  EXPECT_NE(message.find("--profile secure"), std::string::npos) << message;

  // The control: a secure doctor (observer) matches it and sees its writer.
  DoctorRun secure = DoctorChild({"--duration", "4", "--identity", "observer", "--shm-dir",
                                  "/nonexistent-doctor-shm"},
                                 sectest::secure_env(domain, material.genuine))
                         .finish();
  EXPECT_TRUE(secure.findings("security_mismatch").empty()) << secure.text();
  bool writer = false;
  for (const auto& e : secure.json["endpoints"]) writer |= e["topic"] == "rt/nav_telemetry";
  EXPECT_TRUE(writer) << secure.text();
  EXPECT_TRUE(shm.new_files().empty());
}

TEST(DoctorSecure, ASecureDoctorNamesAPlainAndARogueParticipant) {
  kit::ShmGuard shm;
  const sectest::Material material = sectest::material();
  const int domain = kit::fresh_domain_id();
  sectest::TestParticipant genuine(domain, "operator", material.genuine);
  genuine.sample<dds::NavTelemetryTopic::PubSubType>("rt/nav_telemetry", "telemetry");
  sectest::TestParticipant rogue(domain, "navigator", material.rogue);  // another CA
  sectest::TestParticipant plain(domain, "plain", "");
  plain.writer<dds::NavTelemetryTopic::PubSubType>("rt/nav_telemetry", "telemetry");

  DoctorRun run = DoctorChild({"--duration", "4", "--identity", "observer", "--shm-dir",
                               "/nonexistent-doctor-shm"},
                              sectest::secure_env(domain, material.genuine))
                      .finish();
  EXPECT_EQ(run.status, 2) << run.text();
  const auto of_rogue = run.finding("security_mismatch", "test-navigator");
  ASSERT_FALSE(of_rogue.is_null()) << run.text();
  EXPECT_NE(of_rogue["message"].get<std::string>().find("runs DDS Security"), std::string::npos)
      << of_rogue;
  const auto of_plain = run.finding("security_mismatch", "test-plain");
  ASSERT_FALSE(of_plain.is_null()) << run.text();
  EXPECT_NE(of_plain["message"].get<std::string>().find("without DDS Security"), std::string::npos)
      << of_plain;
  EXPECT_TRUE(run.finding("security_mismatch", "test-operator").is_null()) << run.text();
  EXPECT_TRUE(shm.new_files().empty());
}

}  // namespace
}  // namespace pasillo
