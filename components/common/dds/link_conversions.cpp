// IDL <-> core link message conversions (see link_conversions.hpp).
#include "components/common/dds/link_conversions.hpp"

#include <cmath>
#include <limits>

namespace pasillo {
namespace dds {

namespace yawc = pasillo::msg::YawCommand_Constants;
namespace laserc = pasillo::msg::LaserCommand_Constants;
namespace fwc = pasillo::msg::FirmwareTelemetry_Constants;

static_assert(fwc::MODE_COMPANION == static_cast<uint8_t>(core::link::FirmwareMode::kCompanion),
              "mode ids");
static_assert(fwc::MODE_STANDALONE == static_cast<uint8_t>(core::link::FirmwareMode::kStandalone),
              "mode ids");
static_assert(fwc::FLAG_FAILSAFE == core::link::kTelemetryFailsafe, "flag bits");
static_assert(fwc::FLAG_BAD_STATE == core::link::kTelemetryBadState, "flag bits");

uint32_t stamp_ms(const builtin_interfaces::msg::Time& t) {
  const int64_t ms =
      static_cast<int64_t>(t.sec()) * 1000 + static_cast<int64_t>(t.nanosec() / 1000000u);
  return static_cast<uint32_t>(static_cast<uint64_t>(ms) & 0xFFFFFFFFu);
}

const char* yaw_check_name(YawCheck check) {
  switch (check) {
    case YawCheck::kOk: return "ok";
    case YawCheck::kNonFiniteYaw: return "non_finite_yaw";
    case YawCheck::kNonFiniteRate: return "non_finite_rate";
    case YawCheck::kBadSituation: return "bad_situation";
    case YawCheck::kBadMethod: return "bad_method";
  }
  return "unknown";
}

YawCheck to_yaw_setpoint(const pasillo::msg::YawCommand& cmd, core::link::YawSetpoint* out) {
  if (!std::isfinite(cmd.yaw_rad())) return YawCheck::kNonFiniteYaw;
  if (!std::isfinite(cmd.yaw_rate_limit_rad_s())) return YawCheck::kNonFiniteRate;
  if (cmd.situation() > yawc::SITUATION_NO_VALID_DATA) return YawCheck::kBadSituation;
  if (cmd.method() > yawc::METHOD_ND) return YawCheck::kBadMethod;
  out->yaw_rad = cmd.yaw_rad();
  out->yaw_rate_limit_rad_s = cmd.yaw_rate_limit_rad_s();
  out->stamp_ms = stamp_ms(cmd.stamp());
  out->situation = cmd.situation();
  out->method = cmd.method();
  return YawCheck::kOk;
}

core::link::YawSetpoint neutral_setpoint(uint32_t stamp) {
  core::link::YawSetpoint sp{};
  sp.yaw_rad = 0.0f;
  sp.yaw_rate_limit_rad_s = 0.0f;
  sp.stamp_ms = stamp;
  sp.situation = yawc::SITUATION_NO_VALID_DATA;
  sp.method = yawc::METHOD_AXIS;
  return sp;
}

bool to_link_laser_command(const pasillo::msg::LaserCommand& cmd, core::link::LaserCommand* out) {
  switch (cmd.command()) {
    case laserc::INIT: out->action = core::link::LaserAction::kInit; return true;
    case laserc::START: out->action = core::link::LaserAction::kStart; return true;
    case laserc::STOP: out->action = core::link::LaserAction::kStop; return true;
    default: return false;
  }
}

void to_firmware_telemetry(const core::link::FirmwareTelemetry& in, uint16_t sequence,
                           const builtin_interfaces::msg::Time& received_at, uint32_t received,
                           uint32_t sequence_gaps, pasillo::msg::FirmwareTelemetry* out) {
  out->stamp(received_at);
  out->mode(static_cast<uint8_t>(in.mode));
  out->laser_state(static_cast<uint8_t>(in.laser_state));
  out->flags(in.flags);
  out->failsafe((in.flags & core::link::kTelemetryFailsafe) != 0);
  out->pulse_us(in.pulse_us);
  out->setpoint_age_ms(in.setpoint_age_ms);
  out->watchdog_trips(in.watchdog_trips);
  out->frames_good(in.frames_good);
  out->frames_bad(in.frames_bad);
  out->uptime_ms(in.uptime_ms);
  out->link_sequence(sequence);
  out->received(received);
  out->sequence_gaps(sequence_gaps);
}

void to_nav_telemetry(const core::link::NavSummary& in, const core::link::NavObstacles* obstacles,
                      const builtin_interfaces::msg::Time& stamp, uint32_t sequence_number,
                      pasillo::msg::NavTelemetry* out) {
  out->stamp(stamp);
  out->source(kFirmwareSource);
  out->method(yawc::METHOD_ND);
  out->situation(in.situation);
  out->axis_valid(std::isfinite(in.axis_rad));
  out->axis_angle_rad(in.axis_rad);
  out->axis_confidence(in.confidence);
  float nearest = std::numeric_limits<float>::quiet_NaN();
  out->obstacles().clear();
  const size_t count = obstacles == nullptr ? 0u : obstacles->count;
  for (size_t i = 0; i < count && i < core::link::kMaxObstaclePoints; ++i) {
    pasillo::msg::Point2 p;
    p.x_m(0.01f * static_cast<float>(obstacles->point[i].x_cm));
    p.y_m(0.01f * static_cast<float>(obstacles->point[i].y_cm));
    const float r = std::hypot(p.x_m(), p.y_m());
    if (!(r >= nearest)) nearest = r;  // NaN at first
    out->obstacles().push_back(p);
  }
  out->nearest_m(nearest);
  out->gaps().clear();
  out->chosen_gap(-1);
  out->chosen_point(pasillo::msg::Point2{});
  out->target_yaw_rad(in.yaw_rad);
  out->yaw_rad(in.yaw_rad);
  out->compute_us(in.compute_us);
  out->grid(pasillo::msg::PotentialGrid{});
  out->sequence_number(sequence_number);
}

}  // namespace dds
}  // namespace pasillo
