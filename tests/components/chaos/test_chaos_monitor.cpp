// The chaos flights' referee and pilot (components/sim): outages and their
// neutral latency, pulses from commands that are not the newest, recovery per
// fault; the pilot's reaction, braking and hand-back; the link injector and its
// set-point tap; the control FIFO's lines.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "components/sim/chaos_control.hpp"
#include "components/sim/chaos_monitor.hpp"
#include "components/sim/link_faults.hpp"
#include "components/sim/pilot_model.hpp"
#include "core/link/message_signing.hpp"
#include "core/link/messages.hpp"
#include "core/link/xbee_api.hpp"
#include "core/link/xbee_frame.hpp"

namespace pasillo {
namespace simproc {
namespace {

constexpr uint16_t kNeutral = 1500;

// Commands every 100 ms from t0 to t1 (stamps = time in ms), pulse 1600, ticks every 2 ms.
void steer(ChaosMonitor* m, double t0, double t1, uint16_t pulse = 1600) {
  for (double t = t0; t < t1 - 1e-9; t += 0.002) {
    const long ms = std::lround(t * 1000.0);
    if (ms % 100 == 0) m->on_setpoint(t, static_cast<uint32_t>(ms), true, pulse);
    m->tick(t, pulse);
  }
}

TEST(ChaosMonitor, NeutralLatencyIsLastCommandToNeutralPulse) {
  ChaosMonitor m(ChaosMonitorConfig{});
  steer(&m, 0.0, 1.0);  // last command at 0.9 s
  for (double t = 1.0; t < 1.5; t += 0.002) m.tick(t, t < 1.17 ? 1600 : kNeutral);
  ASSERT_EQ(m.findings().neutral_latency_s.size(), 1u);
  EXPECT_NEAR(m.findings().neutral_latency_s[0], 0.27, 0.003);
  EXPECT_EQ(m.findings().late_neutral, 0u);
  EXPECT_EQ(m.findings().outages, 1u);
  EXPECT_FALSE(m.steering());
}

TEST(ChaosMonitor, APulseHeldPastTheBoundIsLate) {
  ChaosMonitor m(ChaosMonitorConfig{});
  steer(&m, 0.0, 1.0);
  for (double t = 1.0; t < 1.6; t += 0.002) m.tick(t, t < 1.25 ? 1600 : kNeutral);
  ASSERT_EQ(m.findings().neutral_latency_s.size(), 1u);
  EXPECT_GT(m.findings().neutral_latency_s[0], 0.3);
  EXPECT_EQ(m.findings().late_neutral, 1u);
}

TEST(ChaosMonitor, AnOutageAcrossAStallOfTheSimulatorIsReportedApart) {
  ChaosMonitor m(ChaosMonitorConfig{});
  steer(&m, 0.0, 1.0);
  m.tick(1.0, 1600);
  m.tick(1.6, 1600);  // the simulated firmware was not scheduled for 0.6 s
  m.tick(1.602, kNeutral);
  EXPECT_TRUE(m.findings().neutral_latency_s.empty());
  ASSERT_EQ(m.findings().stalled_latency_s.size(), 1u);
  EXPECT_EQ(m.findings().late_neutral, 0u);
  EXPECT_EQ(m.findings().stalls, 1u);
  steer(&m, 2.0, 3.0);  // a fresh command: the next outage is judged again
  for (double t = 3.0; t < 3.5; t += 0.002) m.tick(t, t < 3.17 ? 1600 : kNeutral);
  EXPECT_EQ(m.findings().neutral_latency_s.size(), 1u);
}

TEST(ChaosMonitor, AnOutageAfterANeutralCommandHasNoLatency) {
  ChaosMonitor m(ChaosMonitorConfig{});
  steer(&m, 0.0, 1.0, kNeutral);
  for (double t = 1.0; t < 1.5; t += 0.002) m.tick(t, kNeutral);
  EXPECT_TRUE(m.findings().neutral_latency_s.empty());
  EXPECT_EQ(m.findings().already_neutral, 1u);
}

TEST(ChaosMonitor, AReplayedOlderCommandThatMovesThePulseIsForeign) {
  ChaosMonitor m(ChaosMonitorConfig{});
  m.on_setpoint(0.0, 1000, true, 1600);
  m.tick(0.0, 1600);
  m.on_setpoint(0.1, 1100, true, 1650);
  m.tick(0.1, 1650);
  m.on_setpoint(0.15, 1000, true, 1600);  // stamp older than the newest: a replay
  m.tick(0.15, 1600);                     // and the firmware followed it
  EXPECT_EQ(m.findings().old_commands, 1u);
  EXPECT_EQ(m.findings().foreign_pulses, 1u);
  m.on_setpoint(0.2, 1100, true, 1650);  // a duplicate of the newest changes nothing
  EXPECT_EQ(m.findings().old_commands, 1u);
}

TEST(ChaosMonitor, AStaleCommandIsNotFreshAndMustNotMoveThePulse) {
  ChaosMonitor m(ChaosMonitorConfig{});
  m.on_setpoint(0.0, 1000, true, 1600, 0.05);
  m.tick(0.0, 1600);
  m.on_setpoint(0.1, 1100, true, 1700, 2.8);  // a backlog command of a scan 2.8 s old
  m.tick(0.1, 1700);                          // and the firmware followed it
  EXPECT_EQ(m.findings().stale_commands, 1u);
  EXPECT_EQ(m.findings().foreign_pulses, 1u);
  ASSERT_EQ(m.findings().command_age_s.size(), 1u);
  EXPECT_DOUBLE_EQ(m.findings().command_age_s[0], 0.05);
}

TEST(ChaosMonitor, RecoveryIsFromTheFaultsEndToTheNextFreshCommand) {
  ChaosMonitor m(ChaosMonitorConfig{});
  steer(&m, 0.0, 2.0);
  m.on_fault(1, "stop:laser", 2.0, 1.5);  // held 2.0 .. 3.5
  for (double t = 2.0; t < 4.0; t += 0.002) m.tick(t, kNeutral);
  steer(&m, 4.0, 5.0);
  m.finish(5.0);
  ASSERT_EQ(m.findings().faults.size(), 1u);
  const FaultOutcome& f = m.findings().faults[0];
  EXPECT_TRUE(f.outage);
  EXPECT_TRUE(f.recovered);
  EXPECT_NEAR(f.recovery_s, 0.5, 0.003);
}

TEST(ChaosMonitor, AFaultThatNeverStopsTheSteeringIsMasked) {
  ChaosMonitor m(ChaosMonitorConfig{});
  steer(&m, 0.0, 1.0);
  m.on_fault(2, "kill9:nav_standby", 1.0, 0.0);
  steer(&m, 1.0, 3.0);
  m.finish(3.0);
  const FaultOutcome& f = m.findings().faults[0];
  EXPECT_FALSE(f.outage);
  EXPECT_TRUE(f.recovered);
  EXPECT_EQ(f.recovery_s, 0.0);
}

TEST(ChaosMonitor, AnOutageStillOpenAtTheEndIsNotRecovered) {
  ChaosMonitor m(ChaosMonitorConfig{});
  steer(&m, 0.0, 1.0);
  m.on_fault(3, "kill9:gateway", 1.0, 0.0);
  for (double t = 1.0; t < 3.0; t += 0.002) m.tick(t, kNeutral);
  m.finish(3.0);
  EXPECT_TRUE(m.findings().faults[0].outage);
  EXPECT_FALSE(m.findings().faults[0].recovered);
}

TEST(ChaosMonitor, AFlightEndingDuringTheFaultIsNotJudged) {
  ChaosMonitor m(ChaosMonitorConfig{});
  steer(&m, 0.0, 1.0);
  m.on_fault(4, "dds_blackout", 1.0, 1.5);
  for (double t = 1.0; t < 2.0; t += 0.002) m.tick(t, kNeutral);
  m.finish(2.0);  // the goal, half-way through the blackout
  EXPECT_TRUE(m.findings().faults[0].recovered);
  EXPECT_EQ(m.findings().faults[0].recovery_s, -1.0);
}

TEST(PilotModel, TakesOverAfterTheReactionTimeBrakesAndHandsBack) {
  PilotConfig c;  // 1 s reaction, 1 m/s^2 braking, 1 s hand-back, 0.5 m/s^2
  PilotModel p(c, 0.5);
  double t = 0.0;
  const double dt = 0.01;
  for (; t < 0.99; t += dt) p.step(t, dt, true);
  EXPECT_FALSE(p.in_control());
  EXPECT_DOUBLE_EQ(p.speed_m_s(), 0.5);
  for (; t < 2.0; t += dt) p.step(t, dt, true);
  EXPECT_TRUE(p.in_control());
  EXPECT_EQ(p.speed_m_s(), 0.0);  // 0.5 m/s stops within 0.5 s
  EXPECT_EQ(p.takeovers(), 1u);
  for (; t < 2.95; t += dt) p.step(t, dt, false);
  EXPECT_TRUE(p.in_control());  // healthy for less than 1 s
  for (; t < 3.1; t += dt) p.step(t, dt, false);
  EXPECT_FALSE(p.in_control());
  for (; t < 5.0; t += dt) p.step(t, dt, false);
  EXPECT_DOUBLE_EQ(p.speed_m_s(), 0.5);
  EXPECT_NEAR(p.control_s(), 2.0, 0.05);
}

TEST(PilotModel, AShortAlarmIsRiddenOut) {
  PilotModel p(PilotConfig{}, 0.5);
  for (double t = 0.0; t < 0.8; t += 0.01) p.step(t, 0.01, true);
  for (double t = 0.8; t < 3.0; t += 0.01) p.step(t, 0.01, false);
  EXPECT_EQ(p.takeovers(), 0u);
}

// A port that hands out prepared bytes and keeps what is written.
class BytesPort : public firmware::hal::SciPort {
 public:
  std::vector<uint8_t> in, out;
  size_t read(uint8_t* o, size_t capacity) override {
    const size_t n = std::min(capacity, in.size());
    std::memcpy(o, in.data(), n);
    in.erase(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(n));
    return n;
  }
  size_t write(const uint8_t* d, size_t n) override {
    out.insert(out.end(), d, d + n);
    return n;
  }
};

std::vector<uint8_t> setpoint_frame(uint32_t stamp_ms, core::link::LinkSigner* signer = nullptr) {
  core::link::Message m;
  m.type = core::link::MessageType::kYawSetpoint;
  m.flags = 0;
  m.sequence = 1;
  m.yaw_setpoint = core::link::YawSetpoint{0.2f, 0.0f, stamp_ms, 0u, 2u, 0u};
  uint8_t msg[96], frame_data[128], frame[300];
  size_t n = 0, fd = 0, fn = 0;
  EXPECT_EQ(core::link::encode_message(m, msg, sizeof msg, &n), core::Status::kOk);
  uint8_t signed_msg[128];
  const uint8_t* body = msg;
  if (signer != nullptr) {
    EXPECT_EQ(signer->sign(msg, n, 0, signed_msg, sizeof signed_msg, &n), core::Status::kOk);
    body = signed_msg;
  }
  const core::link::TransmitRequest tr{
      1, core::link::kBroadcast64, core::link::kUnknown16, 0, 0, body, n};
  EXPECT_EQ(core::link::encode_transmit_request(tr, frame_data, sizeof frame_data, &fd),
            core::Status::kOk);
  EXPECT_EQ(core::link::encode_frame(frame_data, fd, core::link::ApiMode::kEscaped, frame,
                                     sizeof frame, &fn),
            core::Status::kOk);
  return std::vector<uint8_t>(frame, frame + fn);
}

TEST(FaultyLinkPort, TapsEverySetpointAndSilenceSwallowsBothWays) {
  BytesPort inner;
  std::vector<uint32_t> stamps;
  FaultyLinkPort port(
      inner, 1, [&](const core::link::Message& m) { stamps.push_back(m.yaw_setpoint.stamp_ms); });
  inner.in = setpoint_frame(42);
  uint8_t buf[256];
  EXPECT_GT(port.read(buf, sizeof buf), 0u);
  ASSERT_EQ(stamps.size(), 1u);
  EXPECT_EQ(stamps[0], 42u);

  port.set_fault(LinkFault::kSilence);
  inner.in = setpoint_frame(43);
  EXPECT_EQ(port.read(buf, sizeof buf), 0u);
  const uint8_t reply[4] = {1, 2, 3, 4};
  EXPECT_EQ(port.write(reply, 4), 4u);
  EXPECT_TRUE(inner.out.empty());
  EXPECT_EQ(stamps.size(), 1u);
  EXPECT_GT(port.stats().silenced, 0u);
}

TEST(FaultyLinkPort, DuplicationDeliversChunksTwiceAndCorruptionSpoilsFrames) {
  BytesPort inner;
  int taps = 0;
  FaultyLinkPort port(inner, 5, [&](const core::link::Message&) { ++taps; });
  port.set_fault(LinkFault::kDuplicate);
  uint8_t buf[256];
  for (uint32_t i = 0; i < 40; ++i) {
    inner.in = setpoint_frame(100 + i);
    while (port.read(buf, sizeof buf) > 0) {
    }
  }
  EXPECT_GT(taps, 40);  // some frames delivered twice, every one at least once
  EXPECT_GT(port.stats().duplicated, 0u);

  port.set_fault(LinkFault::kCorrupt);
  taps = 0;
  for (uint32_t i = 0; i < 200; ++i) {
    inner.in = setpoint_frame(200 + i);
    while (port.read(buf, sizeof buf) > 0) {
    }
  }
  EXPECT_LT(taps, 200);
  EXPECT_GT(port.stats().corrupted, 0u);
}

core::link::SigningConfig signing(uint8_t link_id, uint8_t peer) {
  core::link::SigningConfig c;
  c.enabled = true;
  for (size_t i = 0; i < core::link::kLinkKeySize; ++i) c.key[i] = static_cast<uint8_t>(0x40 + i);
  c.link_id = link_id;
  c.peer_link_id = peer;
  return c;
}

// link_replay: the gateway's bytes are jammed and those it sent kReplayDelayMs earlier are
// delivered again, each chunk kReplayDelayMs after it was first heard. Returns the taps.
std::vector<uint32_t> replay_flight(bool signed_link, LinkFaultStats* stats) {
  BytesPort inner;
  std::vector<uint32_t> stamps;
  core::link::LinkSigner gateway(signed_link ? signing(0, 1) : core::link::SigningConfig{});
  FaultyLinkPort port(
      inner, 1, [&](const core::link::Message& m) { stamps.push_back(m.yaw_setpoint.stamp_ms); },
      signed_link ? signing(1, 0) : core::link::SigningConfig{});
  uint8_t buf[256];
  for (uint32_t i = 0; i < 5; ++i) {
    inner.in = setpoint_frame(1000 + i, signed_link ? &gateway : nullptr);
    while (port.read(buf, sizeof buf) > 0) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(stamps.size(), 5u) << "the live commands";
  port.set_fault(LinkFault::kReplay);
  const auto end =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(kReplayDelayMs + 300);
  uint32_t live = 2000;
  while (std::chrono::steady_clock::now() < end) {
    inner.in = setpoint_frame(live++, signed_link ? &gateway : nullptr);  // jammed
    while (port.read(buf, sizeof buf) > 0) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  *stats = port.stats();
  return stamps;
}

TEST(FaultyLinkPort, AReplayOnASignedLinkIsRefusedAsTheFirmwareRefusesIt) {
  LinkFaultStats stats;
  const std::vector<uint32_t> stamps = replay_flight(true, &stats);
  EXPECT_EQ(stamps.size(), 5u) << "no replayed set-point may be acted on";
  EXPECT_EQ(stats.setpoints_refused, 5u);
  EXPECT_GT(stats.replayed, 0u);
  EXPECT_GT(stats.silenced, 0u) << "the live bytes are jammed";
}

TEST(FaultyLinkPort, AReplayOnAnUnsignedLinkIsAccepted) {
  // The documented limitation (docs/LINK.md): why link_replay is flown only with --signed.
  LinkFaultStats stats;
  const std::vector<uint32_t> stamps = replay_flight(false, &stats);
  ASSERT_EQ(stamps.size(), 10u);
  for (uint32_t i = 0; i < 5; ++i) EXPECT_EQ(stamps[5 + i], 1000 + i) << "replayed in order";
  EXPECT_EQ(stats.setpoints_refused, 0u);
}

TEST(ChaosControl, ParsesFaultLinesAndRejectsTheRest) {
  ChaosCommand c;
  ASSERT_TRUE(parse_chaos_line("fault 12 link_drop 1500", &c));
  EXPECT_EQ(c.id, 12u);
  EXPECT_EQ(c.kind, "link_drop");
  EXPECT_DOUBLE_EQ(c.duration_s, 1.5);
  EXPECT_FALSE(parse_chaos_line("fault 12 link_drop", &c));
  EXPECT_FALSE(parse_chaos_line("fault -1 link_drop 10", &c));
  EXPECT_FALSE(parse_chaos_line("fault 1 link_drop -5", &c));
  EXPECT_FALSE(parse_chaos_line("fault 1 link_drop 5 extra", &c));
  EXPECT_FALSE(parse_chaos_line("hello", &c));
}

}  // namespace
}  // namespace simproc
}  // namespace pasillo
