// The firmware's end of the XBee link: bytes in -> frames (0x90 Receive
// Packet or 0x10 Transmit Request) -> application messages, every rejection
// counted; with signing enabled only authentic, fresh messages from the
// ground's link id pass (core/link/message_signing.hpp); messages out (signed
// when enabled) -> Transmit Request 0x10 frames in a transmit queue drained
// into the SCI port without blocking.
#ifndef PASILLO_FIRMWARE_APP_LINK_ENDPOINT_HPP
#define PASILLO_FIRMWARE_APP_LINK_ENDPOINT_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/params.hpp"
#include "core/common/status.hpp"
#include "core/link/message_signing.hpp"
#include "core/link/messages.hpp"
#include "core/link/xbee_api.hpp"
#include "core/link/xbee_frame.hpp"
#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace firmware {

/// Link parameters. Ranges and docs: kLinkParams.
struct LinkConfig {
  core::link::ApiMode api_mode = core::link::ApiMode::kEscaped;  ///< radio AP setting (1 or 2)
  uint64_t ground_address64 = core::link::kBroadcast64;  ///< destination of every frame sent
  uint32_t frame_timeout_ms = 100u;     ///< [ms] inter-byte timeout of a partial frame
  uint32_t telemetry_period_ms = 200u;  ///< [ms] FirmwareTelemetry period (5 Hz)

  /// Ok, or the offending field and why: kLinkParams' check.
  core::ConfigCheck validate() const;
};

/// The description of LinkConfig (firmware_config.cpp).
extern const core::ParamTable kLinkParams;

/// Transmit queue capacity [bytes] (several encoded frames).
constexpr size_t kLinkTxQueueBytes = 512u;

/// Counters since boot.
struct LinkStats {
  uint32_t messages_good;  ///< messages accepted
  uint32_t frame_rejects;  ///< frames the XBee parser dropped (checksum, length, ...)
  uint32_t message_rejects[core::link::kMessageRejectCount];  ///< by MessageReject (signing too)
  uint32_t unexpected_messages;  ///< valid messages of a type the firmware does not take
  uint32_t ignored_frames;       ///< good frames that carry no RF data (e.g. 0x8B)
  uint32_t tx_messages;          ///< messages queued for sending
  uint32_t tx_dropped;           ///< messages dropped: transmit queue full

  /// Everything rejected: frames, messages and unexpected types.
  uint32_t bad() const;
};

/// Frame parser, message codec and transmit queue of one link.
class LinkEndpoint {
 public:
  /// `signing` is not kept: only its HMAC pad states (LinkSigner).
  explicit LinkEndpoint(const LinkConfig& config,
                        const core::link::SigningConfig& signing = core::link::SigningConfig());

  /// Feeds one received byte at now_ms [ms]; true when it completed a valid
  /// message for the firmware (YawSetpoint, Heartbeat, LaserCommand) in *out
  /// (signing enabled: authentic and fresh as well).
  bool feed(uint8_t byte, uint32_t now_ms, core::link::Message* out);
  /// Drops a stale partial frame (call when no byte arrived) [ms].
  void poll(uint32_t now_ms);

  /// Encodes msg (with the next sequence number; signed when enabled) into the
  /// transmit queue; false (counted in tx_dropped) when it does not fit.
  bool send(core::link::Message msg);
  /// Writes queued bytes into the port as far as it takes them; bytes written.
  size_t flush(hal::SciPort& port);
  /// Bytes waiting in the transmit queue [bytes].
  size_t pending() const { return tx_count_; }

  /// Counters.
  const LinkStats& stats() const { return stats_; }
  /// The reason of the last message rejection (valid once some was counted).
  core::link::MessageReject last_message_reject() const { return last_reject_; }
  /// The signing state (timestamps sent / accepted).
  const core::link::LinkSigner& signer() const { return signer_; }

 private:
  void count_frame_rejects();
  void count_reject(core::link::MessageReject why);
  bool enqueue(const uint8_t* bytes, size_t n);

  LinkConfig config_;
  core::link::FrameParser parser_;
  core::link::LinkSigner signer_;
  uint32_t parser_rejects_seen_;
  uint16_t sequence_;
  LinkStats stats_;
  core::link::MessageReject last_reject_;
  uint8_t tx_[kLinkTxQueueBytes];
  size_t tx_head_;   // next byte to send
  size_t tx_count_;  // bytes queued
};

}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_APP_LINK_ENDPOINT_HPP
