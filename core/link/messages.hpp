// pasillo application messages carried as XBee RF data (or over a direct
// UART inside the same frames). Layout (little-endian, see docs/LINK.md):
//   version u8 | flags u8 | type u8 | sequence u16 | length u8 | payload | crc16 u16
// The CRC-16 (core/link/crc16.hpp) covers every byte before it. A message is
// at most kMaxRfPayload bytes. flags bit 0 set: a signed message, whose
// signature block (link id u8 | timestamp u48 | tag 8 bytes) sits between the
// payload and the CRC (core/link/message_signing.hpp).
#ifndef PASILLO_CORE_LINK_MESSAGES_HPP
#define PASILLO_CORE_LINK_MESSAGES_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/status.hpp"

namespace pasillo {
namespace core {
namespace link {

/// Version byte of this layout.
constexpr uint8_t kProtocolVersion = 2u;  // 2: YawSetpoint.age_ms
/// Largest RF payload of one message [bytes] (XBee 802.15.4 / ZigBee limit kept).
constexpr size_t kMaxRfPayload = 84u;
/// Header bytes before the payload, and CRC bytes after it [bytes].
constexpr size_t kMessageHeaderSize = 6u;
constexpr size_t kMessageCrcSize = 2u;
/// flags bit 0: the message carries a signature block.
constexpr uint8_t kMessageFlagSigned = 0x01u;
/// Signature block of a signed message: link id 1 + timestamp 6 + tag 8 [bytes].
constexpr size_t kSignatureSize = 15u;

enum class MessageType : uint8_t {
  kYawSetpoint = 1u,        ///< ground -> firmware: the yaw to hold
  kHeartbeat = 2u,          ///< both ways: link alive, round-trip time
  kLaserCommand = 3u,       ///< ground -> firmware: init / start / stop
  kFirmwareTelemetry = 4u,  ///< firmware -> ground: mode, pulse, counters
  kNavSummary = 5u,         ///< firmware -> ground (standalone): axis, yaw, situation
  kNavObstacles = 6u,       ///< firmware -> ground (standalone): obstacle points inside R
};

/// Yaw set-point of the navigator that owns rt/yaw_cmd.
struct YawSetpoint {
  float yaw_rad;               ///< desired yaw relative to the current heading [rad], CCW +
  float yaw_rate_limit_rad_s;  ///< rate limit the navigator applied [rad/s]
  uint32_t stamp_ms;           ///< ground time of the command (low 32 bits) [ms]
  uint8_t situation;           ///< core::nav situation code
  uint8_t method;              ///< 0 axis, 1 potential, 2 nd
  /// Time since the gateway accepted the command this set-point carries, saturated at
  /// 65535 (0: a new command; the gateway's re-sends of it count up) [ms]. The firmware's
  /// watchdog runs on the newest command's time, so re-sends never keep it alive.
  uint16_t age_ms;
};

/// Heartbeat: the sender's clock and the last heartbeat time it heard (for RTT).
struct Heartbeat {
  uint32_t sender_ms;  ///< sender's clock [ms]
  uint32_t echo_ms;    ///< sender_ms of the last heartbeat received from the peer [ms]
};

/// Laser commands, as the thesis's state machine.
enum class LaserAction : uint8_t { kInit = 0u, kStart = 1u, kStop = 2u };
struct LaserCommand {
  LaserAction action;
};

/// Firmware modes.
enum class FirmwareMode : uint8_t { kCompanion = 0u, kStandalone = 1u };
/// Laser states: uninitialised / stopped / sending (as LaserState in the IDL).
enum class LaserStateCode : uint8_t { kUninitialised = 0u, kStopped = 1u, kSending = 2u };
/// FirmwareTelemetry flag bits.
constexpr uint8_t kTelemetryFailsafe = 0x01u;  ///< neutral pulse: no valid set-point
constexpr uint8_t kTelemetryBadState = 0x02u;  ///< neutral pulse: bad state

struct FirmwareTelemetry {
  FirmwareMode mode;
  LaserStateCode laser_state;
  uint8_t flags;             ///< kTelemetry* bits
  uint16_t pulse_us;         ///< yaw pulse being generated [us]
  uint16_t setpoint_age_ms;  ///< age of the last valid set-point, saturates at 65535 [ms]
  uint16_t watchdog_trips;   ///< failsafe entries since boot
  uint32_t frames_good;      ///< link frames accepted
  uint32_t frames_bad;       ///< link frames and messages rejected
  uint32_t uptime_ms;        ///< since boot [ms]
};

/// Standalone mode: what the on-chip ND computed for the last scan.
struct NavSummary {
  float axis_rad;       ///< principal axis direction [rad]
  float yaw_rad;        ///< commanded yaw [rad]
  float confidence;     ///< axis confidence 0..1
  uint16_t compute_us;  ///< on-chip navigation time [us]
  uint8_t situation;    ///< core::nav situation code
  uint8_t method;       ///< method flown on-chip: 0 axis, 1 potential, 2 nd
};

/// Most obstacle points in one NavObstacles message (61 payload bytes: fits signed).
constexpr size_t kMaxObstaclePoints = 15u;

/// One obstacle point in the robot frame, whole centimetres (REP-103: x forward, y left).
struct ObstaclePoint {
  int16_t x_cm;  ///< [cm]
  int16_t y_cm;  ///< [cm]
};

/// Standalone mode: the obstacles the on-chip navigator saw on the scan of the
/// NavSummary that follows it (the nearest reading inside the safety radius in each
/// of up to kMaxObstaclePoints equal sectors of the scan), what the thesis's ground
/// station showed. Variable length: 1 + 4 * count payload bytes.
struct NavObstacles {
  uint8_t count;                            ///< points used, 0..kMaxObstaclePoints
  ObstaclePoint point[kMaxObstaclePoints];  ///< in scan order
};

/// One decoded or to-be-encoded message.
struct Message {
  MessageType type;
  uint8_t flags;      ///< header flags (0 unless signed)
  uint16_t sequence;  ///< per-sender counter, wraps
  union {
    YawSetpoint yaw_setpoint;
    Heartbeat heartbeat;
    LaserCommand laser_command;
    FirmwareTelemetry firmware_telemetry;
    NavSummary nav_summary;
    NavObstacles nav_obstacles;
  };
};

/// Why a message was rejected.
enum class MessageReject : uint8_t {
  kTooShort = 0,  ///< fewer bytes than header + CRC
  kVersion,       ///< unknown version byte
  kCrc,           ///< CRC-16 did not match
  kUnknownType,   ///< type byte not in MessageType
  kLength,        ///< length byte disagrees with the bytes or the type's payload
  kValue,         ///< a field is out of range (NaN yaw, unknown enum)
  // Signing (core/link/message_signing.hpp); decode_message never returns these.
  kUnsigned,     ///< signing required and the message is not signed
  kUnknownLink,  ///< signed with a link id that is not the peer's
  kBadTag,       ///< the tag is not the HMAC of the message under our key
  kReplay,       ///< authentic but its timestamp is not newer than the last accepted
};
constexpr size_t kMessageRejectCount = 10;
const char* message_reject_name(MessageReject reason);

/// Encodes `msg` (unsigned: flags bit 0 clear, else kInvalidArgument) into `out`;
/// sets *written (<= kMaxRfPayload).
Status encode_message(const Message& msg, uint8_t* out, size_t capacity, size_t* written);
/// Decodes `n` bytes (unsigned, or signed: the signature block is skipped, not checked);
/// on failure returns kMalformed/kChecksum and sets *why.
Status decode_message(const uint8_t* data, size_t n, Message* out, MessageReject* why);

}  // namespace link
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_LINK_MESSAGES_HPP
