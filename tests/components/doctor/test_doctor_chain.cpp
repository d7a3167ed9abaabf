// `pasillo doctor` on the real chain up to the filter (the URG-04LX emulator replaying
// a real log on a pty, pasillo-laser, pasillo-filter) with this test reading
// rt/scan_filtered: every real component is listed with the identity it announces
// (program, pid, host, profile), and nothing is an error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>
#include <string>
#include <vector>

#include "components/common/dds/topics.hpp"
#include "tests/components/doctor/doctor_run.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

const std::string kLog = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";

TEST(DoctorChain, ListsTheRealComponentsAndFindsNoError) {
  kit::ShmGuard shm;
  kit::LoopbackDomain domain("doctor-chain-test");
  auto scans = domain.sample<dds::ScanFilteredTopic::PubSubType>("rt/scan_filtered", "sensor_data");
  const std::string link = ::testing::TempDir() + "doctor-urg-" + std::to_string(getpid());
  kit::ChildProcess emulator({PASILLO_URG_EMULATOR, "--log", kLog, "--pty-link", link},
                             domain.env());
  ASSERT_TRUE(kit::wait_until([&] { return ::access(link.c_str(), F_OK) == 0; }, 10.0));
  kit::ChildProcess laser({PASILLO_LASER, "--port", link}, domain.env());
  kit::ChildProcess filter({PASILLO_FILTER}, domain.env());
  ASSERT_TRUE(scans->wait_for(5, 30.0)) << laser.stderr_text() << filter.stderr_text();

  const std::string empty_shm = ::testing::TempDir() + "doctor-chain-no-shm";
  doctortest::DoctorRun run =
      doctortest::DoctorChild({"--duration", "4", "--shm-dir", empty_shm}, domain.env()).finish();
  EXPECT_NE(run.status, 2) << run.text();
  for (const auto& f : run.json["findings"]) EXPECT_NE(f["severity"], "error") << f;
  for (const auto* who : {&laser, &filter}) {
    bool listed = false;
    for (const auto& p : run.json["participants"]) {
      if (p["pid"] != std::to_string(who->pid())) continue;
      listed = true;
      EXPECT_EQ(p["program"], p["component"]) << p;  // pasillo-laser runs as pasillo-laser
      EXPECT_EQ(p["profile"], "loopback") << p;
      EXPECT_FALSE(p["host"].get<std::string>().empty()) << p;
    }
    EXPECT_TRUE(listed) << "pid " << who->pid() << run.text();
  }
  bool scan_writer = false;
  for (const auto& e : run.json["endpoints"]) {
    scan_writer |= e["topic"] == "rt/scan" && e["kind"] == "writer";
  }
  EXPECT_TRUE(scan_writer) << run.text();
  EXPECT_EQ(filter.terminate(10.0), 0);
  EXPECT_EQ(laser.terminate(10.0), 0);
  emulator.terminate(10.0);
}

}  // namespace
}  // namespace pasillo
