// The navigator's command hold: re-sends every period whether scans arrive or
// not, on a grid from the fresh command, exact within the grace time, fading linearly to neutral at
// hold_s, neutral up to neutral_s, then silent; off at hold_s 0.
#include <gtest/gtest.h>

#include "components/navigator/command_hold.hpp"

namespace pasillo {
namespace navigator {
namespace {

TEST(CommandHold, OffWhenTheHoldTimeIsZero) {
  CommandHold hold(HoldConfig{0.0, 0.1, 0.1, 1.0});
  hold.on_fresh(10.0, 0.5f);
  for (double t = 10.0; t < 11.0; t += 0.01) EXPECT_FALSE(hold.due(t).has_value());
  EXPECT_FALSE(hold.next_due_in(10.0).has_value());
}

TEST(CommandHold, ResendsEveryPeriodFadingToNeutralThenFallsSilent) {
  // Times in binary fractions of a second, so that the steps are exact.
  CommandHold hold(HoldConfig{0.5, 0.125, 0.0, 0.0});
  hold.on_fresh(64.0, 0.8f);
  EXPECT_FALSE(hold.due(64.0625).has_value()) << "not before a period";
  EXPECT_DOUBLE_EQ(*hold.next_due_in(64.0625), 0.0625);
  const auto first = hold.due(64.125);
  ASSERT_TRUE(first.has_value());
  EXPECT_NEAR(*first, 0.8f * 0.75f, 1e-5f);
  EXPECT_FALSE(hold.due(64.1875).has_value());
  const auto second = hold.due(64.25);
  ASSERT_TRUE(second.has_value());
  EXPECT_NEAR(*second, 0.4f, 1e-5f);
  const auto third = hold.due(64.375);
  ASSERT_TRUE(third.has_value());
  EXPECT_NEAR(*third, 0.2f, 1e-5f);
  EXPECT_FALSE(hold.due(64.5).has_value()) << "silent once hold_s has passed";
  EXPECT_FALSE(hold.due(64.625).has_value());
  EXPECT_FALSE(hold.next_due_in(64.625).has_value());
}

TEST(CommandHold, ExactCopiesWithinTheGraceThenTheFadeThenNeutralUntilSilence) {
  // Copies every 1/32 s; exact up to 1/8 s; neutral at 1/2 s; silent at 1 s.
  CommandHold hold(HoldConfig{0.5, 0.03125, 0.125, 1.0});
  hold.on_fresh(8.0, 0.6f);
  for (double t = 8.03125; t <= 8.125; t += 0.03125) {
    const auto copy = hold.due(t);
    ASSERT_TRUE(copy.has_value()) << t;
    EXPECT_FLOAT_EQ(*copy, 0.6f) << "an exact copy while no scan is missing";
  }
  const auto faded = hold.due(8.3125);  // halfway between 1/8 s and 1/2 s
  ASSERT_TRUE(faded.has_value());
  EXPECT_NEAR(*faded, 0.3f, 1e-5f);
  for (double t = 8.5; t < 9.0; t += 0.03125) {
    const auto neutral = hold.due(t);
    ASSERT_TRUE(neutral.has_value()) << t;
    EXPECT_EQ(*neutral, 0.0f) << "neutral copies after the fade: the navigator is alive";
  }
  EXPECT_FALSE(hold.due(9.0).has_value()) << "silent once neutral_s has passed";
  EXPECT_FALSE(hold.due(9.5).has_value());
}

TEST(CommandHold, ALateCopyDoesNotDelayTheNextOnes) {
  // Slots at 1/8, 2/8, 3/8 s after the fresh command, whatever the wake-ups.
  CommandHold hold(HoldConfig{1.0, 0.125, 1.0, 0.0});
  hold.on_fresh(0.0, 0.5f);
  ASSERT_TRUE(hold.due(0.1875).has_value()) << "a copy 1/16 s late";
  EXPECT_DOUBLE_EQ(*hold.next_due_in(0.1875), 0.0625) << "the next one on its slot";
  EXPECT_FALSE(hold.due(0.2).has_value());
  ASSERT_TRUE(hold.due(0.25).has_value());
  ASSERT_TRUE(hold.due(0.625).has_value()) << "a wake-up two slots late: one copy";
  EXPECT_FALSE(hold.due(0.6875).has_value()) << "no burst for the missed slots";
  EXPECT_TRUE(hold.due(0.75).has_value());
}

TEST(CommandHold, AFreshCommandRestartsTheHoldAndClearStopsIt) {
  CommandHold hold(HoldConfig{0.5, 0.125, 0.0, 0.0});
  hold.on_fresh(0.0, -0.6f);
  ASSERT_TRUE(hold.due(0.125).has_value());
  hold.on_fresh(0.1875, 0.3f);
  EXPECT_FALSE(hold.due(0.25).has_value()) << "the period counts from the fresh command";
  const auto held = hold.due(0.3125);
  ASSERT_TRUE(held.has_value());
  EXPECT_NEAR(*held, 0.3f * 0.75f, 1e-5f);
  hold.clear();
  EXPECT_FALSE(hold.due(0.4375).has_value());
}

}  // namespace
}  // namespace navigator
}  // namespace pasillo
