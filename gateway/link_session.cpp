// LinkSession: messages to frames and back, scheduling, delivery, counters.
#include "gateway/link_session.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "core/link/neutral_setpoint.hpp"
#include "core/link/xbee_api.hpp"

namespace pasillo {
namespace gateway {

namespace link = core::link;

uint32_t LinkCounters::messages_bad() const {
  uint32_t n = 0;
  for (uint32_t c : messages_rejected) n += c;
  return n;
}

LinkSession::LinkSession(const GatewayConfig& config, uint32_t now_ms, Sink sink,
                         LinkHandlers handlers)
    : config_(config),
      sink_(std::move(sink)),
      handlers_(std::move(handlers)),
      parser_(config.api_mode, config.frame_timeout_ms),
      signer_(config.signing),
      signing_clock_([] {
        const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
        const auto us = std::chrono::duration_cast<std::chrono::microseconds>(since_epoch).count();
        return link::signing_timestamp_from_unix_us(us < 0 ? 0u : static_cast<uint64_t>(us));
      }),
      scheduler_(config.setpoint_period_ms, config.deadline_ms, now_ms),
      heartbeat_(config.heartbeat_period_ms, now_ms, true),
      tracker_(config.max_retries, config.status_timeout_ms) {}

void LinkSession::on_yaw_command(const link::YawSetpoint& setpoint, uint32_t now_ms) {
  scheduler_.on_command(setpoint, now_ms);
}

bool LinkSession::send_laser_command(link::LaserAction action, uint32_t now_ms) {
  if (!connected_) return false;
  link::Message msg{};
  msg.type = link::MessageType::kLaserCommand;
  msg.laser_command.action = action;
  if (!send_message(&msg, now_ms)) return false;
  ++counters_.laser_commands_sent;
  return true;
}

void LinkSession::set_connected(bool connected) {
  if (connected && !connected_) {
    tracker_.clear();
    scheduler_.send_now();
  }
  connected_ = connected;
}

bool LinkSession::send_bytes(link::MessageType type, const uint8_t* message, size_t length,
                             uint8_t attempts, uint32_t now_ms) {
  const bool xbee = config_.transport == Transport::kXbee;
  // Signed at each transmission (a retry gets a fresh timestamp); the tracker keeps the
  // unsigned bytes.
  uint8_t signed_message[link::kMaxRfPayload];
  const uint8_t* rf = message;
  size_t rf_n = length;
  if (signer_.enabled()) {
    if (signer_.sign(message, length, signing_clock_(), signed_message, sizeof(signed_message),
                     &rf_n) != core::Status::kOk) {
      ++counters_.write_errors;
      return false;
    }
    rf = signed_message;
  }
  link::TransmitRequest req{};
  req.frame_id = xbee ? tracker_.next_frame_id() : 0;
  req.destination64 = config_.destination64;
  req.destination16 = link::kUnknown16;
  req.broadcast_radius = 0;
  req.options = 0;
  req.rf_data = rf;
  req.rf_length = rf_n;
  uint8_t frame_data[link::kMaxFrameData];
  size_t frame_n = 0;
  uint8_t encoded[link::kMaxEncodedFrame];
  size_t encoded_n = 0;
  if (link::encode_transmit_request(req, frame_data, sizeof(frame_data), &frame_n) !=
          core::Status::kOk ||
      link::encode_frame(frame_data, frame_n, config_.api_mode, encoded, sizeof(encoded),
                         &encoded_n) != core::Status::kOk) {
    ++counters_.write_errors;
    return false;
  }
  if (!sink_(encoded, encoded_n)) {
    ++counters_.write_errors;
    return false;
  }
  ++counters_.frames_sent;
  if (xbee) tracker_.track(req.frame_id, type, message, length, attempts, now_ms);
  return true;
}

void LinkSession::send_again(const Resend& r, uint32_t now_ms) {
  // The same message, but a set-point's age_ms grows by the time since it was last sent.
  link::Message msg{};
  link::MessageReject why = link::MessageReject::kTooShort;
  uint8_t aged[link::kMaxRfPayload];
  size_t aged_n = 0;
  if (r.type == link::MessageType::kYawSetpoint &&
      link::decode_message(r.message, r.length, &msg, &why) == core::Status::kOk) {
    const uint32_t age = msg.yaw_setpoint.age_ms + elapsed_ms(r.sent_ms, now_ms);
    msg.yaw_setpoint.age_ms = static_cast<uint16_t>(std::min<uint32_t>(age, 0xFFFFu));
    if (link::encode_message(msg, aged, sizeof(aged), &aged_n) == core::Status::kOk) {
      send_bytes(r.type, aged, aged_n, static_cast<uint8_t>(r.attempts + 1), now_ms);
      return;
    }
  }
  send_bytes(r.type, r.message, r.length, static_cast<uint8_t>(r.attempts + 1), now_ms);
}

bool LinkSession::send_message(link::Message* msg, uint32_t now_ms) {
  msg->flags = 0;
  msg->sequence = sequence_++;
  uint8_t bytes[link::kMaxRfPayload];
  size_t n = 0;
  if (link::encode_message(*msg, bytes, sizeof(bytes), &n) != core::Status::kOk) {
    ++counters_.write_errors;
    return false;
  }
  return send_bytes(msg->type, bytes, n, 1, now_ms);
}

void LinkSession::tick(uint32_t now_ms, uint32_t wall_ms) {
  if (parser_.poll(now_ms)) {
    // A partial frame timed out; counted by the parser.
  }
  const SetpointDecision d = scheduler_.poll(now_ms, wall_ms);
  if (!connected_) return;
  if (d.send) {
    link::Message msg{};
    msg.type = link::MessageType::kYawSetpoint;
    msg.yaw_setpoint = d.setpoint;
    if (send_message(&msg, now_ms)) {
      ++counters_.setpoints_sent;
      if (d.neutral) ++counters_.neutral_sent;
    }
  }
  if (heartbeat_.due(now_ms)) {
    link::Message msg{};
    msg.type = link::MessageType::kHeartbeat;
    msg.heartbeat.sender_ms = now_ms == 0 ? 1u : now_ms;
    msg.heartbeat.echo_ms = peer_heartbeat_ms_;
    if (send_message(&msg, now_ms)) ++counters_.heartbeats_sent;
  }
  if (config_.transport == Transport::kXbee) {
    tracker_.expire(now_ms, [&](const Resend& r) { send_again(r, now_ms); });
  }
}

bool LinkSession::send_neutral(uint32_t now_ms, uint32_t wall_ms) {
  if (!connected_) return false;
  link::Message msg{};
  msg.type = link::MessageType::kYawSetpoint;
  msg.yaw_setpoint = link::neutral_setpoint(wall_ms);
  if (!send_message(&msg, now_ms)) return false;
  ++counters_.setpoints_sent;
  ++counters_.neutral_sent;
  return true;
}

uint32_t LinkSession::wait_ms(uint32_t now_ms) const {
  uint32_t wait = std::min(scheduler_.wait_ms(now_ms), heartbeat_.wait_ms(now_ms));
  if (config_.transport == Transport::kXbee && tracker_.in_flight() > 0) {
    wait = std::min(wait, config_.status_timeout_ms / 4 + 1);
  }
  return std::min(wait, config_.frame_timeout_ms);
}

void LinkSession::on_bytes(const uint8_t* data, size_t n, uint32_t now_ms) {
  for (size_t i = 0; i < n; ++i) {
    if (parser_.feed(data[i], now_ms)) on_frame(parser_.data(), parser_.size(), now_ms);
  }
}

void LinkSession::on_frame(const uint8_t* frame, size_t n, uint32_t now_ms) {
  const uint8_t api = frame[0];
  if (api == static_cast<uint8_t>(link::ApiId::kTransmitStatus)) {
    link::TransmitStatus status{};
    if (config_.transport != Transport::kXbee ||
        link::decode_transmit_status(frame, n, &status) != core::Status::kOk) {
      ++counters_.frames_ignored;
      return;
    }
    Resend resend;
    if (tracker_.on_status(status.frame_id, status.delivery_status, &resend) ==
        DeliveryOutcome::kRetry) {
      send_again(resend, now_ms);
    }
    return;
  }
  const uint8_t* rf = nullptr;
  size_t rf_n = 0;
  if (link::rf_payload(frame, n, &rf, &rf_n) != core::Status::kOk) {
    ++counters_.frames_ignored;
    return;
  }
  link::Message msg{};
  link::MessageReject why = link::MessageReject::kTooShort;
  if (link::decode_message(rf, rf_n, &msg, &why) != core::Status::kOk ||
      !signer_.accept(rf, rf_n, &why)) {
    const size_t index = static_cast<size_t>(why);
    if (index < link::kMessageRejectCount) ++counters_.messages_rejected[index];
    last_message_reject_ = why;
    return;
  }
  ++counters_.messages_good;
  // The firmware numbers every message it sends, whatever its type.
  if (have_peer_sequence_) {
    const uint16_t skipped = static_cast<uint16_t>(msg.sequence - peer_sequence_ - 1u);
    if (skipped < 0x8000u) counters_.sequence_gaps += skipped;
  }
  have_peer_sequence_ = true;
  peer_sequence_ = msg.sequence;
  on_message(msg, now_ms);
}

void LinkSession::on_message(const link::Message& msg, uint32_t now_ms) {
  switch (msg.type) {
    case link::MessageType::kFirmwareTelemetry:
      ++counters_.telemetry_received;
      if (handlers_.on_telemetry) handlers_.on_telemetry(msg.firmware_telemetry, msg.sequence);
      break;
    case link::MessageType::kNavObstacles:
      ++counters_.nav_obstacles_received;
      if (handlers_.on_nav_obstacles) handlers_.on_nav_obstacles(msg.nav_obstacles, msg.sequence);
      break;
    case link::MessageType::kNavSummary:
      ++counters_.nav_summaries_received;
      if (handlers_.on_nav_summary) handlers_.on_nav_summary(msg.nav_summary, msg.sequence);
      break;
    case link::MessageType::kHeartbeat:
      ++counters_.heartbeats_received;
      rtt_.on_echo(msg.heartbeat.echo_ms, now_ms);
      peer_heartbeat_ms_ = msg.heartbeat.sender_ms;
      break;
    case link::MessageType::kYawSetpoint:
    case link::MessageType::kLaserCommand: ++counters_.messages_unexpected; break;
  }
}

}  // namespace gateway
}  // namespace pasillo
