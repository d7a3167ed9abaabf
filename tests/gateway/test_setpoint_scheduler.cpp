// The gateway's timing rules on a fake millisecond clock: a set-point at once
// on every command, re-sent every period while commands are slower, neutral
// with the alarm once the deadline passes (and at start), cleared by the next
// command; periodic timers never burst; round-trip times from echoes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gateway/round_trip.hpp"
#include "gateway/setpoint_scheduler.hpp"

namespace pasillo {
namespace gateway {
namespace {

core::link::YawSetpoint command(float yaw) {
  core::link::YawSetpoint sp{};
  sp.yaw_rad = yaw;
  sp.yaw_rate_limit_rad_s = 3.0f;
  sp.stamp_ms = 1234;
  sp.situation = 2;
  sp.method = 2;
  return sp;
}

// Every send between t0 and t1 (1 ms steps), with the commands given at their times.
struct Send {
  uint32_t t;
  bool neutral;
  float yaw;
};
std::vector<Send> simulate(SetpointScheduler* s, uint32_t t0, uint32_t t1,
                           const std::vector<std::pair<uint32_t, float>>& commands) {
  std::vector<Send> sends;
  size_t next = 0;
  for (uint32_t t = t0; t != t1; ++t) {
    while (next < commands.size() && commands[next].first == t) {
      s->on_command(command(commands[next].second), t);
      ++next;
    }
    const SetpointDecision d = s->poll(t, 777);
    if (d.send) sends.push_back({t, d.neutral, d.setpoint.yaw_rad});
  }
  return sends;
}

TEST(SetpointScheduler, NeutralAtStartThenEveryPeriod) {
  SetpointScheduler s(100, 300, 1000);
  EXPECT_TRUE(s.alarm());
  const auto sends = simulate(&s, 1000, 1350, {});
  ASSERT_EQ(sends.size(), 4u);  // 1000, 1100, 1200, 1300
  for (size_t i = 0; i < sends.size(); ++i) {
    EXPECT_EQ(sends[i].t, 1000u + 100u * i);
    EXPECT_TRUE(sends[i].neutral);
    EXPECT_EQ(sends[i].yaw, 0.0f);
  }
  EXPECT_EQ(s.alarms(), 0u) << "the alarm at start is not counted";
}

// A scheduler at t = 0 whose neutral set-point at start was already sent.
SetpointScheduler started() {
  SetpointScheduler s(100, 300, 0);
  EXPECT_TRUE(s.poll(0, 0).neutral);
  return s;
}

TEST(SetpointScheduler, EveryCommandAtOnceAndResentWhenSlow) {
  SetpointScheduler s = started();
  // Commands at 4 Hz (every 250 ms): each is sent at once, and re-sent 100 ms later.
  const auto sends = simulate(&s, 1, 1000, {{10, 0.1f}, {260, 0.2f}, {510, 0.3f}, {760, 0.4f}});
  std::vector<uint32_t> times;
  for (const Send& x : sends) {
    EXPECT_FALSE(x.neutral) << "at " << x.t;
    times.push_back(x.t);
  }
  const std::vector<uint32_t> want = {10, 110, 210, 260, 360, 460, 510, 610, 710, 760, 860, 960};
  EXPECT_EQ(times, want);
  EXPECT_FLOAT_EQ(sends[3].yaw, 0.2f);
  EXPECT_FLOAT_EQ(sends.back().yaw, 0.4f);
  // No gap above the period anywhere: at least 10 Hz.
  for (size_t i = 1; i < times.size(); ++i) EXPECT_LE(times[i] - times[i - 1], 100u);
}

TEST(SetpointScheduler, ReSendsCarryTheirCommandsAgeAndNeutralIsNew) {
  SetpointScheduler s = started();
  s.on_command(command(0.1f), 10);
  std::vector<uint16_t> ages;
  for (uint32_t t = 10; t <= 400; ++t) {
    const SetpointDecision d = s.poll(t, 777);
    if (d.send) ages.push_back(d.neutral ? 0xAAAAu : d.setpoint.age_ms);
  }
  // The command at once (age 0), its re-sends 100 and 200 ms old, neutral at the deadline.
  const std::vector<uint16_t> want = {0u, 100u, 200u, 0xAAAAu};
  EXPECT_EQ(ages, want);
  SetpointScheduler late = started();
  late.on_command(command(0.2f), 5);
  EXPECT_EQ(late.poll(5, 777).setpoint.age_ms, 0u);
  late.send_now();
  EXPECT_EQ(late.poll(42, 777).setpoint.age_ms, 37u);  // a send asked for later: its age
  EXPECT_EQ(late.poll(310, 777).setpoint.age_ms, 0u);  // neutral: the gateway's own, new
}

TEST(SetpointScheduler, FastCommandsAreAllSent) {
  SetpointScheduler s = started();
  std::vector<std::pair<uint32_t, float>> cmds;
  for (uint32_t t = 5; t < 500; t += 25) cmds.push_back({t, static_cast<float>(t) * 0.001f});
  const auto sends = simulate(&s, 1, 500, cmds);
  ASSERT_EQ(sends.size(), cmds.size());
  for (size_t i = 0; i < sends.size(); ++i) {
    EXPECT_EQ(sends[i].t, cmds[i].first);
    EXPECT_FLOAT_EQ(sends[i].yaw, cmds[i].second);
  }
}

TEST(SetpointScheduler, DeadlineRaisesTheAlarmAndNeutralAtOnce) {
  SetpointScheduler s = started();
  const auto sends = simulate(&s, 1, 700, {{50, 0.5f}});
  // 50 (command), 150, 250 (re-sends), 350 = deadline: neutral at once, then every period.
  ASSERT_GE(sends.size(), 6u);
  EXPECT_EQ(sends[0].t, 50u);
  EXPECT_EQ(sends[2].t, 250u);
  EXPECT_FALSE(sends[2].neutral);
  EXPECT_EQ(sends[3].t, 350u);
  EXPECT_TRUE(sends[3].neutral);
  EXPECT_EQ(sends[3].yaw, 0.0f);
  EXPECT_EQ(sends[4].t, 450u);
  EXPECT_TRUE(sends[4].neutral);
  EXPECT_TRUE(s.alarm());
  EXPECT_EQ(s.alarms(), 1u);
}

TEST(SetpointScheduler, NewCommandClearsTheAlarm) {
  SetpointScheduler s = started();
  simulate(&s, 1, 500, {{10, 0.5f}});
  ASSERT_TRUE(s.alarm());
  s.on_command(command(-0.25f), 500);
  EXPECT_FALSE(s.alarm());
  const SetpointDecision d = s.poll(500, 0);
  EXPECT_TRUE(d.send);
  EXPECT_FALSE(d.neutral);
  EXPECT_FLOAT_EQ(d.setpoint.yaw_rad, -0.25f);
  EXPECT_EQ(d.setpoint.stamp_ms, 1234u);
}

TEST(SetpointScheduler, NeutralIsStampedAndSaysNoValidData) {
  SetpointScheduler s(100, 300, 0);
  const SetpointDecision d = s.poll(0, 4242);
  ASSERT_TRUE(d.send);
  EXPECT_TRUE(d.neutral);
  EXPECT_EQ(d.setpoint.stamp_ms, 4242u);
  EXPECT_EQ(d.setpoint.situation, 5u);  // SITUATION_NO_VALID_DATA
  EXPECT_EQ(d.setpoint.yaw_rate_limit_rad_s, 0.0f);
}

TEST(SetpointScheduler, WaitNeverOversleepsADueSend) {
  SetpointScheduler s(100, 300, 0);
  s.on_command(command(0.1f), 0);
  s.poll(0, 0);
  EXPECT_EQ(s.wait_ms(0), 100u);
  EXPECT_EQ(s.wait_ms(60), 40u);
  s.poll(100, 0);
  s.poll(200, 0);
  EXPECT_EQ(s.wait_ms(280), 20u);  // the deadline (300) comes before the next period
}

TEST(SetpointScheduler, ClockWrapIsHandled) {
  const uint32_t t0 = 0xFFFFFF00u;
  SetpointScheduler s(100, 300, t0);
  EXPECT_TRUE(s.poll(t0, 0).send);
  const auto sends = simulate(&s, t0 + 1u, t0 + 700u, {{t0 + 10u, 0.3f}});
  ASSERT_GE(sends.size(), 4u);
  EXPECT_EQ(sends[0].t, t0 + 10u);
  EXPECT_EQ(sends[1].t, t0 + 110u);  // across the wrap
  EXPECT_EQ(sends[3].t, t0 + 310u);
  EXPECT_TRUE(sends[3].neutral);
}

TEST(PeriodicTimer, DueOncePerPeriodWithoutBursts) {
  PeriodicTimer timer(200, 0, true);
  EXPECT_TRUE(timer.due(0));
  EXPECT_FALSE(timer.due(199));
  EXPECT_TRUE(timer.due(200));
  // A long stall: one event, not a burst of the missed ones.
  EXPECT_TRUE(timer.due(1500));
  EXPECT_FALSE(timer.due(1501));
  EXPECT_EQ(timer.wait_ms(1600), 100u);
}

TEST(RoundTrip, MeasuresEchoesAndIgnoresForeignOnes) {
  RoundTrip rtt;
  EXPECT_FALSE(rtt.on_echo(0, 100));    // the peer heard nothing yet
  EXPECT_FALSE(rtt.on_echo(200, 100));  // from the future
  EXPECT_FALSE(rtt.on_echo(1, 20000));  // too old
  EXPECT_TRUE(rtt.on_echo(1000, 1012));
  EXPECT_TRUE(rtt.on_echo(2000, 2020));
  EXPECT_EQ(rtt.samples(), 2u);
  EXPECT_DOUBLE_EQ(rtt.last_ms(), 20.0);
  EXPECT_DOUBLE_EQ(rtt.mean_ms(), 16.0);
}

}  // namespace
}  // namespace gateway
}  // namespace pasillo
