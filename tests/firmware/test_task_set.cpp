// The firmware's task set: deadline-monotonic priorities, periods derived from
// the laser line, the failsafe's trip age, and the documented RTA table
// (docs/rta/f28335_tasks.csv) against the code.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/app/task_set.hpp"

using namespace pasillo::firmware;
using pasillo::core::Status;

TEST(FirmwareTaskSet, DeadlineMonotonicRanksByDeadlineThenIndex) {
  TaskTiming t[4] = {{"a", 100, 100, 0}, {"b", 10, 10, 0}, {"c", 50, 40, 0}, {"d", 10, 10, 0}};
  assign_deadline_monotonic(t, 4);
  EXPECT_EQ(t[1].priority, 4);  // shortest deadline, first of the tie
  EXPECT_EQ(t[3].priority, 3);
  EXPECT_EQ(t[2].priority, 2);
  EXPECT_EQ(t[0].priority, 1);
}

TEST(FirmwareTaskSet, DefaultsFollowTheLine) {
  const FirmwareConfig config;
  TaskSet set;
  ASSERT_EQ(make_task_set(config, &set), Status::kOk);
  // 1435-byte MS frames at 115200 baud: scans arrive every 124.566 ms, not every 100 ms.
  EXPECT_EQ(set.scan_period_us, 124566u);
  EXPECT_EQ(set.task[kLaserTask].period_us, 10000u);
  EXPECT_EQ(set.task[kXbeeTask].period_us, 10000u);
  EXPECT_EQ(set.task[kDecodeTask].period_us, 124566u);
  EXPECT_EQ(set.task[kNavigationTask].deadline_us, 124566u);
  EXPECT_EQ(set.task[kLaserTask].priority, 4);
  EXPECT_EQ(set.task[kXbeeTask].priority, 3);
  EXPECT_EQ(set.task[kDecodeTask].priority, 2);
  EXPECT_EQ(set.task[kNavigationTask].priority, 1);
  // 10 ms period + 10 ms deadline + one 73 Hz frame (13.699 ms).
  EXPECT_EQ(set.pwm_frame_us, 13699u);
  EXPECT_EQ(set.failsafe_reaction_us, 33699u);
  EXPECT_EQ(failsafe_trip_age_ms(config, set), 266u);  // neutral on the pin by 300 ms

  FirmwareConfig slow = config;
  slow.laser.baud = 19200u;  // the URG-04LX's power-on rate
  ASSERT_EQ(make_task_set(slow, &set), Status::kOk);
  EXPECT_EQ(set.scan_period_us, 747396u);
  FirmwareConfig tight = config;
  tight.failsafe.timeout_ms = 30u;  // below the reaction: no trip age
  ASSERT_EQ(make_task_set(tight, &set), Status::kOk);
  EXPECT_EQ(failsafe_trip_age_ms(tight, set), 0u);
}

TEST(FirmwareTaskSet, DocumentedTableIsTheCode) {
  std::ifstream in(std::string(PASILLO_SOURCE_DIR) + "/docs/rta/f28335_tasks.csv");
  ASSERT_TRUE(in) << "docs/rta/f28335_tasks.csv";
  struct Row {
    int priority;
    double t_ms;
    double d_ms;
  };
  std::map<std::string, Row> rows;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      EXPECT_EQ(line, "name,priority,C_ms,T_ms,D_ms,B_ms");
      header = true;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 6u) << line;
    rows[f[0]] = Row{std::stoi(f[1]), std::stod(f[3]), std::stod(f[4])};
  }
  TaskSet set;
  ASSERT_EQ(make_task_set(FirmwareConfig(), &set), Status::kOk);
  for (const TaskTiming& t : set.task) {
    ASSERT_EQ(rows.count(t.name), 1u) << t.name;
    const Row& r = rows[t.name];
    // The interrupts sit above every task: the tasks keep their relative order.
    EXPECT_EQ(r.priority, t.priority) << t.name;
    EXPECT_NEAR(r.t_ms, t.period_us / 1000.0, 0.0005) << t.name;
    EXPECT_NEAR(r.d_ms, t.deadline_us / 1000.0, 0.0005) << t.name;
  }
}
