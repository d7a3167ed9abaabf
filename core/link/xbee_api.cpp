// Encoders and decoders of the five XBee API frame types pasillo uses
// (frame data only: API identifier first, multi-byte fields big-endian).
#include "core/link/xbee_api.hpp"

namespace pasillo {
namespace core {
namespace link {

namespace {

// Fixed bytes before the variable part, API identifier included [bytes].
constexpr size_t kTransmitRequestHeader = 14u;
constexpr size_t kReceivePacketHeader = 12u;
constexpr size_t kTransmitStatusSize = 7u;
constexpr size_t kAtCommandHeader = 4u;
constexpr size_t kAtResponseHeader = 5u;

void put_be64(uint64_t v, uint8_t* out) {
  for (int i = 0; i < 8; ++i) out[i] = static_cast<uint8_t>((v >> (56 - 8 * i)) & 0xFFu);
}
void put_be16(uint16_t v, uint8_t* out) {
  out[0] = static_cast<uint8_t>(v >> 8);
  out[1] = static_cast<uint8_t>(v & 0xFFu);
}
uint64_t get_be64(const uint8_t* in) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | in[i];
  return v;
}
uint16_t get_be16(const uint8_t* in) {
  return static_cast<uint16_t>((in[0] << 8) | in[1]);
}

/// Checks the output arguments and the room for header + tail bytes.
Status check_out(uint8_t* out, size_t capacity, size_t* written, size_t header, const uint8_t* tail,
                 size_t tail_length) {
  if (written != nullptr) *written = 0;
  if (out == nullptr || written == nullptr || (tail == nullptr && tail_length != 0u)) {
    return Status::kInvalidArgument;
  }
  if (tail_length > capacity || capacity - tail_length < header) return Status::kBufferTooSmall;
  return Status::kOk;
}

void copy_tail(const uint8_t* tail, size_t n, uint8_t* out) {
  for (size_t i = 0; i < n; ++i) out[i] = tail[i];
}

bool has_id(const uint8_t* frame_data, size_t n, size_t min_size, ApiId id) {
  return frame_data != nullptr && n >= min_size && frame_data[0] == static_cast<uint8_t>(id);
}

}  // namespace

Status encode_transmit_request(const TransmitRequest& msg, uint8_t* out, size_t capacity,
                               size_t* written) {
  const Status s =
      check_out(out, capacity, written, kTransmitRequestHeader, msg.rf_data, msg.rf_length);
  if (s != Status::kOk) return s;
  out[0] = static_cast<uint8_t>(ApiId::kTransmitRequest);
  out[1] = msg.frame_id;
  put_be64(msg.destination64, out + 2);
  put_be16(msg.destination16, out + 10);
  out[12] = msg.broadcast_radius;
  out[13] = msg.options;
  copy_tail(msg.rf_data, msg.rf_length, out + kTransmitRequestHeader);
  *written = kTransmitRequestHeader + msg.rf_length;
  return Status::kOk;
}

Status encode_receive_packet(const ReceivePacket& msg, uint8_t* out, size_t capacity,
                             size_t* written) {
  const Status s =
      check_out(out, capacity, written, kReceivePacketHeader, msg.rf_data, msg.rf_length);
  if (s != Status::kOk) return s;
  out[0] = static_cast<uint8_t>(ApiId::kReceivePacket);
  put_be64(msg.source64, out + 1);
  put_be16(msg.source16, out + 9);
  out[11] = msg.options;
  copy_tail(msg.rf_data, msg.rf_length, out + kReceivePacketHeader);
  *written = kReceivePacketHeader + msg.rf_length;
  return Status::kOk;
}

Status encode_transmit_status(const TransmitStatus& msg, uint8_t* out, size_t capacity,
                              size_t* written) {
  const Status s = check_out(out, capacity, written, kTransmitStatusSize, nullptr, 0u);
  if (s != Status::kOk) return s;
  out[0] = static_cast<uint8_t>(ApiId::kTransmitStatus);
  out[1] = msg.frame_id;
  put_be16(msg.destination16, out + 2);
  out[4] = msg.retries;
  out[5] = msg.delivery_status;
  out[6] = msg.discovery_status;
  *written = kTransmitStatusSize;
  return Status::kOk;
}

Status encode_at_command(const AtCommand& msg, uint8_t* out, size_t capacity, size_t* written) {
  const Status s =
      check_out(out, capacity, written, kAtCommandHeader, msg.parameter, msg.parameter_length);
  if (s != Status::kOk) return s;
  out[0] = static_cast<uint8_t>(ApiId::kAtCommand);
  out[1] = msg.frame_id;
  out[2] = static_cast<uint8_t>(msg.command[0]);
  out[3] = static_cast<uint8_t>(msg.command[1]);
  copy_tail(msg.parameter, msg.parameter_length, out + kAtCommandHeader);
  *written = kAtCommandHeader + msg.parameter_length;
  return Status::kOk;
}

Status encode_at_response(const AtResponse& msg, uint8_t* out, size_t capacity, size_t* written) {
  const Status s = check_out(out, capacity, written, kAtResponseHeader, msg.data, msg.data_length);
  if (s != Status::kOk) return s;
  out[0] = static_cast<uint8_t>(ApiId::kAtResponse);
  out[1] = msg.frame_id;
  out[2] = static_cast<uint8_t>(msg.command[0]);
  out[3] = static_cast<uint8_t>(msg.command[1]);
  out[4] = msg.status;
  copy_tail(msg.data, msg.data_length, out + kAtResponseHeader);
  *written = kAtResponseHeader + msg.data_length;
  return Status::kOk;
}

Status decode_transmit_request(const uint8_t* frame_data, size_t n, TransmitRequest* out) {
  if (out == nullptr) return Status::kInvalidArgument;
  if (!has_id(frame_data, n, kTransmitRequestHeader, ApiId::kTransmitRequest)) {
    return Status::kMalformed;
  }
  out->frame_id = frame_data[1];
  out->destination64 = get_be64(frame_data + 2);
  out->destination16 = get_be16(frame_data + 10);
  out->broadcast_radius = frame_data[12];
  out->options = frame_data[13];
  out->rf_data = frame_data + kTransmitRequestHeader;
  out->rf_length = n - kTransmitRequestHeader;
  return Status::kOk;
}

Status decode_receive_packet(const uint8_t* frame_data, size_t n, ReceivePacket* out) {
  if (out == nullptr) return Status::kInvalidArgument;
  if (!has_id(frame_data, n, kReceivePacketHeader, ApiId::kReceivePacket)) {
    return Status::kMalformed;
  }
  out->source64 = get_be64(frame_data + 1);
  out->source16 = get_be16(frame_data + 9);
  out->options = frame_data[11];
  out->rf_data = frame_data + kReceivePacketHeader;
  out->rf_length = n - kReceivePacketHeader;
  return Status::kOk;
}

Status decode_transmit_status(const uint8_t* frame_data, size_t n, TransmitStatus* out) {
  if (out == nullptr) return Status::kInvalidArgument;
  if (!has_id(frame_data, n, kTransmitStatusSize, ApiId::kTransmitStatus) ||
      n != kTransmitStatusSize) {
    return Status::kMalformed;
  }
  out->frame_id = frame_data[1];
  out->destination16 = get_be16(frame_data + 2);
  out->retries = frame_data[4];
  out->delivery_status = frame_data[5];
  out->discovery_status = frame_data[6];
  return Status::kOk;
}

Status decode_at_command(const uint8_t* frame_data, size_t n, AtCommand* out) {
  if (out == nullptr) return Status::kInvalidArgument;
  if (!has_id(frame_data, n, kAtCommandHeader, ApiId::kAtCommand)) return Status::kMalformed;
  out->frame_id = frame_data[1];
  out->command[0] = static_cast<char>(frame_data[2]);
  out->command[1] = static_cast<char>(frame_data[3]);
  out->parameter = frame_data + kAtCommandHeader;
  out->parameter_length = n - kAtCommandHeader;
  return Status::kOk;
}

Status decode_at_response(const uint8_t* frame_data, size_t n, AtResponse* out) {
  if (out == nullptr) return Status::kInvalidArgument;
  if (!has_id(frame_data, n, kAtResponseHeader, ApiId::kAtResponse)) return Status::kMalformed;
  out->frame_id = frame_data[1];
  out->command[0] = static_cast<char>(frame_data[2]);
  out->command[1] = static_cast<char>(frame_data[3]);
  out->status = frame_data[4];
  out->data = frame_data + kAtResponseHeader;
  out->data_length = n - kAtResponseHeader;
  return Status::kOk;
}

Status rf_payload(const uint8_t* frame_data, size_t n, const uint8_t** rf_data, size_t* rf_length) {
  if (rf_data == nullptr || rf_length == nullptr) return Status::kInvalidArgument;
  *rf_data = nullptr;
  *rf_length = 0;
  if (frame_data == nullptr || n == 0u) return Status::kMalformed;
  if (frame_data[0] == static_cast<uint8_t>(ApiId::kTransmitRequest)) {
    TransmitRequest tx{};
    const Status s = decode_transmit_request(frame_data, n, &tx);
    if (s != Status::kOk) return s;
    *rf_data = tx.rf_data;
    *rf_length = tx.rf_length;
    return Status::kOk;
  }
  if (frame_data[0] == static_cast<uint8_t>(ApiId::kReceivePacket)) {
    ReceivePacket rx{};
    const Status s = decode_receive_packet(frame_data, n, &rx);
    if (s != Status::kOk) return s;
    *rf_data = rx.rf_data;
    *rf_length = rx.rf_length;
    return Status::kOk;
  }
  return Status::kMalformed;
}

}  // namespace link
}  // namespace core
}  // namespace pasillo
