// The one place that converts between the IDL topic types and the core link
// messages (core/link/messages.hpp) for the gateway: YawCommand -> YawSetpoint
// (non-finite values rejected), LaserCommand -> link LaserCommand, the
// firmware's FirmwareTelemetry / NavSummary -> their topics, and the link
// session's counters -> rt/link_status. Its own library (pasillo_link_conversions):
// the link session below it stays free of DDS.
#ifndef PASILLO_COMPONENTS_COMMON_DDS_LINK_CONVERSIONS_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_LINK_CONVERSIONS_HPP

#include <cstdint>
#include <string_view>

#include "builtin_interfaces/msg/Time.h"
#include "core/link/messages.hpp"
#include "gateway/link_session.hpp"
#include "pasillo/msg/FirmwareTelemetry.h"
#include "pasillo/msg/LaserCommand.h"
#include "pasillo/msg/LinkStatus.h"
#include "pasillo/msg/NavTelemetry.h"
#include "pasillo/msg/YawCommand.h"

namespace pasillo {
namespace dds {

/// NavTelemetry.source of what the firmware navigated itself (standalone mode).
constexpr const char* kFirmwareSource = "firmware";

/// The low 32 bits of a ROS 2 time in milliseconds since the epoch [ms].
uint32_t stamp_ms(const builtin_interfaces::msg::Time& t);

/// Why a YawCommand cannot be sent to the firmware.
enum class YawCheck : uint8_t {
  kOk = 0,
  kNonFiniteYaw,   ///< yaw_rad is NaN or infinite
  kNonFiniteRate,  ///< yaw_rate_limit_rad_s is NaN or infinite
  kBadSituation,   ///< situation is not a YawCommand_Constants::SITUATION_* code
  kBadMethod,      ///< method is not a YawCommand_Constants::METHOD_* code
};
/// Stable lower-case name of a check result, for logs ("ok", "non_finite_yaw", ...).
const char* yaw_check_name(YawCheck check);

/// The set-point of a command; *out is written only when the result is kOk.
YawCheck to_yaw_setpoint(const pasillo::msg::YawCommand& cmd, core::link::YawSetpoint* out);

/// The link laser command of an rt/laser_cmd sample; false for an unknown command code.
bool to_link_laser_command(const pasillo::msg::LaserCommand& cmd, core::link::LaserCommand* out);

/// rt/firmware_telemetry from one FirmwareTelemetry message with link `sequence`, the
/// receive time and the gateway's counters (telemetry received, sequence gaps).
void to_firmware_telemetry(const core::link::FirmwareTelemetry& in, uint16_t sequence,
                           const builtin_interfaces::msg::Time& received_at, uint32_t received,
                           uint32_t sequence_gaps, pasillo::msg::FirmwareTelemetry* out);

/// rt/nav_telemetry from the firmware's NavSummary (standalone mode): source "firmware",
/// the method it flew, axis, confidence, situation, yaw (target = sent), compute time; gaps and
/// grid empty, chosen_gap -1; the obstacle points of `obstacles` in metres (none when
/// null) and nearest_m their nearest (NaN without points: the link carries no more).
void to_nav_telemetry(const core::link::NavSummary& in, const core::link::NavObstacles* obstacles,
                      const builtin_interfaces::msg::Time& stamp, uint32_t sequence_number,
                      pasillo::msg::NavTelemetry* out);

/// What the gateway node knows beside its link session, for rt/link_status.
struct LinkNodeStatus {
  std::string_view transport;            ///< "xbee" or "uart"
  std::string_view device;               ///< serial device
  bool connected = false;                ///< the device is open
  uint32_t reconnects = 0;               ///< re-opens after a loss
  uint32_t commands_received = 0;        ///< valid rt/yaw_cmd samples
  uint32_t commands_rejected = 0;        ///< rt/yaw_cmd samples refused (YawCheck)
  uint32_t commands_stale = 0;           ///< accepted but from a scan too old: sent as neutral
  uint32_t laser_commands_rejected = 0;  ///< rt/laser_cmd samples with an unknown code
  std::string_view owner_source;         ///< YawCommand.source of the rt/yaw_cmd owner
  int32_t owner_strength = -1;           ///< its ownership strength, -1 unknown
  uint32_t deadline_missed_dds = 0;      ///< the reader's requested-deadline-missed count
};

/// rt/link_status from the session's counters (frames, messages by reject reason,
/// set-points, delivery, round trip [ms], NaN without samples, deadline alarm) and the
/// node's; last_command_age_ms [ms] at now_ms (session clock), inf before any command.
void to_link_status(const gateway::LinkSession& session, const LinkNodeStatus& node,
                    uint32_t now_ms, const builtin_interfaces::msg::Time& stamp,
                    pasillo::msg::LinkStatus* out);

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_LINK_CONVERSIONS_HPP
