// The gateway's command order (gateway/command_order.hpp): stamps never go back;
// an equal stamp passes from the writer it was taken from (held copies) and not
// from another (two navigators' commands for one scan); the 32-bit millisecond
// stamp wraps. Regressions of the chaos flights' findings (docs/RELIABILITY.md):
// 1, a navigator resumed after a hang took ownership back and its backlog (older
// scans than the standby's last command) reached the firmware; 5, a restarted
// gateway took one sample of each navigator for the same scan, and the firmware
// followed the second.
#include <gtest/gtest.h>

#include "gateway/command_order.hpp"

namespace pasillo {
namespace gateway {
namespace {

const WriterId kActive = {0x01, 0x0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x01, 0x03};
const WriterId kStandby = {0x01, 0x0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x02, 0x03};
constexpr OrderCheck kOk = OrderCheck::kAccepted;

TEST(CommandOrder, AResumedOwnersBacklogIsRefused) {
  CommandOrder order;
  EXPECT_EQ(order.accept(1000, kActive), kOk);   // nav_active, scan 1000
  EXPECT_EQ(order.accept(1100, kStandby), kOk);  // nav_active hangs; nav_standby, scan 1100
  EXPECT_EQ(order.accept(1200, kStandby), kOk);  // nav_standby, scan 1200
  // nav_active resumes with its backlog of old scans
  EXPECT_EQ(order.accept(1010, kActive), OrderCheck::kOutOfOrder);
  EXPECT_EQ(order.accept(1110, kActive), OrderCheck::kOutOfOrder);
  EXPECT_EQ(order.accept(1300, kActive), kOk);  // its first fresh scan
  EXPECT_EQ(order.rejected(), 2u);
}

TEST(CommandOrder, HeldCopiesPassAndTheClockWraps) {
  CommandOrder order;
  EXPECT_EQ(order.accept(0xFFFFFFF0u, kActive), kOk);
  EXPECT_EQ(order.accept(0xFFFFFFF0u, kActive), kOk);  // a held copy of the same command
  EXPECT_EQ(order.accept(0x00000010u, kActive), kOk);  // 32 ms later, across the wrap
  EXPECT_EQ(order.accept(0xFFFFFFFFu, kActive), OrderCheck::kOutOfOrder);
  EXPECT_EQ(order.rejected(), 1u);
}

TEST(CommandOrder, ARestartedGatewayFollowsOneWriterPerScan) {
  // Finding 5: before exclusive ownership settles, a new reader takes one sample of each
  // navigator for the same scan; their yaws differ (different rate-limit histories).
  CommandOrder order;
  EXPECT_EQ(order.accept(5000, kStandby), kOk);
  EXPECT_EQ(order.accept(5000, kActive), OrderCheck::kSameScanOtherWriter);
  EXPECT_EQ(order.accept(5000, kStandby), kOk) << "the first writer's held copy";
  EXPECT_EQ(order.accept(5025, kActive), kOk) << "the owner's next scan";
  EXPECT_EQ(order.accept(5025, kStandby), OrderCheck::kSameScanOtherWriter);
  EXPECT_EQ(order.rejected(), 2u);
  EXPECT_STREQ(order_check_name(OrderCheck::kSameScanOtherWriter), "same_scan_other_writer");
  EXPECT_STREQ(order_check_name(OrderCheck::kOutOfOrder), "out_of_order");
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
