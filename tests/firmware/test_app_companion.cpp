// The app in companion mode over a fake HAL: set-points to pulses, the
// failsafe with a fake clock, heartbeats, telemetry at 5 Hz, laser commands
// and the state machine, corrupted input never giving a wrong pulse.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <set>
#include <vector>

#include "fake_hal.hpp"
#include "firmware/app/app.hpp"
#include "link_frames.hpp"

namespace pasillo {
namespace firmware {
namespace {

namespace link = core::link;
using test::frame_message;
using test::make_setpoint;

// CMPA of a whole-microsecond pulse at 73 Hz: round(pulse * 4.6875) (test_yaw_pwm.cpp).
uint16_t cmpa_of(uint16_t pulse_us) {
  return static_cast<uint16_t>((pulse_us * 4687500LL + 500000LL) / 1000000LL);
}

class CompanionApp : public ::testing::Test {
 protected:
  void SetUp() override {
    hal_ = board_.hal();
    app_.reset(new App(config_, hal_));
    ASSERT_TRUE(app_->start().is_ok());
  }
  // Runs the tasks every 10 ms for `ms` milliseconds.
  void run_ms(uint64_t ms) {
    for (uint64_t t = 0; t < ms; t += 10) {
      board_.clock.advance_ms(10);
      app_->step();
    }
  }
  void send(const link::Message& m, bool receive_packet = true) {
    board_.link.inject(frame_message(m, receive_packet));
    app_->step();
  }
  std::vector<test::SentFrame> sent() { return test::parse_sent(board_.link.take_tx()); }

  test::FakeBoard board_;
  hal::Hal hal_{};
  FirmwareConfig config_;
  std::unique_ptr<App> app_;
};

TEST_F(CompanionApp, StartsNeutralWithThe73HzTimeBase) {
  EXPECT_TRUE(board_.pwm.configured);
  EXPECT_EQ(board_.pwm.setup.tbprd, 64211u);
  EXPECT_EQ(board_.pwm.setup.hspclkdiv_code, 0u);
  EXPECT_EQ(board_.pwm.setup.clkdiv_code, 5u);
  EXPECT_EQ(board_.pwm.setup.cmpa, 7031u);
  const AppStatus s = app_->status();
  EXPECT_EQ(s.pulse_us, 1500u);
  EXPECT_EQ(s.laser_state, link::LaserStateCode::kSending);
  EXPECT_EQ(s.mode, link::FirmwareMode::kCompanion);
}

TEST_F(CompanionApp, SetpointsGiveTheirPulsesAndTheFailsafeNeutralBy300ms) {
  send(make_setpoint(0.5f));  // 1500 + 500 * 0.49 = 1745
  EXPECT_EQ(app_->status().pulse_us, 1745u);
  EXPECT_EQ(board_.pwm.cmpa.back(), cmpa_of(1745));
  EXPECT_EQ(board_.pwm.cmpa.back(), 8180u);  // 1745 * 4.6875 = 8179.69
  run_ms(100);
  send(make_setpoint(-0.5f), false);  // a direct-UART gateway's 0x10 frame: 1255
  EXPECT_EQ(app_->status().pulse_us, 1255u);
  EXPECT_EQ(app_->status().flags, 0u);
  // no more set-points: held up to the trip age, 266 ms (the 300 ms timeout minus the
  // 34 ms reaction of firmware/app/task_set.hpp), neutral right after
  board_.clock.advance_ms(266);
  app_->step();
  EXPECT_EQ(app_->status().pulse_us, 1255u);
  board_.clock.advance_ms(1);
  app_->step();
  AppStatus s = app_->status();
  EXPECT_EQ(s.pulse_us, 1500u);
  EXPECT_EQ(s.flags, link::kTelemetryFailsafe);
  EXPECT_EQ(s.watchdog_trips, 1u);
  // a valid stream resumes the output
  send(make_setpoint(0.25f));  // 1500 + 500 * 0.24 = 1620
  s = app_->status();
  EXPECT_EQ(s.pulse_us, 1620u);
  EXPECT_EQ(s.flags, 0u);
  const std::vector<uint16_t> expected = {cmpa_of(1500), cmpa_of(1745), cmpa_of(1255),
                                          cmpa_of(1500), cmpa_of(1620)};
  EXPECT_EQ(board_.pwm.cmpa, expected);  // one write per change, nothing else
}

TEST_F(CompanionApp, AnswersHeartbeatsWithTheirSenderTime) {
  board_.link.take_tx();
  send(test::make_heartbeat(424242));
  const auto frames = sent();
  bool found = false;
  for (const auto& f : frames) {
    if (f.decoded && f.message.type == link::MessageType::kHeartbeat) {
      EXPECT_EQ(f.message.heartbeat.echo_ms, 424242u);
      EXPECT_EQ(f.message.heartbeat.sender_ms, app_->status().uptime_ms);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(CompanionApp, GatewayReSendsOfAnOldCommandNeverHoldTheYawPastTheTripAge) {
  // Found by the chaos flights (docs/RELIABILITY.md): the new commands' frames lost, the
  // gateway's re-sends of the last one get through. They carry its age: neutral at 266 ms
  // after the command as if nothing came.
  send(make_setpoint(0.5f));
  for (uint16_t age = 50; age <= 250; age = static_cast<uint16_t>(age + 50)) {
    run_ms(50);
    link::Message resend = make_setpoint(0.5f);
    resend.yaw_setpoint.age_ms = age;
    send(resend);
    EXPECT_EQ(app_->status().pulse_us, 1745u) << "age " << age;
  }
  board_.clock.advance_ms(16);  // 266 ms after the command
  app_->step();
  EXPECT_EQ(app_->status().pulse_us, 1745u);
  board_.clock.advance_ms(1);
  app_->step();
  EXPECT_EQ(app_->status().pulse_us, 1500u);
  EXPECT_EQ(app_->status().flags, link::kTelemetryFailsafe);
  link::Message late = make_setpoint(0.5f);
  late.yaw_setpoint.age_ms = 300;
  send(late);
  EXPECT_EQ(app_->status().pulse_us, 1500u) << "a re-send 300 ms old revives nothing";
  send(make_setpoint(0.25f));  // a new command
  EXPECT_EQ(app_->status().pulse_us, 1620u);
}

TEST_F(CompanionApp, TelemetryAtFiveHertzWithTheCounters) {
  board_.link.take_tx();
  std::vector<uint8_t> bad = frame_message(make_setpoint(0.1f));
  bad.back() ^= 0x55;
  board_.link.inject(bad);
  send(make_setpoint(0.1f));
  run_ms(1000);
  std::vector<link::FirmwareTelemetry> telemetry;
  for (const auto& f : sent()) {
    ASSERT_TRUE(f.decoded);
    if (f.message.type == link::MessageType::kFirmwareTelemetry) {
      telemetry.push_back(f.message.firmware_telemetry);
    }
  }
  ASSERT_EQ(telemetry.size(), 5u);  // every 200 ms over 1 s
  const link::FirmwareTelemetry& first = telemetry.front();
  EXPECT_EQ(first.mode, link::FirmwareMode::kCompanion);
  EXPECT_EQ(first.laser_state, link::LaserStateCode::kSending);
  EXPECT_EQ(first.frames_good, 1u);
  EXPECT_EQ(first.frames_bad, 1u);
  EXPECT_EQ(first.pulse_us, 1545u);  // 1500 + 500 * 0.09
  EXPECT_EQ(first.flags, 0u);
  EXPECT_EQ(first.setpoint_age_ms, 200u);
  const link::FirmwareTelemetry& last = telemetry.back();
  EXPECT_EQ(last.pulse_us, 1500u);  // failsafe since 266 ms
  EXPECT_EQ(last.flags, link::kTelemetryFailsafe);
  EXPECT_EQ(last.watchdog_trips, 1u);
  EXPECT_EQ(last.uptime_ms, 1000u);
}

TEST_F(CompanionApp, LaserCommandsDriveTheStateMachine) {
  send(make_setpoint(0.5f));
  EXPECT_EQ(app_->status().pulse_us, 1745u);
  send(test::make_laser_command(link::LaserAction::kStop));
  AppStatus s = app_->status();
  EXPECT_EQ(s.laser_state, link::LaserStateCode::kStopped);
  EXPECT_EQ(s.pulse_us, 1500u);
  EXPECT_EQ(s.flags, link::kTelemetryBadState);
  EXPECT_EQ(s.watchdog_trips, 1u);
  send(make_setpoint(0.5f));  // not sending: stays neutral
  EXPECT_EQ(app_->status().pulse_us, 1500u);
  send(test::make_laser_command(link::LaserAction::kStart));
  send(make_setpoint(0.5f));
  s = app_->status();
  EXPECT_EQ(s.laser_state, link::LaserStateCode::kSending);
  EXPECT_EQ(s.pulse_us, 1745u);
  send(test::make_laser_command(link::LaserAction::kInit));
  EXPECT_EQ(app_->status().laser_state, link::LaserStateCode::kStopped);
  EXPECT_EQ(board_.gate.depth, 0);
  EXPECT_EQ(board_.gate.bad_keys, 0);
  EXPECT_GT(board_.gate.entries, 0);
  EXPECT_EQ(board_.gate.max_depth, 1);  // never nested
}

TEST_F(CompanionApp, CorruptedBytesAreCountedAndNeverGiveAWrongPulse) {
  std::mt19937 rng(1234);
  const float yaws[] = {0.3f, -0.3f, 0.6f, -0.1f};
  std::set<uint16_t> allowed = {cmpa_of(1500)};
  for (float y : yaws) allowed.insert(cmpa_of(yaw_to_pulse_us(config_.pwm, y)));
  int corrupted = 0;
  for (int round = 0; round < 200; ++round) {
    const float y = yaws[round % 4];
    std::vector<uint8_t> f = frame_message(make_setpoint(y));
    if (round % 3 == 1) {
      // flip a random bit of a random byte after the delimiter
      const size_t i = 1 + rng() % (f.size() - 1);
      f[i] ^= static_cast<uint8_t>(1u << (rng() % 8));
      ++corrupted;
    } else if (round % 3 == 2) {
      std::vector<uint8_t> noise(1 + rng() % 12);
      for (auto& b : noise) b = static_cast<uint8_t>(rng());
      f.insert(f.begin(), noise.begin(), noise.end());
    }
    board_.link.inject(f);
    board_.clock.advance_ms(20);
    app_->step();
  }
  for (uint16_t c : board_.pwm.cmpa) EXPECT_EQ(allowed.count(c), 1u) << c;
  const LinkStats& ls = app_->link_stats();
  EXPECT_GE(ls.bad(), static_cast<uint32_t>(corrupted) / 2);
  EXPECT_GE(ls.messages_good, 120u);  // the 134 intact frames, minus those noise swallowed
  // and the next good frame is accepted
  send(make_setpoint(-0.5f));
  EXPECT_EQ(app_->status().pulse_us, 1255u);
  std::printf("corrupted %d of 200 frames (+ noise in 66): good %u, bad %u\n", corrupted,
              ls.messages_good, ls.bad());
}

TEST(AppStart, RefusesABadConfigOrAMissingHal) {
  test::FakeBoard board;
  FirmwareConfig c;
  c.pwm.neutral_us = 900;
  App bad_config(c, board.hal());
  const core::ConfigCheck check = bad_config.start();
  EXPECT_STREQ(check.field, "pwm.neutral_us");
  EXPECT_FALSE(bad_config.started());
  EXPECT_FALSE(bad_config.xbee_task());
  EXPECT_FALSE(board.pwm.configured);

  hal::Hal no_pwm = board.hal();
  no_pwm.yaw_pwm = nullptr;
  App missing(FirmwareConfig(), no_pwm);
  EXPECT_STREQ(missing.start().field, "hal.yaw_pwm");

  FirmwareConfig standalone;
  standalone.mode = link::FirmwareMode::kStandalone;
  hal::Hal no_laser = board.hal();
  no_laser.laser = nullptr;
  App no_sci(standalone, no_laser);
  EXPECT_STREQ(no_sci.start().field, "hal.laser");

  // Every method flies on-chip (the thesis ran both on the F28335); a bad nav is still named.
  FirmwareConfig potential;
  potential.nav.method = core::Method::kPotential;
  EXPECT_TRUE(potential.validate().is_ok());
  potential.nav.safety_radius_m = 0.0f;
  EXPECT_STREQ(potential.validate().field, "nav.safety_radius_m");
}

TEST(AppStart, CompanionCanBootStopped) {
  test::FakeBoard board;
  FirmwareConfig c;
  c.companion_start_sending = false;
  App app(c, board.hal());
  ASSERT_TRUE(app.start().is_ok());
  board.link.inject(frame_message(make_setpoint(0.5f)));
  app.step();
  EXPECT_EQ(app.status().pulse_us, 1500u);
  EXPECT_EQ(app.status().flags & link::kTelemetryBadState, link::kTelemetryBadState);
}

}  // namespace
}  // namespace firmware
}  // namespace pasillo
