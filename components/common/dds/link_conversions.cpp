// IDL <-> core link message conversions (see link_conversions.hpp).
#include "components/common/dds/link_conversions.hpp"

#include <cmath>
#include <limits>

#include "components/common/dds/conversions.hpp"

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
  out->age_ms = 0u;  // a new command; the gateway's re-sends count up
  return YawCheck::kOk;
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
  out->laser_state(to_laser_state(in.laser_state));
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
  out->method(in.method);  // the link's codes are YawCommand_Constants::METHOD_*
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

void to_link_status(const gateway::LinkSession& session, const LinkNodeStatus& node,
                    uint32_t now_ms, const builtin_interfaces::msg::Time& stamp,
                    pasillo::msg::LinkStatus* out) {
  const gateway::LinkCounters& c = session.counters();
  const core::link::FrameStats& f = session.frame_stats();
  const gateway::DeliveryCounters& d = session.delivery();
  const gateway::RoundTrip& rtt = session.round_trip();
  const gateway::SetpointScheduler& s = session.scheduler();
  pasillo::msg::LinkStatus& m = *out;
  m.stamp(stamp);
  m.transport().assign(node.transport);
  m.device().assign(node.device);
  m.connected(node.connected);
  m.reconnects(node.reconnects);
  m.frames_sent(c.frames_sent);
  m.frames_good(f.good);
  m.frames_bad(f.total_rejected());
  using FR = core::link::FrameReject;
  auto fr = [&](FR r) { return f.rejected[static_cast<size_t>(r)]; };
  m.frames_rejected_checksum(fr(FR::kChecksum));
  m.frames_rejected_length(fr(FR::kLength));
  m.frames_rejected_interrupted(fr(FR::kInterrupted));
  m.frames_rejected_timeout(fr(FR::kTimeout));
  m.frames_rejected_bad_escape(fr(FR::kBadEscape));
  m.frames_rejected_garbage(fr(FR::kGarbage));
  m.frames_ignored(c.frames_ignored);
  m.messages_good(c.messages_good);
  m.messages_bad(c.messages_bad());
  using MR = core::link::MessageReject;
  auto mr = [&](MR r) { return c.messages_rejected[static_cast<size_t>(r)]; };
  m.messages_rejected_too_short(mr(MR::kTooShort));
  m.messages_rejected_version(mr(MR::kVersion));
  m.messages_rejected_crc(mr(MR::kCrc));
  m.messages_rejected_type(mr(MR::kUnknownType));
  m.messages_rejected_length(mr(MR::kLength));
  m.messages_rejected_value(mr(MR::kValue));
  m.messages_rejected_unsigned(mr(MR::kUnsigned));
  m.messages_rejected_unknown_link(mr(MR::kUnknownLink));
  m.messages_rejected_bad_tag(mr(MR::kBadTag));
  m.messages_rejected_replay(mr(MR::kReplay));
  m.setpoints_sent(c.setpoints_sent);
  m.neutral_sent(c.neutral_sent);
  m.heartbeats_sent(c.heartbeats_sent);
  m.laser_commands_sent(c.laser_commands_sent);
  m.commands_received(node.commands_received);
  m.commands_rejected(node.commands_rejected);
  m.commands_stale(node.commands_stale);
  m.laser_commands_rejected(node.laser_commands_rejected);
  m.retries(d.retries);
  m.tx_failures(d.given_up);
  m.tx_status_timeouts(d.timeouts);
  m.tx_delivered(d.delivered);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  m.rtt_last_ms(rtt.samples() > 0 ? static_cast<float>(rtt.last_ms()) : nan);
  m.rtt_mean_ms(rtt.samples() > 0 ? static_cast<float>(rtt.mean_ms()) : nan);
  m.rtt_samples(rtt.samples());
  m.yaw_owner_source().assign(node.owner_source);
  m.yaw_owner_strength(node.owner_strength);
  m.deadline_alarm(s.alarm());
  m.deadline_alarms(s.alarms());
  m.deadline_missed_dds(node.deadline_missed_dds);
  m.last_command_age_ms(s.has_command()
                            ? static_cast<float>(gateway::elapsed_ms(s.last_command_ms(), now_ms))
                            : std::numeric_limits<float>::infinity());
}

}  // namespace dds
}  // namespace pasillo
