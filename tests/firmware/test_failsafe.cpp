// Failsafe timing with a fake clock: neutral after the timeout, flags, trip
// counting, recovery on a valid stream.
#include <gtest/gtest.h>

#include "core/link/messages.hpp"
#include "firmware/app/failsafe.hpp"

namespace pasillo {
namespace firmware {
namespace {

using core::link::kTelemetryBadState;
using core::link::kTelemetryFailsafe;

TEST(Failsafe, NoSetpointYetIsFailsafeWithoutATrip) {
  Failsafe f{FailsafeConfig()};
  const FailsafeDecision d = f.evaluate(1000, true);
  EXPECT_FALSE(d.drive);
  EXPECT_EQ(d.flags, kTelemetryFailsafe);
  EXPECT_EQ(d.age_ms, 0xFFFFu);
  EXPECT_EQ(f.trips(), 0u);
}

TEST(Failsafe, TripsExactlyAfterTheTimeoutAndResumes) {
  Failsafe f{FailsafeConfig()};  // 300 ms
  f.on_valid_setpoint(1000);
  EXPECT_TRUE(f.evaluate(1000, true).drive);
  EXPECT_TRUE(f.evaluate(1300, true).drive);  // age 300: still fresh
  FailsafeDecision d = f.evaluate(1301, true);
  EXPECT_FALSE(d.drive);
  EXPECT_EQ(d.flags, kTelemetryFailsafe);
  EXPECT_EQ(d.age_ms, 301u);
  EXPECT_EQ(f.trips(), 1u);
  EXPECT_FALSE(f.evaluate(2000, true).drive);
  EXPECT_EQ(f.trips(), 1u);  // one trip per entry
  f.on_valid_setpoint(2000);
  d = f.evaluate(2010, true);
  EXPECT_TRUE(d.drive);
  EXPECT_EQ(d.flags, 0u);
  EXPECT_EQ(d.age_ms, 10u);
  EXPECT_FALSE(f.evaluate(2400, true).drive);
  EXPECT_EQ(f.trips(), 2u);
}

TEST(Failsafe, ReSendsOfAnOldCommandNeverFeedTheWatchdog) {
  Failsafe f{FailsafeConfig()};  // 300 ms
  f.on_valid_setpoint(1000);     // a new command
  // The gateway re-sends it every 100 ms with its age: the command stays 1000 ms old.
  for (uint32_t t = 1100; t <= 1500; t += 100)
    f.on_valid_setpoint(t, static_cast<uint16_t>(t - 1000));
  EXPECT_TRUE(f.evaluate(1300, true).drive);
  FailsafeDecision d = f.evaluate(1301, true);
  EXPECT_FALSE(d.drive);
  EXPECT_EQ(d.age_ms, 301u);
  // A copy of the command that arrives late (the original frame was lost) counts from when
  // the gateway took the command, not from its arrival; an older one changes nothing.
  Failsafe g{FailsafeConfig()};
  g.on_valid_setpoint(2080, 80);   // the command is from 2000
  g.on_valid_setpoint(2090, 200);  // an older command (1890): ignored
  EXPECT_EQ(g.evaluate(2100, true).age_ms, 100u);
  EXPECT_TRUE(g.evaluate(2300, true).drive);
  EXPECT_FALSE(g.evaluate(2301, true).drive);
  g.on_valid_setpoint(2310, 0);  // a new command resumes the output
  EXPECT_TRUE(g.evaluate(2311, true).drive);
  // A saturated age (65535: the command is at least that old) never revives the output.
  Failsafe h{FailsafeConfig()};
  h.on_valid_setpoint(100000, 0xFFFFu);
  EXPECT_FALSE(h.evaluate(100000, true).drive);
}

TEST(Failsafe, BadStateGivesNeutralAndCountsATrip) {
  Failsafe f{FailsafeConfig()};
  f.on_valid_setpoint(0);
  EXPECT_TRUE(f.evaluate(10, true).drive);
  const FailsafeDecision d = f.evaluate(20, false);
  EXPECT_FALSE(d.drive);
  EXPECT_EQ(d.flags, kTelemetryBadState);
  EXPECT_EQ(f.trips(), 1u);
  EXPECT_TRUE(f.evaluate(30, true).drive);
}

TEST(Failsafe, ConfigurableTimeoutAndClockWrap) {
  FailsafeConfig c;
  c.timeout_ms = 50;
  Failsafe f{c};
  f.on_valid_setpoint(0xFFFFFFF0u);
  EXPECT_TRUE(f.evaluate(0x00000010u, true).drive);  // 32 ms across the wrap
  EXPECT_FALSE(f.evaluate(0x00000030u, true).drive);
  EXPECT_EQ(f.trips(), 1u);
}

TEST(Failsafe, ValidateNamesTheField) {
  FailsafeConfig c;
  EXPECT_TRUE(c.validate().is_ok());
  c.timeout_ms = 5;
  EXPECT_STREQ(c.validate().field, "failsafe.timeout_ms");
}

}  // namespace
}  // namespace firmware
}  // namespace pasillo
