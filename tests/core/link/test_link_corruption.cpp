// Random damage over many thousands of frames (fixed seed), both API modes:
// bit flips, insertions, deletions, truncation, garbage between frames and
// timeouts. Never a decoded message that differs from the one sent, the next
// intact frame after any damage is accepted, and the counters add up.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include "samples.hpp"

using namespace link_test;

namespace {

constexpr size_t kFrames = 9000;  // every third frame damaged
constexpr uint32_t kTimeoutMs = 100;

enum class Damage { kNone, kFlip, kInsert, kDelete, kTruncate, kGarbage, kTimeout, kCount };

struct Rng {
  std::mt19937 gen;
  explicit Rng(uint32_t seed) : gen(seed) {}
  uint32_t below(uint32_t n) { return static_cast<uint32_t>(gen() % n); }
  /// A byte, often one that needs escaping.
  uint8_t byte() {
    static const uint8_t special[] = {0x7E, 0x7D, 0x11, 0x13};
    return below(10) < 3 ? special[below(4)] : static_cast<uint8_t>(gen());
  }
  uint32_t u32() {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | byte();
    return v;
  }
  uint16_t u16() { return static_cast<uint16_t>(u32()); }
  float real(float lo, float hi) {
    return lo + (hi - lo) * static_cast<float>(below(1u << 20)) / float(1u << 20);
  }
};

plink::Message random_message(Rng* r, uint16_t sequence) {
  plink::Message m = make(static_cast<plink::MessageType>(1 + r->below(6)), sequence);
  switch (m.type) {
    case plink::MessageType::kYawSetpoint:
      m.yaw_setpoint.yaw_rad = r->real(-3.2f, 3.2f);
      m.yaw_setpoint.yaw_rate_limit_rad_s = r->real(0.0f, 2.0f);
      m.yaw_setpoint.stamp_ms = r->u32();
      m.yaw_setpoint.situation = static_cast<uint8_t>(r->below(6));
      m.yaw_setpoint.age_ms = r->u16();
      m.yaw_setpoint.method = static_cast<uint8_t>(r->below(3));
      break;
    case plink::MessageType::kHeartbeat:
      m.heartbeat.sender_ms = r->u32();
      m.heartbeat.echo_ms = r->u32();
      break;
    case plink::MessageType::kLaserCommand:
      m.laser_command.action = static_cast<plink::LaserAction>(r->below(3));
      break;
    case plink::MessageType::kFirmwareTelemetry:
      m.firmware_telemetry.mode = static_cast<plink::FirmwareMode>(r->below(2));
      m.firmware_telemetry.laser_state = static_cast<plink::LaserStateCode>(r->below(3));
      m.firmware_telemetry.flags = static_cast<uint8_t>(r->below(4));
      m.firmware_telemetry.pulse_us = r->u16();
      m.firmware_telemetry.setpoint_age_ms = r->u16();
      m.firmware_telemetry.watchdog_trips = r->u16();
      m.firmware_telemetry.frames_good = r->u32();
      m.firmware_telemetry.frames_bad = r->u32();
      m.firmware_telemetry.uptime_ms = r->u32();
      break;
    case plink::MessageType::kNavSummary:
      m.nav_summary.axis_rad = r->real(-3.2f, 3.2f);
      m.nav_summary.yaw_rad = r->real(-3.2f, 3.2f);
      m.nav_summary.confidence = r->real(0.0f, 1.0f);
      m.nav_summary.compute_us = r->u16();
      m.nav_summary.situation = static_cast<uint8_t>(r->below(6));
      m.nav_summary.method = static_cast<uint8_t>(r->below(3));
      break;
    case plink::MessageType::kNavObstacles:
      m.nav_obstacles.count = static_cast<uint8_t>(r->below(16));
      for (size_t i = 0; i < m.nav_obstacles.count; ++i) {
        m.nav_obstacles.point[i].x_cm = static_cast<int16_t>(r->u16());
        m.nav_obstacles.point[i].y_cm = static_cast<int16_t>(r->u16());
      }
      break;
  }
  return m;
}

std::vector<uint8_t> wrap(const std::vector<uint8_t>& rf, Rng* r, bool transmit) {
  std::vector<uint8_t> data(plink::kMaxFrameData);
  size_t n = 0;
  if (transmit) {
    plink::TransmitRequest tx{};
    tx.frame_id = r->byte();
    tx.destination64 = (static_cast<uint64_t>(r->u32()) << 32) | r->u32();
    tx.destination16 = r->u16();
    tx.rf_data = rf.data();
    tx.rf_length = rf.size();
    EXPECT_EQ(plink::encode_transmit_request(tx, data.data(), data.size(), &n), Status::kOk);
  } else {
    plink::ReceivePacket rx{};
    rx.source64 = (static_cast<uint64_t>(r->u32()) << 32) | r->u32();
    rx.source16 = r->u16();
    rx.options = r->byte();
    rx.rf_data = rf.data();
    rx.rf_length = rf.size();
    EXPECT_EQ(plink::encode_receive_packet(rx, data.data(), data.size(), &n), Status::kOk);
  }
  data.resize(n);
  return data;
}

/// Applies one damage of `kind`; *gap_at is set to the byte index before which
/// the clock jumps past the timeout (kTimeout), else left at SIZE_MAX.
void damage(std::vector<uint8_t>* w, Damage kind, Rng* r, size_t* gap_at) {
  const auto pos = [&](size_t n) {
    return static_cast<size_t>(r->below(static_cast<uint32_t>(n)));
  };
  switch (kind) {
    case Damage::kFlip:
      for (uint32_t k = 0, n = 1 + r->below(3); k < n; ++k)
        (*w)[pos(w->size())] ^= static_cast<uint8_t>(1u << r->below(8));
      break;
    case Damage::kInsert:
      for (uint32_t k = 0, n = 1 + r->below(3); k < n; ++k) {
        w->insert(w->begin() + static_cast<long>(pos(w->size() + 1)), r->byte());
      }
      break;
    case Damage::kDelete:
      for (uint32_t k = 0, n = 1 + r->below(3); k < n && w->size() > 1; ++k) {
        w->erase(w->begin() + static_cast<long>(pos(w->size())));
      }
      break;
    case Damage::kTruncate: w->resize(pos(w->size())); break;
    case Damage::kGarbage:
      for (uint32_t k = 0, n = 1 + r->below(40); k < n; ++k) w->push_back(r->byte());
      break;
    case Damage::kTimeout: *gap_at = 1 + pos(w->size() - 1); break;
    default: break;
  }
}

struct Figures {
  size_t decoded = 0;
  size_t wrong = 0;  // decoded messages that differ from the one sent
  size_t intact = 0;
  size_t intact_lost = 0;
  size_t after_damage = 0;
  size_t after_damage_lost = 0;
  size_t frames_out = 0;
  size_t foreign_frames = 0;  // good XBee frame, but no valid message in it
  size_t message_rejects[plink::kMessageRejectCount] = {};
};

Figures run(plink::ApiMode mode, uint32_t seed, plink::FrameStats* stats, uint64_t* fed,
            size_t* pending) {
  Rng r(seed);
  plink::FrameParser parser(mode, kTimeoutMs);
  std::vector<std::vector<uint8_t>> sent(kFrames);
  std::vector<bool> received(kFrames, false);
  std::vector<Damage> kinds(kFrames, Damage::kNone);
  Figures f;
  uint32_t now = 0;
  *fed = 0;
  for (size_t i = 0; i < kFrames; ++i) {
    const plink::Message m = random_message(&r, static_cast<uint16_t>(i));
    sent[i] = encode(m);
    auto wire = frame(wrap(sent[i], &r, (i & 1u) == 0u), mode);
    size_t gap_at = SIZE_MAX;
    if (i % 3 == 1) {
      kinds[i] = static_cast<Damage>(1 + r.below(static_cast<uint32_t>(Damage::kCount) - 1));
      damage(&wire, kinds[i], &r, &gap_at);
    }
    for (size_t b = 0; b < wire.size(); ++b) {
      now += b == gap_at ? kTimeoutMs + 1 + r.below(500) : 1 + r.below(3);
      ++*fed;
      if (!parser.feed(wire[b], now)) continue;
      ++f.frames_out;
      const uint8_t* rf = nullptr;
      size_t rf_n = 0;
      plink::Message got{};
      plink::MessageReject why{};
      if (plink::rf_payload(parser.data(), parser.size(), &rf, &rf_n) != Status::kOk) {
        ++f.foreign_frames;
        continue;
      }
      if (plink::decode_message(rf, rf_n, &got, &why) != Status::kOk) {
        ++f.message_rejects[static_cast<size_t>(why)];
        ++f.foreign_frames;
        continue;
      }
      ++f.decoded;
      const auto again = encode(got);
      if (got.sequence >= kFrames || again != sent[got.sequence]) {
        ++f.wrong;
      } else {
        received[got.sequence] = true;
      }
    }
  }
  now += 10 * kTimeoutMs;
  parser.poll(now);
  for (size_t i = 0; i < kFrames; ++i) {
    if (kinds[i] != Damage::kNone) continue;
    ++f.intact;
    f.intact_lost += received[i] ? 0u : 1u;
    if (i > 0 && kinds[i - 1] != Damage::kNone) {
      ++f.after_damage;
      f.after_damage_lost += received[i] ? 0u : 1u;
    }
  }
  *stats = parser.stats();
  *pending = parser.pending_bytes();
  return f;
}

void check_mode(plink::ApiMode mode, uint32_t seed) {
  plink::FrameStats s{};
  uint64_t fed = 0;
  size_t pending = 0;
  const Figures f = run(mode, seed, &s, &fed, &pending);
  std::printf(
      "mode %d: fed %llu bytes, %zu frames out (%zu foreign), %zu decoded, %zu wrong; intact %zu "
      "lost %zu; after damage %zu lost %zu\n  rejects: ",
      static_cast<int>(mode), static_cast<unsigned long long>(fed), f.frames_out, f.foreign_frames,
      f.decoded, f.wrong, f.intact, f.intact_lost, f.after_damage, f.after_damage_lost);
  for (size_t i = 0; i < plink::kFrameRejectCount; ++i) {
    std::printf("%s=%u ", plink::frame_reject_name(static_cast<plink::FrameReject>(i)),
                s.rejected[i]);
  }
  std::printf("discarded=%u good=%u pending=%zu\n  message rejects: ", s.discarded_bytes, s.good,
              pending);
  for (size_t i = 0; i < plink::kMessageRejectCount; ++i) {
    std::printf("%s=%zu ", plink::message_reject_name(static_cast<plink::MessageReject>(i)),
                f.message_rejects[i]);
  }
  std::printf("\n");
  EXPECT_EQ(f.wrong, 0u);
  EXPECT_EQ(f.intact, kFrames - kFrames / 3);
  // Every wire byte is in a good frame, discarded, or still pending.
  EXPECT_EQ(fed, static_cast<uint64_t>(s.good_bytes) + s.discarded_bytes + pending);
  // One good frame per feed() that returned true.
  EXPECT_EQ(s.good, f.frames_out);
  EXPECT_EQ(f.frames_out, f.decoded + f.foreign_frames);
  EXPECT_GT(s.total_rejected(), kFrames / 3 / 2);
  for (size_t i = 0; i < plink::kFrameRejectCount; ++i) {
    if (mode == plink::ApiMode::kUnescaped &&
        i == static_cast<size_t>(plink::FrameReject::kBadEscape)) {
      EXPECT_EQ(s.rejected[i], 0u);
    } else {
      EXPECT_GT(s.rejected[i], 0u) << plink::frame_reject_name(static_cast<plink::FrameReject>(i));
    }
  }
  if (mode == plink::ApiMode::kEscaped) {
    EXPECT_EQ(f.intact_lost, 0u);
    EXPECT_EQ(f.after_damage_lost, 0u);
  } else {
    // Mode 1 can only lose an intact frame when a damaged stretch happens to
    // pass the 8-bit checksum and swallows its delimiter (then it fails as a message).
    EXPECT_LE(f.intact_lost, f.foreign_frames);
  }
}

TEST(LinkCorruption, EscapedMode) {
  check_mode(plink::ApiMode::kEscaped, 0x5EEDu);
}
TEST(LinkCorruption, UnescapedMode) {
  check_mode(plink::ApiMode::kUnescaped, 0xC0FFEEu);
}

}  // namespace
