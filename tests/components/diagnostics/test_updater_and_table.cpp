// DiagnosticsUpdater (names, 1 Hz and on each level change) and DiagnosticsTable
// (latest per status, STALE after the timeout, worst level per node); time
// injected, no sleeps.
#include <gtest/gtest.h>

#include "components/common/diagnostics/diagnostics_table.hpp"
#include "components/common/diagnostics/updater.hpp"

namespace pasillo {
namespace diagnostics {
namespace {

TEST(DiagnosticsUpdater, NamesStatusesAsRosDoesAndPublishesOncePerPeriod) {
  DiagnosticsUpdater u("laser", "H1234", 1.0);
  u.add("scan rate", [](StatusBuilder& b) {
    b.summary(Level::kOk, "9.8 Hz");
    b.add("rate_hz", 9.8, 1);
  });
  diagnostic_msgs::msg::DiagnosticArray a;
  EXPECT_TRUE(u.update(0.0, &a));  // the first update is published
  ASSERT_EQ(a.status().size(), 1u);
  EXPECT_EQ(a.status()[0].name(), "laser: scan rate");
  EXPECT_EQ(a.status()[0].hardware_id(), "H1234");
  ASSERT_EQ(a.status()[0].values().size(), 1u);
  EXPECT_EQ(a.status()[0].values()[0].key(), "rate_hz");
  EXPECT_EQ(a.status()[0].values()[0].value(), "9.8");
  int due = 0;
  for (int i = 1; i <= 30; ++i) due += u.update(i * 0.1, &a) ? 1 : 0;
  EXPECT_EQ(due, 3);                             // at 1, 2 and 3 s
  EXPECT_EQ(a.status()[0].values().size(), 1u);  // values are refilled, not appended
}

TEST(DiagnosticsUpdater, ALevelChangeIsPublishedAtOnce) {
  DiagnosticsUpdater u("gateway", "host", 1.0);
  Level level = Level::kOk;
  u.add("link", [&](StatusBuilder& b) { b.summary(level, "link"); });
  diagnostic_msgs::msg::DiagnosticArray a;
  ASSERT_TRUE(u.update(0.0, &a));
  EXPECT_FALSE(u.update(0.1, &a));
  level = Level::kWarn;
  EXPECT_TRUE(u.update(0.2, &a));
  EXPECT_EQ(a.status()[0].level(), static_cast<uint8_t>(Level::kWarn));
  EXPECT_FALSE(u.update(0.3, &a));  // no change since
  level = Level::kOk;
  EXPECT_TRUE(u.update(0.4, &a));
}

TEST(DiagnosticsUpdater, AThrowingTaskIsAnErrorStatus) {
  DiagnosticsUpdater u("sim", "host");
  u.add("rtf", [](StatusBuilder&) { throw std::runtime_error("boom"); });
  diagnostic_msgs::msg::DiagnosticArray a;
  ASSERT_TRUE(u.update(0.0, &a));
  EXPECT_EQ(a.status()[0].level(), static_cast<uint8_t>(Level::kError));
}

TEST(StatusBuilder, MergeKeepsTheWorstLevel) {
  diagnostic_msgs::msg::DiagnosticStatus s;
  StatusBuilder b(&s);
  b.merge(Level::kOk, "fine");
  b.merge(Level::kWarn, "slow");
  b.merge(Level::kOk, "fine again");
  EXPECT_EQ(b.level(), Level::kWarn);
  EXPECT_EQ(s.message(), "slow");
  b.merge(Level::kWarn, "lossy");
  EXPECT_EQ(s.message(), "slow; lossy");
  EXPECT_EQ(worst(Level::kError, Level::kStale), Level::kStale);
}

diagnostic_msgs::msg::DiagnosticArray array_of(
    std::initializer_list<std::pair<const char*, Level>> statuses) {
  diagnostic_msgs::msg::DiagnosticArray a;
  for (const auto& p : statuses) {
    diagnostic_msgs::msg::DiagnosticStatus s;
    s.name(p.first);
    s.level(static_cast<uint8_t>(p.second));
    s.message("m");
    a.status().push_back(s);
  }
  return a;
}

TEST(DiagnosticsTable, WorstLevelPerNodeAndStaleAfterTheTimeout) {
  DiagnosticsTable t(3.0);
  t.add(array_of({{"laser: scan rate", Level::kOk}, {"laser: frames", Level::kWarn}}), 10.0);
  t.add(array_of({{"filter: scans", Level::kOk}}), 10.0);
  auto nodes = t.snapshot(11.0);
  ASSERT_EQ(nodes.size(), 2u);
  EXPECT_EQ(nodes[0].node, "filter");
  EXPECT_EQ(nodes[0].level, Level::kOk);
  EXPECT_EQ(nodes[1].node, "laser");
  EXPECT_EQ(nodes[1].level, Level::kWarn);
  ASSERT_EQ(nodes[1].statuses.size(), 2u);
  EXPECT_NEAR(nodes[1].statuses[0].age_s, 1.0, 1e-9);

  // The laser keeps talking, the filter is silent past the timeout: it reads STALE.
  t.add(array_of({{"laser: scan rate", Level::kOk}, {"laser: frames", Level::kOk}}), 13.5);
  nodes = t.snapshot(13.6);
  EXPECT_EQ(nodes[0].level, Level::kStale);
  EXPECT_EQ(nodes[0].statuses[0].reported, Level::kOk);
  EXPECT_NE(nodes[0].statuses[0].message.find("no update"), std::string::npos);
  EXPECT_EQ(nodes[1].level, Level::kOk);
  // Back when it talks again.
  t.add(array_of({{"filter: scans", Level::kOk}}), 14.0);
  EXPECT_EQ(t.snapshot(14.1)[0].level, Level::kOk);
  EXPECT_EQ(t.arrays(), 4u);
}

TEST(DiagnosticsTable, NodeOfAStatusName) {
  EXPECT_EQ(node_of("navigator_ground: compute time"), "navigator_ground");
  EXPECT_EQ(node_of("lonely"), "lonely");
}

}  // namespace
}  // namespace diagnostics
}  // namespace pasillo
