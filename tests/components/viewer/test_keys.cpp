// The viewer's keys: which action each key takes and the samples they send
// (the same NavigatorSelect as `pasillo nav select`, the same LaserCommand codes).
#include <gtest/gtest.h>

#include "components/viewer/keys.hpp"
#include "pasillo/msg/YawCommand.h"

namespace pasillo {
namespace viewer {
namespace {

namespace y = pasillo::msg::YawCommand_Constants;
namespace l = pasillo::msg::LaserCommand_Constants;

TEST(Keys, EveryDocumentedKeyHasItsAction) {
  EXPECT_EQ(action_for_key('1').kind, ActionKind::kMethod);
  EXPECT_EQ(action_for_key('1').code, y::METHOD_AXIS);
  EXPECT_EQ(action_for_key('2').code, y::METHOD_POTENTIAL);
  EXPECT_EQ(action_for_key('3').code, y::METHOD_ND);
  EXPECT_EQ(action_for_key('n').kind, ActionKind::kNextNavigator);
  EXPECT_EQ(action_for_key('i').kind, ActionKind::kLaser);
  EXPECT_EQ(action_for_key('i').code, l::INIT);
  EXPECT_EQ(action_for_key('s').code, l::START);
  EXPECT_EQ(action_for_key('x').code, l::STOP);
  EXPECT_EQ(action_for_key('p').kind, ActionKind::kSnapshot);
  EXPECT_EQ(action_for_key('q').kind, ActionKind::kQuit);
  EXPECT_EQ(action_for_key(27).kind, ActionKind::kQuit);
  EXPECT_EQ(action_for_key(-1).kind, ActionKind::kNone);
  EXPECT_EQ(action_for_key('z').kind, ActionKind::kNone);
  // waitKey may report modifier bits above the low byte.
  EXPECT_EQ(action_for_key(0x100000 | '3').code, y::METHOD_ND);
  EXPECT_EQ(action_for_key(']').kind, ActionKind::kParamSelect);
  EXPECT_EQ(action_for_key(']').code, 1);
  EXPECT_EQ(action_for_key('[').code, 0);
  EXPECT_EQ(action_for_key('+').kind, ActionKind::kParamStep);
  EXPECT_EQ(action_for_key('+').code, 1);
  EXPECT_EQ(action_for_key('=').code, 1) << "+ without shift";
  EXPECT_EQ(action_for_key('-').code, 0);
  EXPECT_EQ(key_help().size(), 6u) << "two columns of three under the robot view";
}

TEST(Keys, MethodKeyBroadcastsLikeTheCli) {
  const pasillo::msg::NavigatorSelect s = method_selection(y::METHOD_POTENTIAL);
  EXPECT_EQ(s.target(), "");
  EXPECT_EQ(s.method(), y::METHOD_POTENTIAL);
  EXPECT_TRUE(s.active());
  EXPECT_EQ(s.strength(), -1);
}

TEST(Keys, NavigatorKeySelectsTheNextKeepingItsMethod) {
  const pasillo::msg::NavigatorSelect s = navigator_selection("nav-b");
  EXPECT_EQ(s.target(), "nav-b");
  EXPECT_EQ(s.method(), 255) << "a method code outside 0..2 keeps the navigator's method";
  EXPECT_TRUE(s.active());
  EXPECT_EQ(s.strength(), -1);
  const std::vector<std::string> ids = {"nav-a", "nav-b", "nav-c"};
  EXPECT_EQ(next_navigator(ids, "nav-a"), "nav-b");
  EXPECT_EQ(next_navigator(ids, "nav-c"), "nav-a");
  EXPECT_EQ(next_navigator(ids, ""), "nav-a");
  EXPECT_EQ(next_navigator({}, "nav-a"), "");
}

TEST(Keys, LaserCommandIsStamped) {
  const pasillo::msg::LaserCommand c = laser_command(l::START);
  EXPECT_EQ(c.command(), l::START);
  EXPECT_GT(c.stamp().sec(), 0);
}

}  // namespace
}  // namespace viewer
}  // namespace pasillo
