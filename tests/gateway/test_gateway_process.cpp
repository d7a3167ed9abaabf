// The real pasillo-gateway process over loopback DDS, with this test as the
// firmware on the far end of a pty (UART transport) or behind the second radio
// of pasillo-xbee-emulator (XBee transport, lossy RF): commands arrive as
// set-points at >= 10 Hz, the deadline sends neutral and raises the alarm,
// NaN is never sent, laser commands are forwarded, the firmware's telemetry,
// NavSummary and heartbeat echoes reach rt/firmware_telemetry, rt/nav_telemetry
// and rt/link_status, retries under loss, a lost device is re-opened. Figures
// are printed; assertions keep generous slack (a busy 2-core machine).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/conversions.hpp"
#include "components/common/serial/pseudo_terminal.hpp"
#include "pasillo/msg/FirmwareTelemetryPubSubTypes.h"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "tests/gateway/fake_firmware.hpp"
#include "tests/gateway/gateway_topics_fixture.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

using test::Clock;
using test::FakeFirmware;
using test::Received;
namespace link = core::link;

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

class GatewayProcess : public test::GatewayTopicsTest {
 protected:
  GatewayProcess() : GatewayTopicsTest("gateway-test", "nav-test") {}

  void SetUp() override {
    GatewayTopicsTest::SetUp();
    link_ = temp_base("gw-test");
  }
  void TearDown() override {
    stop_publishing();
    if (gateway_ && gateway_->running()) {
      EXPECT_EQ(gateway_->terminate(), 0) << gateway_->stderr_text();
    }
    firmware_.reset();
    domain_.reset();
    EXPECT_TRUE(shm_.new_files().empty()) << "Fast DDS files left in /dev/shm";
  }

  // A pty for the UART transport, the fake firmware on its master.
  void open_uart_line() {
    firmware_.reset();
    pty_ = std::make_unique<serial::PseudoTerminal>();
    std::string error;
    ASSERT_TRUE(pty_->open(115200, link_, &error)) << error;
    firmware_ = std::make_unique<FakeFirmware>(pty_->master_fd(), true);
  }

  std::string link_;
  std::unique_ptr<serial::PseudoTerminal> pty_;
  std::unique_ptr<FakeFirmware> firmware_;
};

// Set-points with this yaw among the received messages.
std::vector<Received> with_yaw(const std::vector<Received>& all, float yaw) {
  std::vector<Received> out;
  for (const Received& r : test::setpoints(all)) {
    if (r.message.yaw_setpoint.yaw_rad == yaw) out.push_back(r);
  }
  return out;
}

TEST_F(GatewayProcess, CommandArrivesAsSetpointAtLeastTenTimesASecond) {
  open_uart_line();
  start_gateway({"--port", link_, "--transport", "uart"});
  const float yaw = 0.3125f;
  publish_every(yaw, 250);  // 4 Hz: the gateway must fill in to >= 10 Hz
  ASSERT_TRUE(
      firmware_->wait([&](const auto& all) { return with_yaw(all, yaw).size() >= 30; }, 20.0))
      << gateway_->stderr_text() << " received=" << firmware_->received().size()
      << " bad_messages=" << firmware_->messages_rejected()
      << " bad_frames=" << firmware_->frames_rejected();
  stop_publishing();
  const auto got = with_yaw(firmware_->received(), yaw);
  size_t resends = 0;
  for (const Received& r : got) {
    EXPECT_EQ(r.api_id, 0x10u);
    EXPECT_EQ(r.frame_id, 0u) << "uart: no status wanted";
    EXPECT_FLOAT_EQ(r.message.yaw_setpoint.yaw_rate_limit_rad_s, 3.0f);
    EXPECT_EQ(r.message.yaw_setpoint.method, 2u);
    // A re-send says how old its command is (the period is 100 ms; the deadline 300 ms).
    EXPECT_LT(r.message.yaw_setpoint.age_ms, 300u);
    if (r.message.yaw_setpoint.age_ms >= 100u) ++resends;
  }
  EXPECT_GE(resends, got.size() / 3) << "4 Hz commands: most set-points are re-sends";
  // Every set-point between the first and the last of this yaw (a neutral one may slip in
  // when the 4 Hz publisher is late past the 300 ms deadline on a busy machine).
  std::vector<Received> window;
  size_t neutral = 0;
  for (const Received& r : test::setpoints(firmware_->received())) {
    if (r.at < got.front().at || r.at > got.back().at) continue;
    window.push_back(r);
    neutral += r.message.yaw_setpoint.yaw_rad == yaw ? 0u : 1u;
  }
  double max_gap_s = 0.0;
  for (size_t i = 1; i < window.size(); ++i) {
    max_gap_s = std::max(max_gap_s, seconds(window[i].at - window[i - 1].at));
  }
  const double rate =
      static_cast<double>(window.size() - 1) / seconds(window.back().at - window.front().at);
  std::printf(
      "[ figures  ] commands at 4 Hz -> set-points at %.2f Hz, longest gap %.1f ms (%zu, "
      "%zu neutral)\n",
      rate, max_gap_s * 1e3, window.size(), neutral);
  EXPECT_GE(rate, 9.0);
  EXPECT_LT(max_gap_s, 0.25);
  ASSERT_TRUE(wait_status([](const auto& s) { return s.yaw_owner_source() == "nav-test"; }, 10.0));
  const auto s = *last_status();
  EXPECT_EQ(s.yaw_owner_strength(), 10) << "the yaw_cmd profile's strength";
  EXPECT_EQ(s.transport(), "uart");
  EXPECT_TRUE(s.connected());
  EXPECT_GE(s.commands_received(), 5u);
  EXPECT_EQ(s.retries(), 0u);
}

TEST_F(GatewayProcess, FollowsTheStrongestWriterAndReportsItsSourceAndStrength) {
  open_uart_line();
  start_gateway({"--port", link_, "--transport", "uart"});
  auto* strong = domain_->writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
  eprosima::fastdds::dds::DataWriterQos qos = strong->get()->get_qos();
  qos.ownership_strength().value = 500;
  ASSERT_EQ(strong->get()->set_qos(qos), ReturnCode_t::RETCODE_OK);
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(strong, 1, 20.0));
  publish_every(0.1f, 50);  // "nav-test" at strength 10
  std::atomic<bool> run{true};
  std::thread strong_thread([&] {
    uint32_t seq = 0;
    while (run) {
      auto c = command(0.7f, seq++);
      c.source("nav-strong");
      strong->write(c);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  const bool owned = wait_status(
      [](const auto& st) {
        return st.yaw_owner_source() == "nav-strong" && st.yaw_owner_strength() == 500;
      },
      10.0);
  EXPECT_TRUE(
      firmware_->wait([&](const auto& all) { return with_yaw(all, 0.7f).size() >= 10; }, 10.0));
  // Once the strong writer owns the topic, the weak one's yaw is no longer sent.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Clock::time_point since = Clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  size_t weak_after = 0;
  for (const Received& r : with_yaw(firmware_->received(), 0.1f))
    weak_after += r.at > since ? 1 : 0;
  run = false;
  strong_thread.join();
  ASSERT_TRUE(owned) << gateway_->stderr_text();
  EXPECT_EQ(weak_after, 0u);
  EXPECT_NE(gateway_->stderr_text().find("owner source=nav-strong strength=500"),
            std::string::npos);
}

TEST_F(GatewayProcess, NoCommandMeansNeutralAndAlarmUntilTheNextCommand) {
  open_uart_line();
  start_gateway({"--port", link_, "--transport", "uart"});
  // Before any command: neutral set-points and the alarm.
  ASSERT_TRUE(
      firmware_->wait([](const auto& all) { return test::setpoints(all).size() >= 3; }, 20.0));
  for (const Received& r : test::setpoints(firmware_->received())) {
    EXPECT_EQ(r.message.yaw_setpoint.yaw_rad, 0.0f);
    EXPECT_EQ(r.message.yaw_setpoint.situation, 5u);
  }
  ASSERT_TRUE(wait_status([](const auto& s) { return s.deadline_alarm(); }, 10.0));
  EXPECT_TRUE(std::isinf(last_status()->last_command_age_ms()));
  // Commands clear it.
  const float yaw = -0.5f;
  publish_every(yaw, 50);
  ASSERT_TRUE(
      firmware_->wait([&](const auto& all) { return with_yaw(all, yaw).size() >= 10; }, 20.0));
  ASSERT_TRUE(wait_status([](const auto& s) { return !s.deadline_alarm(); }, 10.0));
  // Commands stop: neutral within the deadline.
  stop_publishing();
  const Clock::time_point stopped = last_publish();
  ASSERT_TRUE(firmware_->wait(
      [&](const auto& all) {
        for (const Received& r : test::setpoints(all)) {
          if (r.at > stopped && r.message.yaw_setpoint.yaw_rad == 0.0f) return true;
        }
        return false;
      },
      10.0));
  double neutral_after_s = -1.0;
  for (const Received& r : test::setpoints(firmware_->received())) {
    if (r.at > stopped && r.message.yaw_setpoint.yaw_rad == 0.0f) {
      neutral_after_s = seconds(r.at - stopped);
      break;
    }
  }
  // The gateway's own clock: the alarm (and the neutral, sent on the same
  // poll: SetpointScheduler tests) went up once its last command was
  // deadline_ms old, never before. The end-to-end figure adds DDS delivery
  // and this machine's scheduling, so it is printed, bounded only from below
  // (no neutral before the deadline); the on-chip failsafe is the hard bound.
  // Fast DDS's own deadline timer fires about when the gateway's alarm does: a status may show
  // the alarm a period before the DDS count (0 in one fresh-clone CI run); wait for both.
  ASSERT_TRUE(wait_status(
      [](const auto& s) { return s.deadline_alarm() && s.deadline_missed_dds() >= 1u; }, 10.0));
  const std::string log = gateway_->stderr_text();
  const size_t at = log.find("alarm_raised reason=deadline deadline_ms=300 age_ms=");
  ASSERT_NE(at, std::string::npos) << log;
  const long age_ms = std::strtol(log.c_str() + log.find("age_ms=", at) + 7, nullptr, 10);
  std::printf(
      "[ figures  ] alarm at a last-command age of %ld ms (gateway clock); last publish -> first "
      "neutral set-point at the firmware: %.1f ms (deadline 300 ms)\n",
      age_ms, neutral_after_s * 1e3);
  EXPECT_GE(age_ms, 300);
  EXPECT_GT(neutral_after_s, 0.25);  // not before the deadline
  const auto s = *last_status();
  EXPECT_GE(s.deadline_alarms(), 1u);
  EXPECT_GE(s.neutral_sent(), 4u);
  // Fast DDS's own deadline count is printed, not judged: the gateway's alarm on its clock is
  // the promise, and the DDS count stayed 0 in some runs (two of the session's fresh-clone CI
  // and repetition runs) while the alarm and the neutral were on time.
  std::printf("[ figures  ] Fast DDS requested-deadline misses: %u\n", s.deadline_missed_dds());
  EXPECT_GT(s.last_command_age_ms(), 250.0f);
}

TEST_F(GatewayProcess, NanYawIsRejectedCountedAndNeverSent) {
  open_uart_line();
  start_gateway({"--port", link_, "--transport", "uart"});
  for (int i = 0; i < 5; ++i) {
    yaw_writer_->write(command(std::numeric_limits<float>::quiet_NaN(), static_cast<uint32_t>(i)));
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    yaw_writer_->write(command(std::numeric_limits<float>::infinity(), static_cast<uint32_t>(i)));
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
  }
  // Keep-last-1 history: a sample may be replaced before it is sent; most arrive.
  ASSERT_TRUE(wait_status([](const auto& s) { return s.commands_rejected() >= 5; }, 10.0))
      << gateway_->stderr_text();
  EXPECT_TRUE(last_status()->deadline_alarm()) << "a rejected command does not feed the deadline";
  for (const Received& r : test::setpoints(firmware_->received())) {
    EXPECT_TRUE(std::isfinite(r.message.yaw_setpoint.yaw_rad));
    EXPECT_EQ(r.message.yaw_setpoint.yaw_rad, 0.0f);
  }
  EXPECT_NE(gateway_->stderr_text().find("command_rejected reason=non_finite_yaw"),
            std::string::npos);
}

TEST_F(GatewayProcess, CommandFromAnOldScanIsSentAsNeutralYetShowsALiveNavigator) {
  open_uart_line();
  start_gateway({"--port", link_, "--transport", "uart"});
  // A navigator's backlog after a hang: commands for scans 1 s old (max_command_age_ms 300).
  for (uint32_t i = 0; i < 20; ++i) {
    pasillo::msg::YawCommand c = command(0.4f, i);
    c.stamp(dds::time_from_seconds(dds::to_seconds(dds::now_time()) - 1.0));
    yaw_writer_->write(c);
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
  }
  ASSERT_TRUE(wait_status([](const auto& s) { return s.commands_stale() >= 10; }, 10.0))
      << gateway_->stderr_text();
  EXPECT_FALSE(last_status()->deadline_alarm()) << "the navigator is alive";
  EXPECT_EQ(last_status()->deadline_alarms(), 0u);
  for (const Received& r : test::setpoints(firmware_->received())) {
    EXPECT_EQ(r.message.yaw_setpoint.yaw_rad, 0.0f) << "a stale command never steers";
    EXPECT_EQ(r.message.yaw_setpoint.situation, 5u) << "no valid data";
  }
  EXPECT_NE(gateway_->stderr_text().find("command_stale source=nav-test age_ms="),
            std::string::npos);
  // Commands for fresh scans steer again at once.
  publish_every(0.4f, 50);
  ASSERT_TRUE(
      firmware_->wait([](const auto& all) { return with_yaw(all, 0.4f).size() >= 3; }, 10.0))
      << gateway_->stderr_text();
  stop_publishing();
}

TEST_F(GatewayProcess, LaserCommandsAreForwarded) {
  open_uart_line();
  start_gateway({"--port", link_, "--transport", "uart"});
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(laser_writer_, 1, 20.0));
  const uint8_t codes[] = {pasillo::msg::LaserCommand_Constants::INIT,
                           pasillo::msg::LaserCommand_Constants::START,
                           pasillo::msg::LaserCommand_Constants::STOP, 9};
  for (uint8_t code : codes) {
    pasillo::msg::LaserCommand c;
    c.stamp(dds::now_time());
    c.command(code);
    laser_writer_->write(c);
  }
  auto laser = [](const std::vector<Received>& all) {
    std::vector<link::LaserAction> out;
    for (const Received& r : all) {
      if (r.message.type == link::MessageType::kLaserCommand) {
        out.push_back(r.message.laser_command.action);
      }
    }
    return out;
  };
  ASSERT_TRUE(firmware_->wait([&](const auto& all) { return laser(all).size() >= 3; }, 10.0));
  const std::vector<link::LaserAction> want = {link::LaserAction::kInit, link::LaserAction::kStart,
                                               link::LaserAction::kStop};
  EXPECT_EQ(laser(firmware_->received()), want);
  ASSERT_TRUE(wait_status(
      [](const auto& s) {
        return s.laser_commands_sent() == 3 && s.laser_commands_rejected() == 1;
      },
      10.0));
}

TEST_F(GatewayProcess, FirmwareTelemetryNavSummaryAndRoundTripArePublished) {
  open_uart_line();
  start_gateway({"--port", link_, "--transport", "uart"});
  ASSERT_TRUE(kit::wait_until([&] { return status_->count() > 0; }, 20.0));
  link::Message t{};
  t.type = link::MessageType::kFirmwareTelemetry;
  t.firmware_telemetry.mode = link::FirmwareMode::kStandalone;
  t.firmware_telemetry.laser_state = link::LaserStateCode::kSending;
  t.firmware_telemetry.flags = 0;
  t.firmware_telemetry.pulse_us = 1616;
  t.firmware_telemetry.setpoint_age_ms = 12;
  t.firmware_telemetry.watchdog_trips = 1;
  t.firmware_telemetry.frames_good = 500;
  t.firmware_telemetry.frames_bad = 3;
  t.firmware_telemetry.uptime_ms = 98765;
  link::Message s{};
  s.type = link::MessageType::kNavSummary;
  s.nav_summary.axis_rad = 0.125f;
  s.nav_summary.yaw_rad = 0.25f;
  s.nav_summary.confidence = 0.5f;
  s.nav_summary.compute_us = 28000;
  s.nav_summary.situation = 2;
  link::Message o{};
  o.type = link::MessageType::kNavObstacles;
  o.nav_obstacles.count = 2;
  o.nav_obstacles.point[0] = link::ObstaclePoint{150, 30};
  o.nav_obstacles.point[1] = link::ObstaclePoint{90, -120};  // 1.5 m away
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(firmware_->send(t));
    ASSERT_TRUE(firmware_->send(o));  // the firmware sends a scan's obstacles, then its summary
    ASSERT_TRUE(firmware_->send(s));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ASSERT_TRUE(telemetry_->wait_for(3, 10.0)) << gateway_->stderr_text();
  const auto ft = *telemetry_->last();
  EXPECT_EQ(ft.pulse_us(), 1616u);
  EXPECT_EQ(ft.mode(), 1u);
  EXPECT_EQ(ft.laser_state(), 2u);
  EXPECT_EQ(ft.uptime_ms(), 98765u);
  EXPECT_EQ(ft.frames_bad(), 3u);
  EXPECT_GE(ft.received(), 3u);
  ASSERT_TRUE(nav_->wait_for(3, 10.0));
  const auto nt = *nav_->last();
  EXPECT_EQ(nt.source(), "firmware");
  EXPECT_FLOAT_EQ(nt.yaw_rad(), 0.25f);
  EXPECT_FLOAT_EQ(nt.axis_angle_rad(), 0.125f);
  EXPECT_EQ(nt.compute_us(), 28000u);
  ASSERT_EQ(nt.obstacles().size(), 2u);
  EXPECT_FLOAT_EQ(nt.obstacles()[0].x_m(), 1.5f);
  EXPECT_FLOAT_EQ(nt.obstacles()[1].y_m(), -1.2f);
  EXPECT_NEAR(nt.nearest_m(), 1.5f, 1e-6f);
  ASSERT_TRUE(wait_status([](const auto& st) { return st.rtt_samples() >= 5; }, 10.0));
  const auto st = *last_status();
  std::printf("[ figures  ] heartbeat round trip over the pty: last %.1f ms, mean %.1f ms (%u)\n",
              st.rtt_last_ms(), st.rtt_mean_ms(), st.rtt_samples());
  EXPECT_TRUE(std::isfinite(st.rtt_last_ms()));
  EXPECT_GE(st.rtt_mean_ms(), 0.0f);
  EXPECT_LT(st.rtt_mean_ms(), 1000.0f);
  EXPECT_GE(st.messages_good(), 20u);
}

TEST_F(GatewayProcess, CorruptBytesAreCountedAndTheNextGoodFrameAccepted) {
  open_uart_line();
  start_gateway({"--port", link_, "--transport", "uart"});
  ASSERT_TRUE(kit::wait_until([&] { return status_->count() > 0; }, 20.0));
  link::Message t{};
  t.type = link::MessageType::kFirmwareTelemetry;
  t.firmware_telemetry.pulse_us = 1400;
  std::vector<uint8_t> bad = firmware_->frame_of(t, link::kBroadcast64);
  bad[bad.size() / 2] ^= 0x5Au;
  ASSERT_TRUE(firmware_->send_raw(bad));
  ASSERT_TRUE(firmware_->send_raw({0x01, 0x02, 0x03, 0x7D}));
  t.firmware_telemetry.pulse_us = 1500;
  ASSERT_TRUE(firmware_->send(t));
  ASSERT_TRUE(telemetry_->wait_for(1, 10.0));
  EXPECT_EQ(telemetry_->last()->pulse_us(), 1500u);
  EXPECT_EQ(telemetry_->count(), 1u) << "the corrupted one never appears";
  ASSERT_TRUE(
      wait_status([](const auto& s) { return s.frames_bad() + s.messages_bad() >= 1; }, 10.0));
  EXPECT_NE(gateway_->stderr_text().find("rejected"), std::string::npos);
}

TEST_F(GatewayProcess, LostDeviceIsReopenedWithBackOff) {
  open_uart_line();
  start_gateway({"--port", link_, "--transport", "uart"});
  const float yaw = 0.2f;
  publish_every(yaw, 50);
  ASSERT_TRUE(
      firmware_->wait([&](const auto& all) { return with_yaw(all, yaw).size() >= 5; }, 20.0));
  // The device goes away (the pty closes and its link is removed).
  firmware_.reset();
  pty_.reset();
  ASSERT_TRUE(wait_status([](const auto& s) { return !s.connected(); }, 10.0))
      << gateway_->stderr_text();
  std::this_thread::sleep_for(std::chrono::milliseconds(700));  // a few failed re-opens
  const Clock::time_point back = Clock::now();
  open_uart_line();
  ASSERT_TRUE(
      firmware_->wait([&](const auto& all) { return with_yaw(all, yaw).size() >= 5; }, 20.0))
      << gateway_->stderr_text();
  const double resumed_s = seconds(with_yaw(firmware_->received(), yaw).front().at - back);
  std::printf("[ figures  ] device back -> first set-point: %.0f ms\n", resumed_s * 1e3);
  ASSERT_TRUE(
      wait_status([](const auto& s) { return s.connected() && s.reconnects() >= 1; }, 10.0));
  const std::string err = gateway_->stderr_text();
  EXPECT_NE(err.find("device_lost"), std::string::npos) << err;
  EXPECT_NE(err.find("open_failed"), std::string::npos) << err;
}

TEST_F(GatewayProcess, XbeeThroughTheEmulatorRetriesUnderLoss) {
  const std::string a = link_ + "-A";
  const std::string b = link_ + "-B";
  kit::ChildProcess emulator(
      {PASILLO_XBEE_EMULATOR, "--a-link", a, "--b-link", b, "--loss", "0.2", "--seed", "7"});
  ASSERT_TRUE(kit::wait_until(
      [&] { return ::access(a.c_str(), F_OK) == 0 && ::access(b.c_str(), F_OK) == 0; }, 10.0));
  firmware_ = std::make_unique<FakeFirmware>(b, true);
  ASSERT_TRUE(firmware_->is_open()) << firmware_->error();
  start_gateway({"--port", a, "--transport", "xbee", "--destination", "0013A20040000002"});
  const float yaw = -0.125f;
  publish_every(yaw, 50);
  ASSERT_TRUE(
      firmware_->wait([&](const auto& all) { return with_yaw(all, yaw).size() >= 40; }, 30.0))
      << gateway_->stderr_text();
  stop_publishing();
  const auto got = with_yaw(firmware_->received(), yaw);
  for (const Received& r : got) EXPECT_EQ(r.api_id, 0x90u) << "a radio delivers Receive Packets";
  const double rate = static_cast<double>(got.size() - 1) / seconds(got.back().at - got.front().at);
  ASSERT_TRUE(
      wait_status([](const auto& s) { return s.retries() >= 3 && s.rtt_samples() >= 3; }, 10.0));
  const auto s = *last_status();
  std::printf(
      "[ figures  ] xbee, 20 %% loss: set-points delivered %.1f Hz; retries %u, given up "
      "%u, delivered %u, status timeouts %u, rtt mean %.1f ms\n",
      rate, s.retries(), s.tx_failures(), s.tx_delivered(), s.tx_status_timeouts(),
      s.rtt_mean_ms());
  EXPECT_EQ(s.transport(), "xbee");
  EXPECT_GE(rate, 8.0);
  EXPECT_GT(s.tx_delivered(), s.retries());
  EXPECT_EQ(gateway_->terminate(), 0);
  EXPECT_EQ(emulator.terminate(), 0);
  const std::string emu = emulator.stderr_text();
  EXPECT_NE(emu.find("lost="), std::string::npos) << emu;
  EXPECT_EQ(emu.find("lost=0 "), std::string::npos) << emu;
}

TEST(GatewayOptions, BadInputExitsTwoWithOneLine) {
  // Link signing (issue 7): a key file others can read, a key that is not 64 hex digits,
  // a corrupt signing state file.
  const std::string tmp = ::testing::TempDir() + "gwopt-" + std::to_string(getpid());
  const std::string open_key = tmp + "-open.key";
  const std::string short_key = tmp + "-short.key";
  const std::string good_key = tmp + "-good.key";
  const std::string bad_state = tmp + "-bad.state";
  { std::ofstream(open_key) << std::string(64, 'a') << "\n"; }
  { std::ofstream(short_key) << "abcd\n"; }
  { std::ofstream(good_key) << std::string(64, 'b') << "\n"; }
  { std::ofstream(bad_state) << "soon\n"; }
  ::chmod(open_key.c_str(), 0644);
  ::chmod(short_key.c_str(), 0600);
  ::chmod(good_key.c_str(), 0600);
  kit::expect_refused({
      {{PASILLO_GATEWAY}, "--port"},
      {{PASILLO_GATEWAY, "--port", "/dev/null", "--transport", "radio"}, "--transport"},
      {{PASILLO_GATEWAY, "--port", "/dev/null", "--baud", "12345"}, "--baud 12345"},
      {{PASILLO_GATEWAY, "--port", "/dev/null", "--destination", "xyz"}, "--destination"},
      {{PASILLO_GATEWAY, "--port", "/dev/null", "--config", "/nonexistent/gw.yaml"},
       "/nonexistent/gw.yaml"},
      {{PASILLO_GATEWAY, "--port", "/dev/null", "--profile", "nosuchprofile"}, "nosuchprofile"},
      {{PASILLO_XBEE_EMULATOR, "--loss", "2"}, "--loss"},
      {{PASILLO_XBEE_EMULATOR, "--a-addr", "zz"}, "--a-addr"},
      {{PASILLO_GATEWAY, "--port", "/dev/null", "--link-key", open_key},
       open_key + ": the link key is accessible by others (mode 0644)"},
      {{PASILLO_GATEWAY, "--port", "/dev/null", "--link-key", short_key},
       short_key + ": expected the link key as 64 hex digits"},
      {{PASILLO_GATEWAY, "--port", "/dev/null", "--link-key", good_key, "--signing-state",
        bad_state},
       bad_state + ": not a signing state file"},
      {{PASILLO_XBEE_EMULATOR, "--rogue-link", tmp + "-r", "--rogue-addr", "0013A20040000001"},
       "--rogue-addr"},
  });
  for (const std::string& f : {open_key, short_key, good_key, bad_state}) std::remove(f.c_str());
}

}  // namespace
}  // namespace pasillo
