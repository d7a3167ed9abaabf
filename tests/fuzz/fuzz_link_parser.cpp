// libFuzzer target: arbitrary bytes into FrameParser in API modes 1 and 2
// (with inter-byte gaps derived from the input), checking the byte accounting,
// that every good frame re-encodes and parses back to itself, that every
// frame decoded as an XBee API frame or unsigned pasillo message re-encodes
// identically, and that a signed one goes through verification to a reason.
#include <stddef.h>
#include <stdint.h>

#include <cstdio>
#include <cstdlib>

#include "core/link/message_signing.hpp"
#include "core/link/messages.hpp"
#include "core/link/xbee_api.hpp"
#include "core/link/xbee_frame.hpp"

namespace plink = pasillo::core::link;
using pasillo::core::Status;

namespace {

#define check(cond)                                                                             \
  do {                                                                                          \
    if (!(cond)) {                                                                              \
      std::fprintf(stderr, "fuzz_link_parser: check failed at line %d: %s\n", __LINE__, #cond); \
      std::abort();                                                                             \
    }                                                                                           \
  } while (0)

bool same(const uint8_t* a, const uint8_t* b, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

/// A signed message that decodes has a signature block, and verification under a
/// key gives a verdict: accepted, or rejected for a signing reason (never unsigned).
void check_signed(const uint8_t* data, size_t n) {
  plink::SignatureFields fields{};
  check(plink::read_signature(data, n, &fields));
  plink::SigningConfig config;
  config.enabled = true;
  // The key and link ids of docs/LINK.md's worked example (the seed
  // yaw_setpoint_signed_*.bin): the firmware's end, accepting the gateway's link id 0.
  for (size_t i = 0; i < plink::kLinkKeySize; ++i) config.key[i] = static_cast<uint8_t>(i);
  config.link_id = 1;
  config.peer_link_id = 0;
  plink::LinkSigner signer(config);
  plink::MessageReject why = plink::MessageReject::kTooShort;
  if (!signer.accept(data, n, &why)) {
    check(why == plink::MessageReject::kUnknownLink || why == plink::MessageReject::kBadTag ||
          why == plink::MessageReject::kReplay);
  }
}

/// A message that decodes must encode back to exactly the same bytes.
void check_message(const uint8_t* data, size_t n) {
  plink::Message m{};
  plink::MessageReject why = plink::MessageReject::kTooShort;
  const Status s = plink::decode_message(data, n, &m, &why);
  if (s != Status::kOk) {
    check(static_cast<size_t>(why) < plink::kMessageRejectCount);
    check((s == Status::kChecksum) == (why == plink::MessageReject::kCrc));
    return;
  }
  if ((m.flags & plink::kMessageFlagSigned) != 0) {
    check_signed(data, n);
    return;
  }
  uint8_t out[plink::kMaxRfPayload];
  size_t written = 0;
  check(plink::encode_message(m, out, sizeof(out), &written) == Status::kOk);
  check(written == n && same(out, data, n));
}

template <typename T, typename Decode, typename Encode>
void check_api(const uint8_t* data, size_t n, Decode decode, Encode encode) {
  T msg{};
  if (decode(data, n, &msg) != Status::kOk) return;
  uint8_t out[plink::kMaxFrameData];
  size_t written = 0;
  check(encode(msg, out, sizeof(out), &written) == Status::kOk);
  check(written == n && same(out, data, n));
}

void check_frame(const plink::FrameParser& p) {
  const uint8_t* data = p.data();
  const size_t n = p.size();
  check(n >= 1 && n <= plink::kMaxFrameData);
  // Re-encoding gives a frame that a fresh parser accepts with the same data.
  uint8_t wire[plink::kMaxEncodedFrame];
  size_t w = 0;
  check(plink::encode_frame(data, n, p.mode(), wire, sizeof(wire), &w) == Status::kOk);
  plink::FrameParser q(p.mode());
  size_t good = 0;
  for (size_t i = 0; i < w; ++i) {
    if (q.feed(wire[i], 0)) {
      ++good;
      check(i + 1 == w && q.size() == n && same(q.data(), data, n));
    }
  }
  check(good == 1);
  check_api<plink::TransmitRequest>(data, n, plink::decode_transmit_request,
                                    plink::encode_transmit_request);
  check_api<plink::ReceivePacket>(data, n, plink::decode_receive_packet,
                                  plink::encode_receive_packet);
  check_api<plink::TransmitStatus>(data, n, plink::decode_transmit_status,
                                   plink::encode_transmit_status);
  check_api<plink::AtCommand>(data, n, plink::decode_at_command, plink::encode_at_command);
  check_api<plink::AtResponse>(data, n, plink::decode_at_response, plink::encode_at_response);
  const uint8_t* rf = nullptr;
  size_t rf_n = 0;
  if (plink::rf_payload(data, n, &rf, &rf_n) == Status::kOk) {
    check(rf >= data && rf + rf_n == data + n);
    check_message(rf, rf_n);
  }
}

void run(const uint8_t* data, size_t size, plink::ApiMode mode) {
  plink::FrameParser p(mode, 20);
  uint32_t now = 0xFFFFFF00u;  // wraps during long inputs
  uint32_t frames = 0;
  for (size_t i = 0; i < size; ++i) {
    // Gaps: mostly 1 ms, a gap beyond the timeout when the byte's low bits say so.
    now += (data[i] & 0x0Fu) == 0x0Fu ? 25u : 1u;
    if ((i & 7u) == 7u) p.poll(now);
    if (p.feed(data[i], now)) {
      ++frames;
      check_frame(p);
    }
    const plink::FrameStats& s = p.stats();
    check(static_cast<uint64_t>(s.good_bytes) + s.discarded_bytes + p.pending_bytes() == i + 1);
  }
  p.poll(now + 1000u);
  const plink::FrameStats& s = p.stats();
  check(s.good == frames);
  check(static_cast<uint64_t>(s.good_bytes) + s.discarded_bytes + p.pending_bytes() == size);
  if (mode == plink::ApiMode::kUnescaped)
    check(s.rejected[static_cast<size_t>(plink::FrameReject::kBadEscape)] == 0);
  if (s.total_rejected() > 0)
    check(static_cast<size_t>(p.last_reject()) < plink::kFrameRejectCount);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  run(data, size, plink::ApiMode::kUnescaped);
  run(data, size, plink::ApiMode::kEscaped);
  check_message(data, size);
  return 0;
}
