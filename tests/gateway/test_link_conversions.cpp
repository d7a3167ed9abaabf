// IDL <-> link message conversions (components/common/dds/link_conversions)
// and the gateway's settings (defaults valid, deploy/config/gateway.yaml equal
// to them, every error one line naming the key).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "components/common/config/config.hpp"
#include "components/common/dds/link_conversions.hpp"
#include "core/link/neutral_setpoint.hpp"
#include "gateway/gateway_config.hpp"

namespace pasillo {
namespace {

pasillo::msg::YawCommand command(float yaw) {
  pasillo::msg::YawCommand c;
  c.stamp().sec(1700000000);
  c.stamp().nanosec(250000000);
  c.yaw_rad(yaw);
  c.yaw_rate_limit_rad_s(3.0f);
  c.method(2);
  c.situation(2);
  c.source("nav-a");
  return c;
}

TEST(LinkConversions, YawCommandToSetpoint) {
  core::link::YawSetpoint sp{};
  ASSERT_EQ(dds::to_yaw_setpoint(command(-0.4f), &sp), dds::YawCheck::kOk);
  EXPECT_FLOAT_EQ(sp.yaw_rad, -0.4f);
  EXPECT_FLOAT_EQ(sp.yaw_rate_limit_rad_s, 3.0f);
  EXPECT_EQ(sp.method, 2u);
  EXPECT_EQ(sp.situation, 2u);
  const uint64_t ms = 1700000000ull * 1000ull + 250ull;
  EXPECT_EQ(sp.stamp_ms, static_cast<uint32_t>(ms & 0xFFFFFFFFull));
}

TEST(LinkConversions, NonFiniteOrUnknownCodesAreRejectedAndNothingWritten) {
  core::link::YawSetpoint sp{};
  sp.yaw_rad = 9.0f;
  EXPECT_EQ(dds::to_yaw_setpoint(command(std::numeric_limits<float>::quiet_NaN()), &sp),
            dds::YawCheck::kNonFiniteYaw);
  EXPECT_EQ(dds::to_yaw_setpoint(command(std::numeric_limits<float>::infinity()), &sp),
            dds::YawCheck::kNonFiniteYaw);
  auto c = command(0.1f);
  c.yaw_rate_limit_rad_s(std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(dds::to_yaw_setpoint(c, &sp), dds::YawCheck::kNonFiniteRate);
  c = command(0.1f);
  c.situation(6);
  EXPECT_EQ(dds::to_yaw_setpoint(c, &sp), dds::YawCheck::kBadSituation);
  c = command(0.1f);
  c.method(3);
  EXPECT_EQ(dds::to_yaw_setpoint(c, &sp), dds::YawCheck::kBadMethod);
  EXPECT_EQ(sp.yaw_rad, 9.0f);
  EXPECT_STREQ(dds::yaw_check_name(dds::YawCheck::kNonFiniteYaw), "non_finite_yaw");
}

TEST(LinkConversions, NeutralSetpoint) {
  const core::link::YawSetpoint n = core::link::neutral_setpoint(77);
  EXPECT_EQ(n.yaw_rad, 0.0f);
  EXPECT_EQ(n.yaw_rate_limit_rad_s, 0.0f);
  EXPECT_EQ(n.situation, pasillo::msg::YawCommand_Constants::SITUATION_NO_VALID_DATA);
  EXPECT_EQ(n.stamp_ms, 77u);
  EXPECT_EQ(n.method, pasillo::msg::YawCommand_Constants::METHOD_AXIS);
}

TEST(LinkConversions, LinkStatusFromSessionAndNode) {
  gateway::GatewayConfig config;
  config.device = "/dev/fake";
  std::vector<uint8_t> wire;
  gateway::LinkSession session(
      config, 1,
      [&](const uint8_t* d, size_t n) {
        wire.insert(wire.end(), d, d + n);
        return true;
      },
      gateway::LinkHandlers{});
  session.set_connected(true);
  session.tick(1, 500);  // a neutral set-point and the first heartbeat
  dds::LinkNodeStatus node;
  node.transport = "xbee";
  node.device = config.device;
  node.connected = true;
  node.reconnects = 3;
  node.commands_received = 7;
  node.commands_rejected = 2;
  node.laser_commands_rejected = 1;
  node.owner_source = "nav-a";
  node.owner_strength = 1000;
  node.deadline_missed_dds = 4;
  builtin_interfaces::msg::Time stamp;
  stamp.sec(12);
  pasillo::msg::LinkStatus m;
  dds::to_link_status(session, node, 5, stamp, &m);
  EXPECT_EQ(m.stamp().sec(), 12);
  EXPECT_EQ(m.transport(), "xbee");
  EXPECT_EQ(m.device(), "/dev/fake");
  EXPECT_TRUE(m.connected());
  EXPECT_EQ(m.reconnects(), 3u);
  EXPECT_EQ(m.frames_sent(), 2u);
  EXPECT_EQ(m.setpoints_sent(), 1u);
  EXPECT_EQ(m.neutral_sent(), 1u);
  EXPECT_EQ(m.heartbeats_sent(), 1u);
  EXPECT_EQ(m.frames_bad(), 0u);
  EXPECT_EQ(m.messages_bad(), 0u);
  EXPECT_EQ(m.commands_received(), 7u);
  EXPECT_EQ(m.commands_rejected(), 2u);
  EXPECT_EQ(m.laser_commands_rejected(), 1u);
  EXPECT_EQ(m.yaw_owner_source(), "nav-a");
  EXPECT_EQ(m.yaw_owner_strength(), 1000);
  EXPECT_EQ(m.deadline_missed_dds(), 4u);
  EXPECT_TRUE(m.deadline_alarm());  // a session starts in alarm
  EXPECT_TRUE(std::isnan(m.rtt_last_ms()));
  EXPECT_TRUE(std::isnan(m.rtt_mean_ms()));
  EXPECT_EQ(m.rtt_samples(), 0u);
  EXPECT_TRUE(std::isinf(m.last_command_age_ms()));

  // A command clears the alarm and starts the age; garbage bytes are counted by reason.
  session.on_yaw_command(core::link::YawSetpoint{0.5f, 1.0f, 9, 0, 2, 0}, 10);
  session.tick(10, 510);
  const uint8_t garbage[] = {0x01, 0x02, 0x03};
  session.on_bytes(garbage, sizeof(garbage), 20);
  dds::to_link_status(session, node, 60, stamp, &m);
  EXPECT_FALSE(m.deadline_alarm());
  EXPECT_EQ(m.setpoints_sent(), 2u);
  EXPECT_EQ(m.neutral_sent(), 1u);
  EXPECT_FLOAT_EQ(m.last_command_age_ms(), 50.0f);
  EXPECT_EQ(m.frames_bad(), session.frame_stats().total_rejected());
  EXPECT_EQ(m.frames_rejected_garbage(),
            session.frame_stats().rejected[static_cast<size_t>(core::link::FrameReject::kGarbage)]);
}

TEST(LinkConversions, LaserCommands) {
  pasillo::msg::LaserCommand c;
  core::link::LaserCommand out{};
  c.command(pasillo::msg::LaserCommand_Constants::INIT);
  ASSERT_TRUE(dds::to_link_laser_command(c, &out));
  EXPECT_EQ(out.action, core::link::LaserAction::kInit);
  c.command(pasillo::msg::LaserCommand_Constants::START);
  ASSERT_TRUE(dds::to_link_laser_command(c, &out));
  EXPECT_EQ(out.action, core::link::LaserAction::kStart);
  c.command(pasillo::msg::LaserCommand_Constants::STOP);
  ASSERT_TRUE(dds::to_link_laser_command(c, &out));
  EXPECT_EQ(out.action, core::link::LaserAction::kStop);
  c.command(0);
  EXPECT_FALSE(dds::to_link_laser_command(c, &out));
  c.command(4);
  EXPECT_FALSE(dds::to_link_laser_command(c, &out));
}

TEST(LinkConversions, FirmwareTelemetryEveryField) {
  core::link::FirmwareTelemetry t{};
  t.mode = core::link::FirmwareMode::kStandalone;
  t.laser_state = core::link::LaserStateCode::kSending;
  t.flags = core::link::kTelemetryFailsafe | core::link::kTelemetryBadState;
  t.pulse_us = 1234;
  t.setpoint_age_ms = 65535;
  t.watchdog_trips = 9;
  t.frames_good = 100000;
  t.frames_bad = 17;
  t.uptime_ms = 4000000000u;
  builtin_interfaces::msg::Time at;
  at.sec(5);
  pasillo::msg::FirmwareTelemetry m;
  dds::to_firmware_telemetry(t, 321, at, 40, 2, &m);
  EXPECT_EQ(m.stamp().sec(), 5);
  EXPECT_EQ(m.mode(), 1u);
  EXPECT_EQ(m.laser_state(), 2u);
  EXPECT_EQ(m.flags(), 3u);
  EXPECT_TRUE(m.failsafe());
  EXPECT_EQ(m.pulse_us(), 1234u);
  EXPECT_EQ(m.setpoint_age_ms(), 65535u);
  EXPECT_EQ(m.watchdog_trips(), 9u);
  EXPECT_EQ(m.frames_good(), 100000u);
  EXPECT_EQ(m.frames_bad(), 17u);
  EXPECT_EQ(m.uptime_ms(), 4000000000u);
  EXPECT_EQ(m.link_sequence(), 321u);
  EXPECT_EQ(m.received(), 40u);
  EXPECT_EQ(m.sequence_gaps(), 2u);
}

TEST(LinkConversions, NavSummaryAsNavTelemetryFromTheFirmware) {
  core::link::NavSummary s{0.25f, -0.5f, 0.75f, 28000, 2, 2};
  builtin_interfaces::msg::Time at;
  pasillo::msg::NavTelemetry m;
  m.gaps().resize(3);
  m.obstacles().resize(2);
  dds::to_nav_telemetry(s, nullptr, at, 12, &m);
  EXPECT_TRUE(m.obstacles().empty());
  EXPECT_TRUE(std::isnan(m.nearest_m()));
  EXPECT_EQ(m.source(), "firmware");
  EXPECT_EQ(m.method(), pasillo::msg::YawCommand_Constants::METHOD_ND);
  EXPECT_EQ(m.situation(), 2u);
  EXPECT_TRUE(m.axis_valid());
  EXPECT_FLOAT_EQ(m.axis_angle_rad(), 0.25f);
  EXPECT_FLOAT_EQ(m.axis_confidence(), 0.75f);
  EXPECT_FLOAT_EQ(m.yaw_rad(), -0.5f);
  EXPECT_EQ(m.compute_us(), 28000u);
  EXPECT_TRUE(m.gaps().empty());
  EXPECT_EQ(m.chosen_gap(), -1);
  EXPECT_TRUE(m.grid().values().empty());
  EXPECT_EQ(m.sequence_number(), 12u);
}

TEST(LinkConversions, NavObstaclesBecomeTheTelemetrysPointsInMetres) {
  core::link::NavSummary s{0.0f, 0.1f, 0.9f, 900, 2, 1};
  core::link::NavObstacles o{};
  o.count = 3;
  o.point[0] = core::link::ObstaclePoint{120, -40};
  o.point[1] = core::link::ObstaclePoint{-5, 250};
  o.point[2] = core::link::ObstaclePoint{80, 60};  // nearest: 1.0 m
  builtin_interfaces::msg::Time at;
  pasillo::msg::NavTelemetry m;
  dds::to_nav_telemetry(s, &o, at, 1, &m);
  EXPECT_EQ(m.method(), pasillo::msg::YawCommand_Constants::METHOD_POTENTIAL);  // as flown
  ASSERT_EQ(m.obstacles().size(), 3u);
  EXPECT_FLOAT_EQ(m.obstacles()[0].x_m(), 1.2f);
  EXPECT_FLOAT_EQ(m.obstacles()[0].y_m(), -0.4f);
  EXPECT_FLOAT_EQ(m.obstacles()[1].x_m(), -0.05f);
  EXPECT_FLOAT_EQ(m.obstacles()[1].y_m(), 2.5f);
  EXPECT_NEAR(m.nearest_m(), 1.0f, 1e-6f);
}

TEST(GatewayConfig, DefaultsAreValidAndTheDeployedFileHoldsThem) {
  gateway::GatewayConfig defaults;
  EXPECT_TRUE(defaults.validate().is_ok());
  gateway::GatewayConfig loaded;
  loaded.transport = gateway::Transport::kUart;
  loaded.deadline_ms = 1000;
  gateway::load_gateway_config(std::string(PASILLO_SOURCE_DIR) + "/deploy/config/gateway.yaml",
                               &loaded);
  EXPECT_EQ(loaded.transport, defaults.transport);
  EXPECT_EQ(loaded.baud, defaults.baud);
  EXPECT_EQ(loaded.api_mode, defaults.api_mode);
  EXPECT_EQ(loaded.destination64, defaults.destination64);
  EXPECT_EQ(loaded.max_retries, defaults.max_retries);
  EXPECT_EQ(loaded.status_timeout_ms, defaults.status_timeout_ms);
  EXPECT_EQ(loaded.setpoint_period_ms, defaults.setpoint_period_ms);
  EXPECT_EQ(loaded.heartbeat_period_ms, defaults.heartbeat_period_ms);
  EXPECT_EQ(loaded.deadline_ms, defaults.deadline_ms);
  EXPECT_EQ(loaded.status_period_ms, defaults.status_period_ms);
  EXPECT_EQ(loaded.frame_timeout_ms, defaults.frame_timeout_ms);
  EXPECT_EQ(loaded.backoff_min_ms, defaults.backoff_min_ms);
  EXPECT_EQ(loaded.backoff_max_ms, defaults.backoff_max_ms);
}

std::string load_error(const std::string& text) {
  const std::string path = ::testing::TempDir() + "gateway-config-test.yaml";
  {
    std::ofstream out(path);
    out << text;
  }
  gateway::GatewayConfig c;
  try {
    gateway::load_gateway_config(path, &c);
  } catch (const config::ConfigError& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "";
}

TEST(GatewayConfig, ErrorsNameTheKey) {
  EXPECT_NE(load_error("transport: radio\n").find("key 'transport'"), std::string::npos);
  EXPECT_NE(load_error("xbee:\n  api_mode: 3\n").find("key 'xbee.api_mode'"), std::string::npos);
  EXPECT_NE(load_error("timing:\n  deadline: 3\n").find("key 'timing.deadline': unknown key"),
            std::string::npos);
  EXPECT_NE(load_error("timing:\n  setpoint_period_ms: 250\n").find("timing.setpoint_period_ms"),
            std::string::npos);
  EXPECT_NE(load_error("serial:\n  baud: 12345\n").find("key 'serial.baud'"), std::string::npos);
  EXPECT_NE(load_error("xbee:\n  max_retries: -1\n").find("xbee.max_retries"), std::string::npos);
  EXPECT_NE(load_error("reconnect:\n  backoff_min_ms: 500\n  backoff_max_ms: 100\n")
                .find("reconnect.backoff_max_ms"),
            std::string::npos);
  const std::string e = load_error("xbee: [1, 2\n");
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;
  EXPECT_EQ(load_error("xbee:\n  destination64: 0x000000000000FFFF\n"), "");
}

}  // namespace
}  // namespace pasillo
