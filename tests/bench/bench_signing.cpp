// Link signing on this host (docs/PERFORMANCE.md "Link signing"): HMAC-SHA256
// of one short message, decode + verify of a signed YawSetpoint (what the
// firmware does per received message), and the signing of a telemetry message.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "core/link/hmac_sha256.hpp"
#include "core/link/message_signing.hpp"
#include "core/link/messages.hpp"

namespace {

namespace link = pasillo::core::link;

link::SigningConfig bench_config(uint8_t link_id, uint8_t peer) {
  link::SigningConfig c;
  c.enabled = true;
  for (size_t i = 0; i < link::kLinkKeySize; ++i) c.key[i] = static_cast<uint8_t>(7 * i + 1);
  c.link_id = link_id;
  c.peer_link_id = peer;
  return c;
}

void BM_HmacSha256_27B(benchmark::State& state) {
  link::HmacSha256 h;
  const link::SigningConfig c = bench_config(0, 1);
  h.set_key(c.key, sizeof(c.key));
  uint8_t data[27] = {};
  uint8_t out[32];
  for (auto _ : state) {
    h.mac(data, sizeof(data), out);
    benchmark::DoNotOptimize(out);
    data[0] = out[0];
  }
}
BENCHMARK(BM_HmacSha256_27B);

void BM_DecodeAndVerifySignedSetpoint(benchmark::State& state) {
  link::LinkSigner ground(bench_config(0, 1));
  link::LinkSigner firmware(bench_config(1, 0));
  link::Message m{};
  m.type = link::MessageType::kYawSetpoint;
  m.yaw_setpoint.yaw_rad = 0.25f;
  m.yaw_setpoint.method = 2;
  uint8_t plain[link::kMaxRfPayload];
  size_t plain_n = 0;
  link::encode_message(m, plain, sizeof(plain), &plain_n);
  uint8_t msg[link::kMaxRfPayload];
  size_t n = 0;
  ground.sign(plain, plain_n, 1000u, msg, sizeof(msg), &n);
  for (auto _ : state) {
    link::Message out;
    link::MessageReject why;
    bool ok = link::decode_message(msg, n, &out, &why) == pasillo::core::Status::kOk;
    // Each is a replay after the first: the same work (tag checked before the timestamp).
    ok = firmware.accept(msg, n, &why) && ok;
    benchmark::DoNotOptimize(ok);
  }
}
BENCHMARK(BM_DecodeAndVerifySignedSetpoint);

void BM_SignTelemetry(benchmark::State& state) {
  link::LinkSigner firmware(bench_config(1, 0));
  link::Message m{};
  m.type = link::MessageType::kFirmwareTelemetry;
  uint8_t plain[link::kMaxRfPayload];
  size_t plain_n = 0;
  link::encode_message(m, plain, sizeof(plain), &plain_n);
  uint8_t msg[link::kMaxRfPayload];
  size_t n = 0;
  for (auto _ : state) {
    firmware.sign(plain, plain_n, 0u, msg, sizeof(msg), &n);
    benchmark::DoNotOptimize(msg);
  }
}
BENCHMARK(BM_SignTelemetry);

}  // namespace
