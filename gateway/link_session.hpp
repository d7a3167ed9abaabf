// The gateway's side of the link, free of DDS and of the device: set-points
// (SetpointScheduler), heartbeats and laser commands out as XBee Transmit
// Requests (frame ids and retries through DeliveryTracker on the xbee
// transport, frame id 0 on uart); frames in through core::link::FrameParser
// (Receive Packet 0x90 and Transmit Request 0x10 both carry messages,
// Transmit Status 0x8B reports delivery); counters for rt/link_status.
// With signing enabled every message (and every retry, with a fresh
// timestamp) is signed, and only authentic, fresh messages from the
// firmware's link id are used; the others are counted by MessageReject.
// Driven by the caller's millisecond clock, so it is tested with a fake one.
#ifndef PASILLO_GATEWAY_LINK_SESSION_HPP
#define PASILLO_GATEWAY_LINK_SESSION_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>

#include "core/link/message_signing.hpp"
#include "core/link/messages.hpp"
#include "core/link/xbee_frame.hpp"
#include "gateway/delivery_tracker.hpp"
#include "gateway/gateway_config.hpp"
#include "gateway/round_trip.hpp"
#include "gateway/setpoint_scheduler.hpp"

namespace pasillo {
namespace gateway {

/// Counters since construction [events].
struct LinkCounters {
  uint32_t frames_sent = 0;     ///< API frames handed to the line
  uint32_t frames_ignored = 0;  ///< good frames of other API ids (AT responses, ...)
  uint32_t messages_good = 0;   ///< application messages decoded
  uint32_t messages_rejected[core::link::kMessageRejectCount] =
      {};                            ///< by MessageReject, signing too
  uint32_t messages_unexpected = 0;  ///< good messages of a ground -> firmware type
  uint32_t setpoints_sent = 0;       ///< YawSetpoint messages (first transmissions)
  uint32_t neutral_sent = 0;         ///< of which neutral
  uint32_t heartbeats_sent = 0;      ///< Heartbeat messages
  uint32_t laser_commands_sent = 0;  ///< LaserCommand messages
  uint32_t telemetry_received = 0;   ///< FirmwareTelemetry messages
  /// Sequence numbers skipped by the firmware's messages (one counter for every type the
  /// firmware sends: telemetry, heartbeat replies, navigation) [messages]
  uint32_t sequence_gaps = 0;
  uint32_t nav_summaries_received = 0;  ///< NavSummary messages
  uint32_t nav_obstacles_received = 0;  ///< NavObstacles messages
  uint32_t heartbeats_received = 0;     ///< Heartbeat messages
  uint32_t write_errors = 0;            ///< frames the line did not take
  /// Sum of messages_rejected.
  uint32_t messages_bad() const;
};

/// What the firmware sent, for the DDS side.
struct LinkHandlers {
  std::function<void(const core::link::FirmwareTelemetry&, uint16_t sequence)> on_telemetry;
  std::function<void(const core::link::NavSummary&, uint16_t sequence)> on_nav_summary;
  /// The obstacles of the scan whose NavSummary follows.
  std::function<void(const core::link::NavObstacles&, uint16_t sequence)> on_nav_obstacles;
};

class LinkSession {
 public:
  /// Writes encoded frame bytes to the line; false when the line did not take them.
  using Sink = std::function<bool(const uint8_t* data, size_t n)>;
  /// Signing time: [10 us since 2015-01-01] (the default reads the system clock).
  using SigningClock = std::function<uint64_t()>;

  /// A session with `config` (valid), starting at `now_ms` in alarm (neutral set-points).
  LinkSession(const GatewayConfig& config, uint32_t now_ms, Sink sink, LinkHandlers handlers);

  /// A valid yaw command arrived: sent at the next tick(), clears the alarm.
  void on_yaw_command(const core::link::YawSetpoint& setpoint, uint32_t now_ms);
  /// Sends a laser command now (when connected; else it is dropped and false returned).
  bool send_laser_command(core::link::LaserAction action, uint32_t now_ms);
  /// Bytes read from the line at `now_ms`.
  void on_bytes(const uint8_t* data, size_t n, uint32_t now_ms);
  /// Runs what is due at `now_ms`: set-point, heartbeat, retries, partial-frame timeout;
  /// `wall_ms` stamps a neutral set-point (ground time, low 32 bits) [ms].
  void tick(uint32_t now_ms, uint32_t wall_ms);
  /// Sends one neutral set-point at once (when connected), e.g. before a graceful exit.
  bool send_neutral(uint32_t now_ms, uint32_t wall_ms);
  /// Milliseconds until tick() has something to do [ms].
  uint32_t wait_ms(uint32_t now_ms) const;
  /// The line is open (true) or lost (false); re-opened: messages in flight are forgotten and
  /// the set-point is sent at once. While closed nothing is sent, the deadline still runs.
  void set_connected(bool connected);
  bool connected() const { return connected_; }

  /// The signing clock now [10 us since 2015-01-01].
  uint64_t signing_time() const { return signing_clock_(); }
  /// Replaces the signing clock (tests).
  void set_signing_clock(SigningClock clock) { signing_clock_ = std::move(clock); }
  /// Signing continues after `timestamp` (restored from the state file) [10 us].
  void resume_signing_after(uint64_t timestamp) { signer_.resume_after(timestamp); }
  const core::link::LinkSigner& signer() const { return signer_; }

  const LinkCounters& counters() const { return counters_; }
  const core::link::FrameStats& frame_stats() const { return parser_.stats(); }
  const DeliveryCounters& delivery() const { return tracker_.counters(); }
  const RoundTrip& round_trip() const { return rtt_; }
  const SetpointScheduler& scheduler() const { return scheduler_; }
  /// The last reason the frame parser rejected bytes (valid when frame_stats() has any).
  core::link::FrameReject last_frame_reject() const { return parser_.last_reject(); }
  /// The last reason a message was rejected.
  core::link::MessageReject last_message_reject() const { return last_message_reject_; }

 private:
  bool send_message(core::link::Message* msg, uint32_t now_ms);
  void send_again(const Resend& r, uint32_t now_ms);
  bool send_bytes(core::link::MessageType type, const uint8_t* message, size_t length,
                  uint8_t attempts, uint32_t now_ms);
  void on_frame(const uint8_t* frame, size_t n, uint32_t now_ms);
  void on_message(const core::link::Message& msg, uint32_t now_ms);

  GatewayConfig config_;
  Sink sink_;
  LinkHandlers handlers_;
  bool connected_ = false;
  uint16_t sequence_ = 0;
  uint32_t peer_heartbeat_ms_ = 0;
  bool have_peer_sequence_ = false;
  uint16_t peer_sequence_ = 0;  // of the firmware's last message
  core::link::MessageReject last_message_reject_ = core::link::MessageReject::kTooShort;
  core::link::FrameParser parser_;
  core::link::LinkSigner signer_;
  SigningClock signing_clock_;
  SetpointScheduler scheduler_;
  PeriodicTimer heartbeat_;
  DeliveryTracker tracker_;
  RoundTrip rtt_;
  LinkCounters counters_;
};

}  // namespace gateway
}  // namespace pasillo

#endif  // PASILLO_GATEWAY_LINK_SESSION_HPP
