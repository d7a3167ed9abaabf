// `pasillo record` with the secure profile under the read-only `observer`
// identity (docs/SECURITY.md): it records a `laser` participant's rt/scan byte
// for byte, and the access control still gives it no writer.
#include <sys/wait.h>

#include "tests/components/record/recording_test.hpp"
#include "tests/security/security_material.hpp"
#include "tests/security/test_participant.hpp"

namespace pasillo {
namespace {

using ScanType = sensor_msgs::msg::LaserScanPubSubType;

TEST(RecordSecure, ObserverRecordsTheLasersScans) {
  kit::ShmGuard shm;
  const sectest::Material material = sectest::material();
  const int domain = kit::fresh_domain_id();
  const std::string file =
      ::testing::TempDir() + "record-secure-" + std::to_string(getpid()) + ".mcap";
  std::remove(file.c_str());
  std::vector<std::vector<uint8_t>> sent;
  {
    kit::ChildProcess rec(
        {PASILLO_CLI, "record", "--topics", "/scan", "--identity", "observer", "-o", file},
        sectest::secure_env(domain, material.genuine));
    sectest::TestParticipant laser(domain, "laser", material.genuine);
    auto* writer = laser.writer<ScanType>("rt/scan", "sensor_data");
    ASSERT_TRUE(kit::LoopbackDomain::wait_matched(writer, 1, 30.0)) << rec.stderr_text();
    for (uint32_t i = 0; i < 40; ++i) {
      const auto scan = recording_test::make_scan(i);
      ASSERT_TRUE(writer->write(scan));
      sent.push_back(recording_test::cdr_bytes<ScanType>(scan));
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_EQ(rec.terminate(10.0), 0) << rec.stderr_text();
  }
  mcap::McapReader reader;
  ASSERT_TRUE(reader.open(file)) << reader.error();
  EXPECT_TRUE(reader.check().empty());
  const auto got = recording_test::RecordingTest::on_topic(reader, "/scan");
  ASSERT_EQ(got.size(), sent.size());
  for (std::size_t i = 0; i < got.size(); ++i) ASSERT_TRUE(got[i].data == sent[i]) << i;
  // Playing it back under the observer identity: the access control refuses the writer.
  kit::ChildProcess play({PASILLO_CLI, "play", file, "--identity", "observer"},
                         sectest::secure_env(domain, material.genuine));
  const auto status = play.wait_exit(30.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 2) << play.stderr_text();
  EXPECT_NE(play.stderr_text().find("cannot create a writer on rt/scan"), std::string::npos)
      << play.stderr_text();
  std::remove(file.c_str());
  EXPECT_TRUE(shm.new_files().empty());
}

}  // namespace
}  // namespace pasillo
