// Drives the firmware's per-message link work, one call per message, so that
// callgrind counts the instructions inside it
// (tests/bench/count_signing_instructions.sh): decode + verify of signed
// YawSetpoints (genuine or forged), decode of unsigned ones (the cost before
// signing), and the signing of a FirmwareTelemetry. Usage:
//   signing_instructions verify|forged|unsigned|sign [N]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/link/message_signing.hpp"
#include "core/link/messages.hpp"

namespace {

namespace link = pasillo::core::link;

struct Bytes {
  uint8_t data[link::kMaxRfPayload];
  size_t n;
};

link::SigningConfig config(uint8_t seed, uint8_t link_id, uint8_t peer) {
  link::SigningConfig c;
  c.enabled = true;
  for (size_t i = 0; i < link::kLinkKeySize; ++i) c.key[i] = static_cast<uint8_t>(seed + 5 * i);
  c.link_id = link_id;
  c.peer_link_id = peer;
  return c;
}

Bytes encode(const link::Message& m) {
  Bytes b{};
  if (link::encode_message(m, b.data, sizeof(b.data), &b.n) != pasillo::core::Status::kOk) {
    std::abort();
  }
  return b;
}

link::Message setpoint(uint16_t seq) {
  link::Message m{};
  m.type = link::MessageType::kYawSetpoint;
  m.sequence = seq;
  m.yaw_setpoint.yaw_rad = 0.001f * static_cast<float>(seq % 500);
  m.yaw_setpoint.yaw_rate_limit_rad_s = 3.0f;
  m.yaw_setpoint.stamp_ms = seq * 100u;
  m.yaw_setpoint.method = 2;
  return m;
}

}  // namespace

// The measured unit on the receive side: what LinkEndpoint::feed does once a frame is complete.
extern "C" __attribute__((noinline)) bool pasillo_link_message(link::LinkSigner* signer,
                                                               const Bytes* b) {
  link::Message msg;
  link::MessageReject why = link::MessageReject::kTooShort;
  return link::decode_message(b->data, b->n, &msg, &why) == pasillo::core::Status::kOk &&
         signer->accept(b->data, b->n, &why);
}

// The measured unit on the send side: signing an encoded telemetry message.
extern "C" __attribute__((noinline)) size_t pasillo_sign_message(link::LinkSigner* signer,
                                                                 const Bytes* plain, Bytes* out) {
  out->n = 0;
  signer->sign(plain->data, plain->n, 0u, out->data, sizeof(out->data), &out->n);
  return out->n;
}

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s verify|forged|unsigned|sign [N]\n", argv[0]);
    return 2;
  }
  const char* mode = argv[1];
  const int n = argc == 3 ? std::atoi(argv[2]) : 1000;
  if (n <= 0) {
    std::fprintf(stderr, "N must be positive\n");
    return 2;
  }
  link::LinkSigner ground(config(1, 0, 1));
  link::LinkSigner forger(config(2, 0, 1));
  link::LinkSigner firmware(config(1, 1, 0));
  link::LinkSigner plain_firmware(link::SigningConfig{});
  std::vector<Bytes> messages(static_cast<size_t>(n));
  long ok = 0;
  if (std::strcmp(mode, "sign") == 0) {
    link::Message t{};
    t.type = link::MessageType::kFirmwareTelemetry;
    t.firmware_telemetry.pulse_us = 1500;
    const Bytes plain = encode(t);
    for (int i = 0; i < n; ++i) {
      ok += pasillo_sign_message(&firmware, &plain, &messages[static_cast<size_t>(i)]) > 0 ? 1 : 0;
    }
  } else {
    const bool unsigned_mode = std::strcmp(mode, "unsigned") == 0;
    const bool forged = std::strcmp(mode, "forged") == 0;
    if (!unsigned_mode && !forged && std::strcmp(mode, "verify") != 0) {
      std::fprintf(stderr, "unknown mode '%s'\n", mode);
      return 2;
    }
    for (int i = 0; i < n; ++i) {
      const Bytes plain = encode(setpoint(static_cast<uint16_t>(i)));
      Bytes& b = messages[static_cast<size_t>(i)];
      if (unsigned_mode) {
        b = plain;
      } else {
        link::LinkSigner& s = forged ? forger : ground;
        s.sign(plain.data, plain.n, 1000u * static_cast<uint64_t>(i + 1), b.data, sizeof(b.data),
               &b.n);
      }
    }
    link::LinkSigner& rx = unsigned_mode ? plain_firmware : firmware;
    for (const Bytes& b : messages) ok += pasillo_link_message(&rx, &b) ? 1 : 0;
  }
  std::printf("messages %d accepted %ld bytes %zu\n", n, ok, messages[0].n);
  return 0;
}
