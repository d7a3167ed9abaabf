// The runtime swap of navigators on the secure profile: two real
// pasillo-navigator processes (identities navigator and navigator_ground,
// strengths 20 and 10) steer from scans the test publishes as `filter`; the
// test reads rt/yaw_cmd as `observer` (an exclusive-ownership reader, like the
// gateway's) and selects navigators on rt/nav_select as `operator`. Fast DDS
// 2.9.1 ignores a running writer's strength change under DDS Security, so the
// navigator re-creates its writer with the new strength: a selection must
// hand rt/yaw_cmd over, and back.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/conversions.hpp"
#include "pasillo/msg/NavigatorSelectPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/kit/child_process.hpp"
#include "tests/security/security_material.hpp"
#include "tests/security/test_participant.hpp"
#include "tests/support/scene.hpp"

namespace pasillo {
namespace {

using sectest::TestParticipant;
using Clock = std::chrono::steady_clock;

sensor_msgs::msg::LaserScan corridor_scan() {
  sensor_msgs::msg::LaserScan msg;
  msg.header().frame_id("laser");
  msg.angle_min(static_cast<float>(test::kUrgAngleMin));
  msg.angle_increment(static_cast<float>(test::kUrgIncrement));
  msg.angle_max(msg.angle_min() + 681.0f * msg.angle_increment());
  msg.time_increment(0.1f / 1024.0f);
  msg.scan_time(0.1f);
  msg.range_min(test::kUrgRangeMin);
  msg.range_max(test::kUrgRangeMax);
  msg.ranges(test::corridor(2.0).scan());
  return msg;
}

TEST(SecureSelect, NavSelectHandsRtYawCmdOverAndBack) {
  kit::ShmGuard shm;
  const sectest::Material material = sectest::material();
  const int domain = kit::fresh_domain_id();
  TestParticipant filter(domain, "filter", material.genuine);
  TestParticipant observer(domain, "observer", material.genuine);
  TestParticipant operator_(domain, "operator", material.genuine);
  auto yaw = observer.sample<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
  auto* scans =
      filter.writer<sensor_msgs::msg::LaserScanPubSubType>("rt/scan_filtered", "sensor_data");
  auto* select =
      operator_.writer<pasillo::msg::NavigatorSelectPubSubType>("rt/nav_select", "select");

  const std::vector<std::string> env = sectest::secure_env(domain, material.genuine);
  kit::ChildProcess nav_main({PASILLO_NAVIGATOR, "--id", "nav_main", "--strength", "20"}, env);
  kit::ChildProcess nav_ground({PASILLO_NAVIGATOR, "--id", "nav_ground", "--strength", "10",
                                "--identity", "navigator_ground"},
                               env);
  auto logs = [&] {
    return "--- nav_main\n" + nav_main.stderr_text() + "--- nav_ground\n" +
           nav_ground.stderr_text();
  };

  std::atomic<bool> stop{false};
  std::thread scan_thread([&] {
    sensor_msgs::msg::LaserScan scan = corridor_scan();
    while (!stop) {
      scan.header().stamp(dds::now_time());
      scans->write(scan);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  auto last_source = [&] {
    auto m = yaw->last();
    return m ? m->source() : std::string();
  };
  auto select_navigator = [&](const std::string& target) {
    pasillo::msg::NavigatorSelect s;
    s.target(target);
    s.method(255);  // not a method code: keep the method
    s.active(true);
    s.strength(-1);
    select->write(s);
  };
  auto wait_owner = [&](const std::string& source, double timeout_s) {
    const Clock::time_point t0 = Clock::now();
    const size_t seen = yaw->count();
    const bool ok = kit::wait_until(
        [&] { return yaw->count() > seen + 3 && last_source() == source; }, timeout_s);
    return ok ? std::chrono::duration<double>(Clock::now() - t0).count() : -1.0;
  };

  // The stronger navigator owns rt/yaw_cmd at start.
  EXPECT_GT(wait_owner("nav_main", 60.0), 0.0) << logs();
  // Select the ground navigator: it takes over (strength 1000), and only it is heard.
  ASSERT_TRUE(kit::wait_until([&] { return select->matched() >= 2; }, 30.0)) << logs();
  select_navigator("nav_ground");
  const double to_ground_s = wait_owner("nav_ground", 20.0);
  EXPECT_GT(to_ground_s, 0.0) << "nav select did not hand rt/yaw_cmd over\n" << logs();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const size_t before = yaw->count();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const auto samples = yaw->samples();
  for (size_t i = before; i < samples.size(); ++i) {
    EXPECT_EQ(samples[i].source(), "nav_ground") << "the deselected navigator still owns";
  }
  // And back.
  select_navigator("nav_main");
  const double to_main_s = wait_owner("nav_main", 20.0);
  EXPECT_GT(to_main_s, 0.0) << logs();
  std::printf(
      "[ figures  ] secure: nav select -> owner nav_ground after %.2f s, back to "
      "nav_main after %.2f s\n",
      to_ground_s, to_main_s);

  stop = true;
  scan_thread.join();
  EXPECT_EQ(nav_main.terminate(), 0) << logs();
  EXPECT_EQ(nav_ground.terminate(), 0) << logs();
}

}  // namespace
}  // namespace pasillo
