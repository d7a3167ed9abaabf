// The gateway's command order (gateway/command_order.hpp): stamps never go back;
// equal stamps (held copies, two owners' commands for one scan) pass; the 32-bit
// millisecond stamp wraps. Regression of the chaos flights' finding: a navigator
// resumed after a hang took ownership back and its backlog (older scans than the
// standby's last command) reached the firmware (docs/RELIABILITY.md).
#include <gtest/gtest.h>

#include "gateway/command_order.hpp"

namespace pasillo {
namespace gateway {
namespace {

TEST(CommandOrder, AResumedOwnersBacklogIsRefused) {
  CommandOrder order;
  EXPECT_TRUE(order.accept(1000));   // nav_active, scan 1000
  EXPECT_TRUE(order.accept(1100));   // nav_active hangs; nav_standby, scan 1100
  EXPECT_TRUE(order.accept(1200));   // nav_standby, scan 1200
  EXPECT_FALSE(order.accept(1010));  // nav_active resumes with its backlog of old scans
  EXPECT_FALSE(order.accept(1110));
  EXPECT_TRUE(order.accept(1300));  // its first fresh scan
  EXPECT_EQ(order.rejected(), 2u);
}

TEST(CommandOrder, EqualStampsPassAndTheClockWraps) {
  CommandOrder order;
  EXPECT_TRUE(order.accept(0xFFFFFFF0u));
  EXPECT_TRUE(order.accept(0xFFFFFFF0u));  // a held copy of the same command
  EXPECT_TRUE(order.accept(0x00000010u));  // 32 ms later, across the wrap
  EXPECT_FALSE(order.accept(0xFFFFFFFFu));
  EXPECT_EQ(order.rejected(), 1u);
}

TEST(CommandAge, OlderThanTheBoundIsStaleAcrossTheWrapAndZeroTurnsItOff) {
  EXPECT_FALSE(command_is_stale(1000, 1300, 300));  // exactly the bound: still fresh
  EXPECT_TRUE(command_is_stale(1000, 1301, 300));
  EXPECT_TRUE(command_is_stale(0xFFFFFF00u, 0x00000100u, 300));   // 512 ms, across the wrap
  EXPECT_FALSE(command_is_stale(0xFFFFFF00u, 0x00000010u, 300));  // 272 ms
  EXPECT_FALSE(command_is_stale(2000, 1000, 300)) << "a stamp ahead of the clock";
  EXPECT_FALSE(command_is_stale(0, 100000, 0)) << "0: off";
}

}  // namespace
}  // namespace gateway
}  // namespace pasillo
