// libFuzzer target: every sample the gateway accepts from DDS, without DDS. The input
// is a sequence of 24-byte records. A YawCommand record (stamp, yaw, rate limit, method,
// situation and sequence number as raw bits, plus a clock step) goes through the
// gateway's command path as GatewayNode::on_yaw_command does (dds::to_yaw_setpoint:
// non-finite values and unknown codes rejected and counted), and an accepted one
// through the link session (UART transport) onto the line; the firmware side parses
// the line: the set-point that arrives is bit for bit the command, and the yaw pulse
// the firmware would drive from it stays inside the clamp. A record with bit 7 of its
// last byte set is an rt/laser_cmd LaserCommand (code = byte 16), as on_laser_command
// takes it: an unknown code is rejected, a known one arrives as that action.
#include <stddef.h>
#include <stdint.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "components/common/dds/link_conversions.hpp"
#include "core/link/messages.hpp"
#include "core/link/xbee_api.hpp"
#include "core/link/xbee_frame.hpp"
#include "firmware/app/yaw_pwm.hpp"
#include "gateway/link_session.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace plink = pasillo::core::link;
namespace yawc = pasillo::msg::YawCommand_Constants;

namespace {

constexpr size_t kRecord = 24;  // bytes per command

uint32_t u32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
         static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24;
}

float f32(const uint8_t* p) {
  const uint32_t bits = u32(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  pasillo::gateway::GatewayConfig config;
  config.transport = pasillo::gateway::Transport::kUart;
  config.device = "fuzz";
  std::vector<uint8_t> line;
  uint32_t now = 1;
  pasillo::gateway::LinkSession session(
      config, now,
      [&line](const uint8_t* bytes, size_t n) {
        line.insert(line.end(), bytes, bytes + n);
        return true;
      },
      pasillo::gateway::LinkHandlers{});
  session.set_connected(true);
  plink::FrameParser firmware_parser(config.api_mode);
  const pasillo::firmware::PwmConfig pwm;

  for (size_t off = 0; off + kRecord <= size; off += kRecord) {
    const uint8_t* r = data + off;
    pasillo::msg::YawCommand cmd;
    cmd.stamp().sec(static_cast<int32_t>(u32(r)));
    cmd.stamp().nanosec(u32(r + 4));
    cmd.yaw_rad(f32(r + 8));
    cmd.yaw_rate_limit_rad_s(f32(r + 12));
    cmd.method(r[16]);
    cmd.situation(r[17]);
    cmd.sequence_number(u32(r + 18));
    cmd.source("fuzz");
    now += r[22] | static_cast<uint32_t>(r[23] & 0x03) << 8;  // 0..1023 ms

    if ((r[23] & 0x80u) != 0) {
      pasillo::msg::LaserCommand laser;
      laser.command(r[16]);
      plink::LaserCommand lc{};
      const bool known = r[16] >= pasillo::msg::LaserCommand_Constants::INIT &&
                         r[16] <= pasillo::msg::LaserCommand_Constants::STOP;
      PASILLO_FUZZ_CHECK(pasillo::dds::to_link_laser_command(laser, &lc) == known);
      if (!known) continue;
      line.clear();
      PASILLO_FUZZ_CHECK(session.send_laser_command(lc.action, now));
      bool arrived = false;
      for (const uint8_t byte : line) {
        if (!firmware_parser.feed(byte, now)) continue;
        const uint8_t* rf = nullptr;
        size_t rf_n = 0;
        PASILLO_FUZZ_CHECK(plink::rf_payload(firmware_parser.data(), firmware_parser.size(), &rf,
                                             &rf_n) == pasillo::core::Status::kOk);
        plink::Message msg{};
        plink::MessageReject why{};
        PASILLO_FUZZ_CHECK(plink::decode_message(rf, rf_n, &msg, &why) ==
                           pasillo::core::Status::kOk);
        if (msg.type != plink::MessageType::kLaserCommand) continue;
        PASILLO_FUZZ_CHECK(static_cast<unsigned>(msg.laser_command.action) ==
                           static_cast<unsigned>(r[16] - 1u));
        arrived = true;
      }
      PASILLO_FUZZ_CHECK(arrived);
      continue;
    }
    plink::YawSetpoint sp{};
    const pasillo::dds::YawCheck check = pasillo::dds::to_yaw_setpoint(cmd, &sp);
    const bool valid = std::isfinite(cmd.yaw_rad()) && std::isfinite(cmd.yaw_rate_limit_rad_s()) &&
                       cmd.method() <= yawc::METHOD_ND &&
                       cmd.situation() <= yawc::SITUATION_NO_VALID_DATA;
    PASILLO_FUZZ_CHECK(valid == (check == pasillo::dds::YawCheck::kOk));
    if (!valid) {
      session.tick(now, now);
      continue;
    }
    line.clear();
    session.on_yaw_command(sp, now);
    session.tick(now, now);
    bool delivered = false;
    for (const uint8_t byte : line) {
      if (!firmware_parser.feed(byte, now)) continue;
      const uint8_t* rf = nullptr;
      size_t rf_n = 0;
      PASILLO_FUZZ_CHECK(plink::rf_payload(firmware_parser.data(), firmware_parser.size(), &rf,
                                           &rf_n) == pasillo::core::Status::kOk);
      plink::Message msg{};
      plink::MessageReject why{};
      PASILLO_FUZZ_CHECK(plink::decode_message(rf, rf_n, &msg, &why) == pasillo::core::Status::kOk);
      if (msg.type != plink::MessageType::kYawSetpoint) continue;
      const plink::YawSetpoint& got = msg.yaw_setpoint;
      PASILLO_FUZZ_CHECK(same_bits(got.yaw_rad, sp.yaw_rad));
      PASILLO_FUZZ_CHECK(same_bits(got.yaw_rate_limit_rad_s, sp.yaw_rate_limit_rad_s));
      PASILLO_FUZZ_CHECK(got.stamp_ms == pasillo::dds::stamp_ms(cmd.stamp()));
      PASILLO_FUZZ_CHECK(got.method == cmd.method() && got.situation == cmd.situation());
      const uint16_t pulse = pasillo::firmware::yaw_to_pulse_us(pwm, got.yaw_rad);
      PASILLO_FUZZ_CHECK(pulse >= pwm.pulse_min_us && pulse <= pwm.pulse_max_us);
      delivered = true;
    }
    PASILLO_FUZZ_CHECK(delivered);
  }
  return 0;
}
