// Sample messages of every type for the link tests, including values whose
// bytes need XBee escaping (0x7E 0x7D 0x11 0x13), and a field-by-field compare.
#ifndef PASILLO_TESTS_CORE_LINK_SAMPLES_HPP
#define PASILLO_TESTS_CORE_LINK_SAMPLES_HPP

#include <gtest/gtest.h>

#include <vector>

#include "link_test_util.hpp"

namespace link_test {

inline plink::Message make(plink::MessageType type, uint16_t sequence) {
  plink::Message m{};
  m.type = type;
  m.sequence = sequence;
  m.flags = 0;
  return m;
}

/// One message of each type; `nasty` fills fields with escape-needing bytes.
inline std::vector<plink::Message> sample_messages(bool nasty) {
  std::vector<plink::Message> out;
  const uint16_t seq = nasty ? 0x7E7D : 0x0102;
  plink::Message m = make(plink::MessageType::kYawSetpoint, seq);
  m.yaw_setpoint.yaw_rad = nasty ? f32(0x137E7D11u) : 0.25f;
  m.yaw_setpoint.yaw_rate_limit_rad_s = nasty ? f32(0x3E7D117Eu) : 1.5f;
  m.yaw_setpoint.stamp_ms = nasty ? 0x7E7D1113u : 123456u;
  m.yaw_setpoint.situation = 2;
  m.yaw_setpoint.method = 2;
  m.yaw_setpoint.age_ms = nasty ? 0x137Du : 40u;
  out.push_back(m);
  m = make(plink::MessageType::kHeartbeat, static_cast<uint16_t>(seq + 1));
  m.heartbeat.sender_ms = nasty ? 0x11137E7Du : 5000u;
  m.heartbeat.echo_ms = nasty ? 0x7D7E1311u : 4990u;
  out.push_back(m);
  m = make(plink::MessageType::kLaserCommand, nasty ? 0x1311 : 7);
  m.laser_command.action = plink::LaserAction::kStop;
  out.push_back(m);
  m = make(plink::MessageType::kFirmwareTelemetry, nasty ? 0x117E : 8);
  m.firmware_telemetry.mode = plink::FirmwareMode::kStandalone;
  m.firmware_telemetry.laser_state = plink::LaserStateCode::kSending;
  m.firmware_telemetry.flags = plink::kTelemetryFailsafe | plink::kTelemetryBadState;
  m.firmware_telemetry.pulse_us = nasty ? 0x7E7D : 1500;
  m.firmware_telemetry.setpoint_age_ms = nasty ? 0x1113 : 65535;
  m.firmware_telemetry.watchdog_trips = nasty ? 0x137E : 3;
  m.firmware_telemetry.frames_good = nasty ? 0x7E7E7E7Eu : 100000u;
  m.firmware_telemetry.frames_bad = nasty ? 0x7D7D7D7Du : 12u;
  m.firmware_telemetry.uptime_ms = nasty ? 0x11131113u : 3600000u;
  out.push_back(m);
  m = make(plink::MessageType::kNavSummary, nasty ? 0x7D13 : 9);
  m.nav_summary.axis_rad = nasty ? f32(0xBF7E7D11u) : -0.5f;
  m.nav_summary.yaw_rad = nasty ? f32(0x3E11137Eu) : 0.1f;
  m.nav_summary.confidence = nasty ? f32(0x3F117E7Du) : 1.0f;
  m.nav_summary.compute_us = nasty ? 0x7E11 : 850;
  m.nav_summary.situation = 5;
  m.nav_summary.method = 1;
  out.push_back(m);
  m = make(plink::MessageType::kNavObstacles, nasty ? 0x137D : 10);
  m.nav_obstacles.count = static_cast<uint8_t>(plink::kMaxObstaclePoints);
  for (size_t i = 0; i < plink::kMaxObstaclePoints; ++i) {
    const int v = static_cast<int>(i);
    m.nav_obstacles.point[i].x_cm = static_cast<int16_t>(nasty ? 0x7E7D - v : 100 + 10 * v);
    m.nav_obstacles.point[i].y_cm = static_cast<int16_t>(nasty ? -0x11 * v - 0x13 : -250 + 35 * v);
  }
  out.push_back(m);
  return out;
}

/// Field-by-field equality (floats compared as bits).
inline void expect_same(const plink::Message& a, const plink::Message& b) {
  ASSERT_EQ(a.type, b.type);
  EXPECT_EQ(a.flags, b.flags);
  EXPECT_EQ(a.sequence, b.sequence);
  auto bits = [](float v) {
    uint32_t u;
    std::memcpy(&u, &v, sizeof(u));
    return u;
  };
  switch (a.type) {
    case plink::MessageType::kYawSetpoint:
      EXPECT_EQ(bits(a.yaw_setpoint.yaw_rad), bits(b.yaw_setpoint.yaw_rad));
      EXPECT_EQ(bits(a.yaw_setpoint.yaw_rate_limit_rad_s),
                bits(b.yaw_setpoint.yaw_rate_limit_rad_s));
      EXPECT_EQ(a.yaw_setpoint.stamp_ms, b.yaw_setpoint.stamp_ms);
      EXPECT_EQ(a.yaw_setpoint.situation, b.yaw_setpoint.situation);
      EXPECT_EQ(a.yaw_setpoint.age_ms, b.yaw_setpoint.age_ms);
      EXPECT_EQ(a.yaw_setpoint.method, b.yaw_setpoint.method);
      break;
    case plink::MessageType::kHeartbeat:
      EXPECT_EQ(a.heartbeat.sender_ms, b.heartbeat.sender_ms);
      EXPECT_EQ(a.heartbeat.echo_ms, b.heartbeat.echo_ms);
      break;
    case plink::MessageType::kLaserCommand:
      EXPECT_EQ(a.laser_command.action, b.laser_command.action);
      break;
    case plink::MessageType::kFirmwareTelemetry: {
      const auto& x = a.firmware_telemetry;
      const auto& y = b.firmware_telemetry;
      EXPECT_EQ(x.mode, y.mode);
      EXPECT_EQ(x.laser_state, y.laser_state);
      EXPECT_EQ(x.flags, y.flags);
      EXPECT_EQ(x.pulse_us, y.pulse_us);
      EXPECT_EQ(x.setpoint_age_ms, y.setpoint_age_ms);
      EXPECT_EQ(x.watchdog_trips, y.watchdog_trips);
      EXPECT_EQ(x.frames_good, y.frames_good);
      EXPECT_EQ(x.frames_bad, y.frames_bad);
      EXPECT_EQ(x.uptime_ms, y.uptime_ms);
      break;
    }
    case plink::MessageType::kNavSummary:
      EXPECT_EQ(bits(a.nav_summary.axis_rad), bits(b.nav_summary.axis_rad));
      EXPECT_EQ(bits(a.nav_summary.yaw_rad), bits(b.nav_summary.yaw_rad));
      EXPECT_EQ(bits(a.nav_summary.confidence), bits(b.nav_summary.confidence));
      EXPECT_EQ(a.nav_summary.compute_us, b.nav_summary.compute_us);
      EXPECT_EQ(a.nav_summary.situation, b.nav_summary.situation);
      EXPECT_EQ(a.nav_summary.method, b.nav_summary.method);
      break;
    case plink::MessageType::kNavObstacles:
      ASSERT_EQ(a.nav_obstacles.count, b.nav_obstacles.count);
      for (size_t i = 0; i < a.nav_obstacles.count; ++i) {
        EXPECT_EQ(a.nav_obstacles.point[i].x_cm, b.nav_obstacles.point[i].x_cm);
        EXPECT_EQ(a.nav_obstacles.point[i].y_cm, b.nav_obstacles.point[i].y_cm);
      }
      break;
  }
}

}  // namespace link_test

#endif  // PASILLO_TESTS_CORE_LINK_SAMPLES_HPP
