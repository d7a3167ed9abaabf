// libFuzzer target: arbitrary bytes as a sensor's replies to core::scip::Session.
// The input's first bytes pick the config (encoding, cluster, attempts) and,
// through control bytes, interleave init/start/stop commands and clock steps
// with the sensor bytes. Checks: no crash or sanitizer report, every delivered
// scan fits the storage and matches the configured geometry, every line the
// session writes is a complete command no longer than kMaxCommandLength + 1,
// and the session's counters and state stay consistent.
#include <stddef.h>
#include <stdint.h>

#include <cstdio>
#include <cstdlib>

#include "core/scip/session.hpp"

namespace scip = pasillo::core::scip;
using pasillo::core::link::LaserAction;
using pasillo::core::link::LaserStateCode;

namespace {

#define check(cond)                                                                              \
  do {                                                                                           \
    if (!(cond)) {                                                                               \
      std::fprintf(stderr, "fuzz_scip_session: check failed at line %d: %s\n", __LINE__, #cond); \
      std::abort();                                                                              \
    }                                                                                            \
  } while (0)

constexpr size_t kCapacity = 700;

struct Port : scip::SessionPort {
  size_t line = 0;
  uint32_t rate = 0;
  size_t write(const uint8_t* data, size_t n) override {
    for (size_t i = 0; i < n; ++i) {
      if (data[i] == '\n') {
        check(line > 0 && line <= scip::kMaxCommandLength);
        line = 0;
      } else {
        ++line;
      }
    }
    return n;
  }
  bool set_baud(uint32_t baud) override {
    check(scip::is_urg_rate(baud));
    rate = baud;
    return true;
  }
};

struct Sink : scip::ScanSink {
  const scip::Session* session = nullptr;
  uint32_t scans = 0;
  void on_scan(const scip::ScanDelivery& s) override {
    check(s.count <= kCapacity);
    check(s.count == s.geometry->count);
    check(s.count == session->config().readings());
    check(s.sensor_ms < (1u << 24));
    check(session->state() != LaserStateCode::kUninitialised);
    ++scans;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  scip::SessionConfig config;
  config.three_char = (data[0] & 1u) != 0;
  config.cluster = static_cast<uint8_t>((data[0] >> 1) & 3u);
  config.attempts = static_cast<uint8_t>(1u + ((data[0] >> 3) & 3u));
  config.probe_all_rates = (data[0] & 0x20u) != 0;
  config.max_consecutive_errors = static_cast<uint16_t>(1u + data[1] % 8u);
  config.reply_timeout_ms = 50u;
  config.scan_timeout_ms = 200u;
  if (!config.validate().is_ok()) return 0;
  static uint32_t ranges[kCapacity];
  static scip::Identity identity;
  scip::Session session(config, ranges, kCapacity, &identity);
  Port port;
  Sink sink;
  sink.session = &session;
  uint32_t now = 1000;
  session.command(LaserAction::kInit, now);
  size_t i = 2;
  while (i < size) {
    // 0xF0..0xF7: control (init, start, stop, clock steps); other bytes: sensor output.
    const uint8_t b = data[i];
    if (b >= 0xF0u && b <= 0xF7u) {
      switch (b) {
        case 0xF0: session.command(LaserAction::kInit, now); break;
        case 0xF1: session.command(LaserAction::kStart, now); break;
        case 0xF2: session.command(LaserAction::kStop, now); break;
        default: now += static_cast<uint32_t>(b - 0xF2u) * 60u; break;
      }
      session.poll(now, port);
      ++i;
      continue;
    }
    size_t n = 1;
    while (i + n < size && n < 64 && !(data[i + n] >= 0xF0u && data[i + n] <= 0xF7u)) ++n;
    session.receive(data + i, n, now, sink);
    session.poll(now, port);
    i += n;
  }
  const scip::SessionStats& s = session.stats();
  check(s.scans == sink.scans);
  check(s.retries <= s.commands_sent);
  check(s.consecutive_errors <= s.frames_rejected + s.frames_mismatched);
  check(session.wait_ms(now) <= config.scan_timeout_ms + config.reply_timeout_ms + 1u ||
        session.wait_ms(now) == 0xFFFFFFFFu);
  for (size_t k = 0; k <= scip::kMaxIdentityText; ++k) {
    if (identity.vendor[k] == '\0') break;
    check(k < scip::kMaxIdentityText);
  }
  return 0;
}
