// XbeeRadio: host frames -> air and AT answers; air -> Receive Packets.
#include "components/xbee_emulator/xbee_radio.hpp"

#include <utility>

#include "core/link/xbee_api.hpp"

namespace pasillo {
namespace xbee {
namespace {

namespace link = core::link;

constexpr uint8_t kAtOk = 0;
constexpr uint8_t kAtError = 1;
constexpr uint8_t kAtInvalidCommand = 2;
constexpr uint8_t kAtInvalidParameter = 3;
constexpr uint8_t kRxAcknowledged = 0x01u;  // Receive Packet options
constexpr uint8_t kRxBroadcast = 0x02u;

void put_be(uint64_t value, int bytes, uint8_t* out) {
  for (int i = 0; i < bytes; ++i) {
    out[i] = static_cast<uint8_t>((value >> (8 * (bytes - 1 - i))) & 0xFFu);
  }
}

uint64_t get_be(const uint8_t* in, size_t bytes) {
  uint64_t v = 0;
  for (size_t i = 0; i < bytes; ++i) v = (v << 8) | in[i];
  return v;
}

}  // namespace

XbeeRadio::XbeeRadio(const RadioConfig& config, Air air)
    : config_(config),
      air_(std::move(air)),
      parser_(std::make_unique<link::FrameParser>(config.api_mode)) {}

void XbeeRadio::on_host_bytes(const uint8_t* data, size_t n, uint32_t now_ms) {
  for (size_t i = 0; i < n; ++i) {
    const bool good = parser_->feed(data[i], now_ms);
    stats_.frames_bad = parser_rejects_base_ + parser_->stats().total_rejected();
    if (good) {
      ++stats_.frames_good;
      on_frame(parser_->data(), parser_->size());
    }
  }
  if (parser_->poll(now_ms))
    stats_.frames_bad = parser_rejects_base_ + parser_->stats().total_rejected();
}

void XbeeRadio::on_frame(const uint8_t* frame, size_t n) {
  switch (frame[0]) {
    case static_cast<uint8_t>(link::ApiId::kTransmitRequest): on_transmit_request(frame, n); break;
    case static_cast<uint8_t>(link::ApiId::kAtCommand): on_at_command(frame, n); break;
    default: ++stats_.frames_unsupported; break;
  }
}

void XbeeRadio::on_transmit_request(const uint8_t* frame, size_t n) {
  link::TransmitRequest req{};
  if (link::decode_transmit_request(frame, n, &req) != core::Status::kOk) {
    ++stats_.frames_malformed;
    return;
  }
  ++stats_.tx_requests;
  uint8_t status = kDeliveryTooLarge;
  if (req.rf_length <= kMaxRfData) {
    RfPacket packet{
        config_.address64, config_.address16,
        req.destination64, config_.pan_id,
        config_.channel,   std::vector<uint8_t>(req.rf_data, req.rf_data + req.rf_length)};
    status = air_ ? air_(packet) : kDeliveryNotFound;
  }
  if (status == kDeliverySuccess) {
    ++stats_.tx_delivered;
  } else {
    ++stats_.tx_failed;
  }
  if (req.frame_id == 0) return;  // no status wanted
  link::TransmitStatus ts{};
  ts.frame_id = req.frame_id;
  ts.destination16 = status == kDeliverySuccess ? 0x0000u : link::kUnknown16;
  ts.retries = status == kDeliveryNetworkAck ? 3u : 0u;
  ts.delivery_status = status;
  ts.discovery_status = 0;
  uint8_t out[link::kMaxFrameData];
  size_t out_n = 0;
  if (link::encode_transmit_status(ts, out, sizeof(out), &out_n) == core::Status::kOk) {
    send_frame(out, out_n);
  }
}

void XbeeRadio::on_at_command(const uint8_t* frame, size_t n) {
  link::AtCommand cmd{};
  if (link::decode_at_command(frame, n, &cmd) != core::Status::kOk) {
    ++stats_.frames_malformed;
    return;
  }
  ++stats_.at_commands;
  const char a = cmd.command[0];
  const char b = cmd.command[1];
  const bool set = cmd.parameter_length > 0;
  uint8_t data[8];
  size_t data_n = 0;
  uint8_t status = kAtOk;
  link::ApiMode new_mode = config_.api_mode;
  if (a == 'A' && b == 'P') {
    if (set) {
      const uint64_t v = get_be(cmd.parameter, cmd.parameter_length);
      if (cmd.parameter_length != 1 || (v != 1 && v != 2)) {
        status = kAtInvalidParameter;
      } else {
        new_mode = static_cast<link::ApiMode>(v);
      }
    } else {
      data[0] = static_cast<uint8_t>(config_.api_mode);
      data_n = 1;
    }
  } else if (a == 'S' && (b == 'H' || b == 'L')) {
    if (set) {
      status = kAtError;  // read-only
    } else {
      put_be(b == 'H' ? (config_.address64 >> 32) : (config_.address64 & 0xFFFFFFFFull), 4, data);
      data_n = 4;
    }
  } else if ((a == 'M' && b == 'Y') || (a == 'I' && b == 'D')) {
    uint16_t* field = a == 'M' ? &config_.address16 : &config_.pan_id;
    if (set) {
      if (cmd.parameter_length > 2) {
        status = kAtInvalidParameter;
      } else {
        *field = static_cast<uint16_t>(get_be(cmd.parameter, cmd.parameter_length));
      }
    } else {
      put_be(*field, 2, data);
      data_n = 2;
    }
  } else if (a == 'C' && b == 'H') {
    if (set) {
      const uint64_t v = get_be(cmd.parameter, cmd.parameter_length);
      if (cmd.parameter_length != 1 || v < 0x0B || v > 0x1A) {
        status = kAtInvalidParameter;
      } else {
        config_.channel = static_cast<uint8_t>(v);
      }
    } else {
      data[0] = config_.channel;
      data_n = 1;
    }
  } else {
    status = kAtInvalidCommand;
  }
  if (cmd.frame_id != 0) {
    link::AtResponse resp{};
    resp.frame_id = cmd.frame_id;
    resp.command[0] = a;
    resp.command[1] = b;
    resp.status = status;
    resp.data = data;
    resp.data_length = data_n;
    uint8_t out[link::kMaxFrameData];
    size_t out_n = 0;
    if (link::encode_at_response(resp, out, sizeof(out), &out_n) == core::Status::kOk) {
      send_frame(out, out_n);
    }
  }
  if (new_mode != config_.api_mode) {
    // Applied after the answer, as an AT command frame applies its change at once.
    config_.api_mode = new_mode;
    parser_rejects_base_ += parser_->stats().total_rejected();
    parser_ = std::make_unique<link::FrameParser>(new_mode);
  }
}

bool XbeeRadio::on_air(const RfPacket& packet) {
  const bool broadcast = packet.destination64 == link::kBroadcast64;
  if (packet.source64 == config_.address64) return false;
  if (!broadcast && !config_.promiscuous && packet.destination64 != config_.address64) {
    return false;
  }
  if (packet.pan_id != config_.pan_id || packet.channel != config_.channel) return false;
  link::ReceivePacket rx{};
  rx.source64 = packet.source64;
  rx.source16 = packet.source16;
  rx.options = broadcast ? kRxBroadcast : kRxAcknowledged;
  rx.rf_data = packet.data.data();
  rx.rf_length = packet.data.size();
  uint8_t out[link::kMaxFrameData];
  size_t out_n = 0;
  if (link::encode_receive_packet(rx, out, sizeof(out), &out_n) != core::Status::kOk) return false;
  send_frame(out, out_n);
  ++stats_.rx_delivered;
  return true;
}

void XbeeRadio::send_frame(const uint8_t* frame_data, size_t n) {
  uint8_t encoded[link::kMaxEncodedFrame];
  size_t encoded_n = 0;
  if (link::encode_frame(frame_data, n, config_.api_mode, encoded, sizeof(encoded), &encoded_n) !=
      core::Status::kOk) {
    return;
  }
  host_out_.insert(host_out_.end(), encoded, encoded + encoded_n);
}

void XbeeRadio::take_host_output(std::vector<uint8_t>* out) {
  out->insert(out->end(), host_out_.begin(), host_out_.end());
  host_out_.clear();
}

}  // namespace xbee
}  // namespace pasillo
