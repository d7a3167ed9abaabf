// The navigator's command hold: re-sends every period while scans are
// missing, fading linearly to neutral, silent after hold_s, and off at 0.
#include <gtest/gtest.h>

#include "components/navigator/command_hold.hpp"

namespace pasillo {
namespace navigator {
namespace {

TEST(CommandHold, OffWhenTheHoldTimeIsZero) {
  CommandHold hold(HoldConfig{0.0, 0.1});
  hold.on_fresh(10.0, 0.5f);
  for (double t = 10.0; t < 11.0; t += 0.01) EXPECT_FALSE(hold.due(t).has_value());
}

TEST(CommandHold, ResendsEveryPeriodFadingToNeutralThenFallsSilent) {
  // Times in binary fractions of a second, so that the steps are exact.
  CommandHold hold(HoldConfig{0.5, 0.125});
  hold.on_fresh(64.0, 0.8f);
  EXPECT_FALSE(hold.due(64.0625).has_value()) << "not before a period";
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
}

TEST(CommandHold, AFreshCommandRestartsTheHoldAndClearStopsIt) {
  CommandHold hold(HoldConfig{0.5, 0.125});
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
