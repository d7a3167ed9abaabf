// pasillo application messages: little-endian encoding with shifts, CRC-16,
// strict decoding (every rejection has a MessageReject reason).
#include "core/link/messages.hpp"

#include "core/link/crc16.hpp"

namespace pasillo {
namespace core {
namespace link {

namespace {

// Payload bytes of each type (fixed) [bytes].
constexpr size_t kYawSetpointPayload = 16u;
constexpr size_t kHeartbeatPayload = 8u;
constexpr size_t kLaserCommandPayload = 1u;
constexpr size_t kFirmwareTelemetryPayload = 21u;
constexpr size_t kNavSummaryPayload = 16u;
constexpr size_t kObstaclePointBytes = 4u;
constexpr size_t kNavObstaclesMaxPayload = 1u + kObstaclePointBytes * kMaxObstaclePoints;
constexpr size_t kOverhead = kMessageHeaderSize + kMessageCrcSize;
static_assert(kOverhead + kYawSetpointPayload <= kMaxRfPayload, "YawSetpoint too large");
static_assert(kOverhead + kHeartbeatPayload <= kMaxRfPayload, "Heartbeat too large");
static_assert(kOverhead + kLaserCommandPayload <= kMaxRfPayload, "LaserCommand too large");
static_assert(kOverhead + kFirmwareTelemetryPayload <= kMaxRfPayload, "Telemetry too large");
static_assert(kOverhead + kNavSummaryPayload <= kMaxRfPayload, "NavSummary too large");
// Every type still fits once signed (the largest, telemetry, is 44 bytes).
static_assert(kOverhead + kSignatureSize + kFirmwareTelemetryPayload <= kMaxRfPayload,
              "signed Telemetry too large");
static_assert(kOverhead + kSignatureSize + kNavSummaryPayload <= kMaxRfPayload,
              "signed NavSummary too large");
static_assert(kOverhead + kSignatureSize + kNavObstaclesMaxPayload <= kMaxRfPayload,
              "signed NavObstacles too large");

// Largest valid codes of the enumerations carried as bytes.
constexpr uint8_t kMaxSituation = 5u;  // core::nav::Situation::kNoValidData
constexpr uint8_t kMaxMethod = 2u;     // core::nav::Method nd
constexpr uint8_t kTelemetryKnownFlags = kTelemetryFailsafe | kTelemetryBadState;

/// IEEE-754 bit pattern of a float (the bytes are then written with shifts).
/// A union: GCC and Clang define this type pun, and the freestanding
/// Cortex-M build has no <string.h> for memcpy.
union FloatBits {
  float f;
  uint32_t u;
};
static_assert(sizeof(float) == sizeof(uint32_t), "float must be 32 bits");
uint32_t float_bits(float v) {
  FloatBits b;
  b.f = v;
  return b.u;
}
float bits_float(uint32_t bits) {
  FloatBits b;
  b.u = bits;
  return b.f;
}
bool finite_bits(uint32_t bits) {
  return ((bits >> 23) & 0xFFu) != 0xFFu;
}
bool finite(float v) {
  return finite_bits(float_bits(v));
}

void put_u16(uint16_t v, uint8_t* out) {
  out[0] = static_cast<uint8_t>(v & 0xFFu);
  out[1] = static_cast<uint8_t>(v >> 8);
}
void put_u32(uint32_t v, uint8_t* out) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<uint8_t>((v >> (8 * i)) & 0xFFu);
}
void put_f32(float v, uint8_t* out) {
  put_u32(float_bits(v), out);
}
uint16_t get_u16(const uint8_t* in) {
  return static_cast<uint16_t>(in[0] | (in[1] << 8));
}
uint32_t get_u32(const uint8_t* in) {
  return static_cast<uint32_t>(in[0]) | (static_cast<uint32_t>(in[1]) << 8) |
         (static_cast<uint32_t>(in[2]) << 16) | (static_cast<uint32_t>(in[3]) << 24);
}

void put_i16(int16_t v, uint8_t* out) {
  put_u16(static_cast<uint16_t>(v), out);
}
int16_t get_i16(const uint8_t* in) {
  const uint16_t u = get_u16(in);
  // Two's complement by arithmetic, so it holds where int is 16 bits (the C28x).
  return u >= 0x8000u ? static_cast<int16_t>(static_cast<int32_t>(u) - 65536)
                      : static_cast<int16_t>(u);
}

/// Payload size of a fixed-size type (the largest for NavObstacles); 0 for an unknown type byte.
size_t fixed_payload_size(uint8_t type) {
  switch (type) {
    case static_cast<uint8_t>(MessageType::kYawSetpoint): return kYawSetpointPayload;
    case static_cast<uint8_t>(MessageType::kHeartbeat): return kHeartbeatPayload;
    case static_cast<uint8_t>(MessageType::kLaserCommand): return kLaserCommandPayload;
    case static_cast<uint8_t>(MessageType::kFirmwareTelemetry): return kFirmwareTelemetryPayload;
    case static_cast<uint8_t>(MessageType::kNavSummary): return kNavSummaryPayload;
    case static_cast<uint8_t>(MessageType::kNavObstacles): return kNavObstaclesMaxPayload;
    default: return 0u;
  }
}

/// Payload size of a message: fixed per type, or 1 + 4 * count for NavObstacles;
/// 0 for an unknown type.
size_t payload_size(const Message& msg) {
  if (msg.type == MessageType::kNavObstacles) {
    return 1u + kObstaclePointBytes * static_cast<size_t>(msg.nav_obstacles.count);
  }
  return fixed_payload_size(static_cast<uint8_t>(msg.type));
}

/// True when `length` payload bytes can be a message of type byte `type`.
bool payload_length_ok(uint8_t type, size_t length, const uint8_t* payload) {
  if (type == static_cast<uint8_t>(MessageType::kNavObstacles)) {
    return length >= 1u && length <= kNavObstaclesMaxPayload &&
           length == 1u + kObstaclePointBytes * static_cast<size_t>(payload[0]);
  }
  return length == fixed_payload_size(type);
}

/// True when every field of `msg` is in range (same rules on both sides).
bool values_valid(const Message& msg) {
  switch (msg.type) {
    case MessageType::kYawSetpoint: {
      const YawSetpoint& m = msg.yaw_setpoint;
      return finite(m.yaw_rad) && finite(m.yaw_rate_limit_rad_s) && m.situation <= kMaxSituation &&
             m.method <= kMaxMethod;
    }
    case MessageType::kHeartbeat: return true;
    case MessageType::kLaserCommand:
      return static_cast<uint8_t>(msg.laser_command.action) <=
             static_cast<uint8_t>(LaserAction::kStop);
    case MessageType::kFirmwareTelemetry: {
      const FirmwareTelemetry& m = msg.firmware_telemetry;
      return static_cast<uint8_t>(m.mode) <= static_cast<uint8_t>(FirmwareMode::kStandalone) &&
             static_cast<uint8_t>(m.laser_state) <=
                 static_cast<uint8_t>(LaserStateCode::kSending) &&
             (m.flags & static_cast<uint8_t>(~kTelemetryKnownFlags)) == 0u;
    }
    case MessageType::kNavSummary: {
      const NavSummary& m = msg.nav_summary;
      return finite(m.axis_rad) && finite(m.yaw_rad) && finite(m.confidence) &&
             m.confidence >= 0.0f && m.confidence <= 1.0f && m.situation <= kMaxSituation &&
             m.method <= kMaxMethod;
    }
    case MessageType::kNavObstacles: return msg.nav_obstacles.count <= kMaxObstaclePoints;
  }
  return false;
}

void encode_payload(const Message& msg, uint8_t* p) {
  switch (msg.type) {
    case MessageType::kYawSetpoint: {
      const YawSetpoint& m = msg.yaw_setpoint;
      put_f32(m.yaw_rad, p + 0);
      put_f32(m.yaw_rate_limit_rad_s, p + 4);
      put_u32(m.stamp_ms, p + 8);
      p[12] = m.situation;
      p[13] = m.method;
      put_u16(m.age_ms, p + 14);
      return;
    }
    case MessageType::kHeartbeat:
      put_u32(msg.heartbeat.sender_ms, p + 0);
      put_u32(msg.heartbeat.echo_ms, p + 4);
      return;
    case MessageType::kLaserCommand: p[0] = static_cast<uint8_t>(msg.laser_command.action); return;
    case MessageType::kFirmwareTelemetry: {
      const FirmwareTelemetry& m = msg.firmware_telemetry;
      p[0] = static_cast<uint8_t>(m.mode);
      p[1] = static_cast<uint8_t>(m.laser_state);
      p[2] = m.flags;
      put_u16(m.pulse_us, p + 3);
      put_u16(m.setpoint_age_ms, p + 5);
      put_u16(m.watchdog_trips, p + 7);
      put_u32(m.frames_good, p + 9);
      put_u32(m.frames_bad, p + 13);
      put_u32(m.uptime_ms, p + 17);
      return;
    }
    case MessageType::kNavSummary: {
      const NavSummary& m = msg.nav_summary;
      put_f32(m.axis_rad, p + 0);
      put_f32(m.yaw_rad, p + 4);
      put_f32(m.confidence, p + 8);
      put_u16(m.compute_us, p + 12);
      p[14] = m.situation;
      p[15] = m.method;
      return;
    }
    case MessageType::kNavObstacles: {
      const NavObstacles& m = msg.nav_obstacles;
      p[0] = m.count;
      for (size_t i = 0; i < m.count; ++i) {
        put_i16(m.point[i].x_cm, p + 1 + kObstaclePointBytes * i);
        put_i16(m.point[i].y_cm, p + 3 + kObstaclePointBytes * i);
      }
      return;
    }
  }
}

/// Decodes a payload whose type and length were checked; false on a bad value.
bool decode_payload(MessageType type, const uint8_t* p, Message* out) {
  out->type = type;
  switch (type) {
    case MessageType::kYawSetpoint: {
      YawSetpoint& m = out->yaw_setpoint;
      m.yaw_rad = bits_float(get_u32(p + 0));
      m.yaw_rate_limit_rad_s = bits_float(get_u32(p + 4));
      m.stamp_ms = get_u32(p + 8);
      m.situation = p[12];
      m.method = p[13];
      m.age_ms = get_u16(p + 14);
      break;
    }
    case MessageType::kHeartbeat:
      out->heartbeat.sender_ms = get_u32(p + 0);
      out->heartbeat.echo_ms = get_u32(p + 4);
      break;
    case MessageType::kLaserCommand:
      // Range-checked as a byte before it becomes an enum value.
      if (p[0] > static_cast<uint8_t>(LaserAction::kStop)) return false;
      out->laser_command.action = static_cast<LaserAction>(p[0]);
      break;
    case MessageType::kFirmwareTelemetry: {
      if (p[0] > static_cast<uint8_t>(FirmwareMode::kStandalone) ||
          p[1] > static_cast<uint8_t>(LaserStateCode::kSending)) {
        return false;
      }
      FirmwareTelemetry& m = out->firmware_telemetry;
      m.mode = static_cast<FirmwareMode>(p[0]);
      m.laser_state = static_cast<LaserStateCode>(p[1]);
      m.flags = p[2];
      m.pulse_us = get_u16(p + 3);
      m.setpoint_age_ms = get_u16(p + 5);
      m.watchdog_trips = get_u16(p + 7);
      m.frames_good = get_u32(p + 9);
      m.frames_bad = get_u32(p + 13);
      m.uptime_ms = get_u32(p + 17);
      break;
    }
    case MessageType::kNavSummary: {
      NavSummary& m = out->nav_summary;
      m.axis_rad = bits_float(get_u32(p + 0));
      m.yaw_rad = bits_float(get_u32(p + 4));
      m.confidence = bits_float(get_u32(p + 8));
      m.compute_us = get_u16(p + 12);
      m.situation = p[14];
      m.method = p[15];
      break;
    }
    case MessageType::kNavObstacles: {
      NavObstacles& m = out->nav_obstacles;
      m.count = p[0];
      if (m.count > kMaxObstaclePoints) return false;
      for (size_t i = 0; i < m.count; ++i) {
        m.point[i].x_cm = get_i16(p + 1 + kObstaclePointBytes * i);
        m.point[i].y_cm = get_i16(p + 3 + kObstaclePointBytes * i);
      }
      break;
    }
  }
  return values_valid(*out);
}

Status fail(MessageReject reason, MessageReject* why, Status status) {
  if (why != nullptr) *why = reason;
  return status;
}

}  // namespace

const char* message_reject_name(MessageReject reason) {
  switch (reason) {
    case MessageReject::kTooShort: return "too_short";
    case MessageReject::kVersion: return "version";
    case MessageReject::kCrc: return "crc";
    case MessageReject::kUnknownType: return "unknown_type";
    case MessageReject::kLength: return "length";
    case MessageReject::kValue: return "value";
    case MessageReject::kUnsigned: return "unsigned";
    case MessageReject::kUnknownLink: return "unknown_link";
    case MessageReject::kBadTag: return "bad_tag";
    case MessageReject::kReplay: return "replay";
  }
  return "unknown";
}

Status encode_message(const Message& msg, uint8_t* out, size_t capacity, size_t* written) {
  if (written != nullptr) *written = 0;
  if (out == nullptr || written == nullptr) return Status::kInvalidArgument;
  if (!values_valid(msg) || (msg.flags & kMessageFlagSigned) != 0u) {
    return Status::kInvalidArgument;  // the signed layout is sign_message's
  }
  const size_t payload = payload_size(msg);
  if (payload == 0u) {
    return Status::kInvalidArgument;  // the signed layout is sign_message's
  }
  const size_t total = kOverhead + payload;
  if (capacity < total) return Status::kBufferTooSmall;
  out[0] = kProtocolVersion;
  out[1] = msg.flags;
  out[2] = static_cast<uint8_t>(msg.type);
  put_u16(msg.sequence, out + 3);
  out[5] = static_cast<uint8_t>(payload);
  encode_payload(msg, out + kMessageHeaderSize);
  put_u16(crc16(out, kMessageHeaderSize + payload), out + kMessageHeaderSize + payload);
  *written = total;
  return Status::kOk;
}

Status decode_message(const uint8_t* data, size_t n, Message* out, MessageReject* why) {
  if (out == nullptr) return Status::kInvalidArgument;
  if (data == nullptr || n < kOverhead)
    return fail(MessageReject::kTooShort, why, Status::kMalformed);
  if (data[0] != kProtocolVersion) return fail(MessageReject::kVersion, why, Status::kMalformed);
  const size_t length = data[5];
  const size_t signature = (data[1] & kMessageFlagSigned) != 0u ? kSignatureSize : 0u;
  if (kOverhead + length + signature != n) {
    return fail(MessageReject::kLength, why, Status::kMalformed);
  }
  const size_t body = kMessageHeaderSize + length + signature;
  if (crc16(data, body) != get_u16(data + body)) {
    return fail(MessageReject::kCrc, why, Status::kChecksum);
  }
  if (fixed_payload_size(data[2]) == 0u) {
    return fail(MessageReject::kUnknownType, why, Status::kMalformed);
  }
  if (!payload_length_ok(data[2], length, data + kMessageHeaderSize)) {
    return fail(MessageReject::kLength, why, Status::kMalformed);
  }
  Message m{};
  m.flags = data[1];
  m.sequence = get_u16(data + 3);
  if (!decode_payload(static_cast<MessageType>(data[2]), data + kMessageHeaderSize, &m)) {
    return fail(MessageReject::kValue, why, Status::kMalformed);
  }
  *out = m;
  return Status::kOk;
}

}  // namespace link
}  // namespace core
}  // namespace pasillo
