// The response-time analysis library (components/cli/rta/rta.hpp): the thesis's table 5.1 and its
// figures (eq. 5.3-5.7), a textbook example by hand, a brute-force scheduler as reference for
// the exact iteration, and the parser's rejections.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "components/cli/rta/rta.hpp"

namespace {

using pasillo::rta::Nanos;
using pasillo::rta::Task;

constexpr Nanos kMs = 1000000;

std::string read_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  EXPECT_TRUE(file.good()) << path;
  return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

Task make_task(const std::string& name, std::int64_t priority, Nanos c, Nanos t, Nanos d,
               Nanos b = 0) {
  Task task;
  task.name = name;
  task.priority = priority;
  task.c = c;
  task.t = t;
  task.d = d;
  task.b = b;
  return task;
}

std::vector<Task> thesis_tasks() {
  const pasillo::rta::ParseResult table = pasillo::rta::parse_task_table(
      read_text(std::string(PASILLO_SOURCE_DIR) + "/docs/rta/thesis_tasks.csv"));
  EXPECT_TRUE(table.ok) << table.error_line << ": " << table.error;
  return table.tasks;
}

TEST(RtaThesis, TableAsInTheThesis) {
  const std::vector<Task> tasks = thesis_tasks();
  ASSERT_EQ(tasks.size(), 4u);
  const char* names[] = {"Laser", "Decode", "Navigation", "XBee"};
  const std::int64_t priorities[] = {4, 3, 2, 1};
  const Nanos c[] = {7 * kMs, 29 * kMs, 32 * kMs, 3 * kMs};
  const Nanos t[] = {126 * kMs, 126 * kMs, 126 * kMs, 300 * kMs};
  const Nanos b[] = {369000, 369000, 369000, 0};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(tasks[i].name, names[i]);
    EXPECT_EQ(tasks[i].priority, priorities[i]);
    EXPECT_EQ(tasks[i].c, c[i]);
    EXPECT_EQ(tasks[i].t, t[i]);
    EXPECT_EQ(tasks[i].d, t[i]);
    EXPECT_EQ(tasks[i].b, b[i]);
  }
}

// Eq. 5.3-5.6: W = 7.369, 36.369, 68.369 and 207 ms, all below their deadlines.
TEST(RtaThesis, WorstCaseWorkOfEquation52) {
  const std::vector<Task> tasks = thesis_tasks();
  ASSERT_EQ(tasks.size(), 4u);
  const Nanos expected[] = {7369000, 36369000, 68369000, 207000000};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(pasillo::rta::worst_case_work(tasks, i), expected[i]) << tasks[i].name;
    EXPECT_LT(pasillo::rta::worst_case_work(tasks, i), tasks[i].d) << tasks[i].name;
  }
  EXPECT_EQ(pasillo::rta::format_ms(expected[0]), "7.369");
  EXPECT_EQ(pasillo::rta::format_ms(expected[3]), "207");
}

// Eq. 5.7: U = 7/126 + 29/126 + 32/126 + 3/300 = 54.968 %, which the thesis prints as 54,9 %
// (truncated) and calls 55 % in the text (rounded).
TEST(RtaThesis, UtilisationOfEquation57) {
  const double u = pasillo::rta::utilisation(thesis_tasks());
  EXPECT_NEAR(u, 68.0 / 126.0 + 3.0 / 300.0, 1e-12);
  EXPECT_GE(u * 100.0, 54.9);
  EXPECT_LT(u * 100.0, 55.0);
  EXPECT_EQ(static_cast<int>(u * 1000.0), 549);
}

// The exact response times: equal to W for the 126 ms tasks (every higher-priority task
// runs once), 71 ms for XBee (W's three releases of each are one in its 71 ms busy period).
TEST(RtaThesis, ExactResponseTimes) {
  const std::vector<Task> tasks = thesis_tasks();
  ASSERT_EQ(tasks.size(), 4u);
  const Nanos expected[] = {7369000, 36369000, 68369000, 71000000};
  for (std::size_t i = 0; i < 4; ++i) {
    const pasillo::rta::ResponseTime r = pasillo::rta::response_time(tasks, i);
    EXPECT_TRUE(r.meets) << tasks[i].name;
    EXPECT_EQ(r.response, expected[i]) << tasks[i].name;
  }
}

// The table's own Navigation blocking (0.309 ms, also in the text) gives 68.309 ms, not the
// 68.369 ms of eq. 5.5: the equation used Laser's 0.369 ms.
TEST(RtaThesis, NavigationBlockingOfTheTable) {
  std::vector<Task> tasks = thesis_tasks();
  ASSERT_EQ(tasks.size(), 4u);
  tasks[2].b = 309000;
  EXPECT_EQ(pasillo::rta::worst_case_work(tasks, 2), 68309000);
}

// Buttazzo, Hard Real-Time Computing Systems: C = (1, 2, 3), T = D = (4, 6, 10).
// By hand, from R0 = C_i + sum_hp C_j: R1: 1 -> 1; R2: 3 -> 2 + ceil(3/4) 1 = 3;
// R3: 6 -> 3 + 2*1 + 1*2 = 7
// -> 3 + 2 + 2*2 = 9 -> 3 + 3 + 4 = 10 -> 3 + 3 + 4 = 10.
TEST(RtaIteration, ButtazzoExample) {
  const std::vector<Task> tasks = {make_task("t1", 3, 1 * kMs, 4 * kMs, 4 * kMs),
                                   make_task("t2", 2, 2 * kMs, 6 * kMs, 6 * kMs),
                                   make_task("t3", 1, 3 * kMs, 10 * kMs, 10 * kMs)};
  const Nanos expected[] = {1 * kMs, 3 * kMs, 10 * kMs};
  const std::size_t steps[] = {1, 1, 4};
  for (std::size_t i = 0; i < 3; ++i) {
    const pasillo::rta::ResponseTime r = pasillo::rta::response_time(tasks, i);
    EXPECT_TRUE(r.meets);
    EXPECT_EQ(r.response, expected[i]) << tasks[i].name;
    EXPECT_EQ(r.iterations, steps[i]) << tasks[i].name;
  }
  // Eq. 5.2 is only sufficient: W3 = 3*1 + 2*2 + 3 = 10 is not < D3 = 10.
  EXPECT_EQ(pasillo::rta::worst_case_work(tasks, 2), 10 * kMs);
}

TEST(RtaIteration, MissStopsBeyondTheDeadline) {
  // t2 alone needs 2 + ceil(R/3) 2: 4 -> 6 -> 6, above D = 5.
  const std::vector<Task> tasks = {make_task("t1", 2, 2 * kMs, 3 * kMs, 3 * kMs),
                                   make_task("t2", 1, 2 * kMs, 5 * kMs, 5 * kMs)};
  const pasillo::rta::ResponseTime r = pasillo::rta::response_time(tasks, 1);
  EXPECT_FALSE(r.meets);
  EXPECT_GT(r.response, 5 * kMs);
}

TEST(RtaIteration, BlockingAddsOnce) {
  const std::vector<Task> tasks = {make_task("t1", 3, 1 * kMs, 4 * kMs, 4 * kMs, 500000),
                                   make_task("t2", 2, 2 * kMs, 6 * kMs, 6 * kMs, 1 * kMs)};
  // t2: 1 + 2 + 1 = 4 -> 3 + ceil(4/4) 1 = 4.
  EXPECT_EQ(pasillo::rta::response_time(tasks, 0).response, 1500000);
  EXPECT_EQ(pasillo::rta::response_time(tasks, 1).response, 4 * kMs);
}

TEST(RtaIteration, OverflowSaturatesAndMisses) {
  // W of `low` = ceil(1e12 ns / 1 ns) * 1e12 ns does not fit in 64 bits.
  const std::vector<Task> tasks = {make_task("hog", 2, 1000000 * kMs, 1, 1),
                                   make_task("low", 1, 1 * kMs, 1000000 * kMs, 1000000 * kMs)};
  EXPECT_EQ(pasillo::rta::worst_case_work(tasks, 1), pasillo::rta::kSaturated);
  EXPECT_EQ(pasillo::rta::format_ms(pasillo::rta::kSaturated), "overflow");
  const pasillo::rta::ResponseTime r = pasillo::rta::response_time(tasks, 1);
  EXPECT_FALSE(r.meets);
  EXPECT_FALSE(r.gave_up);
  EXPECT_EQ(r.iterations, 0u);
}

TEST(RtaIteration, GivesUpInsteadOfSpinning) {
  // R grows by 1 ns a step towards a 1000 s deadline: 10^12 steps.
  const std::vector<Task> tasks = {make_task("hp", 2, 1, 1, 1),
                                   make_task("low", 1, 1, 1000000 * kMs, 1000000 * kMs)};
  const pasillo::rta::ResponseTime r = pasillo::rta::response_time(tasks, 1);
  EXPECT_TRUE(r.gave_up);
  EXPECT_FALSE(r.meets);
  EXPECT_EQ(r.iterations, pasillo::rta::kMaxIterations);
}

TEST(RtaIteration, EqualPrioritiesInterfere) {
  const std::vector<Task> tasks = {make_task("a", 1, 1 * kMs, 4 * kMs, 4 * kMs),
                                   make_task("b", 1, 1 * kMs, 4 * kMs, 4 * kMs)};
  EXPECT_EQ(pasillo::rta::response_time(tasks, 0).response, 2 * kMs);
  EXPECT_EQ(pasillo::rta::worst_case_work(tasks, 1), 2 * kMs);
}

// First-job response time of task i under preemptive fixed priorities, all released at 0
// (the critical instant), simulated one ms at a time; 0 when it has not finished by `limit`.
std::int64_t simulated_response(const std::vector<std::int64_t>& c,
                                const std::vector<std::int64_t>& t, std::size_t i,
                                std::int64_t limit) {
  std::vector<std::int64_t> remaining(c.size(), 0);
  for (std::int64_t now = 0; now < limit; ++now) {
    for (std::size_t j = 0; j <= i; ++j) {
      if (now % t[j] == 0 && (j != i || now == 0)) remaining[j] += c[j];
    }
    for (std::size_t j = 0; j <= i; ++j) {  // index order = priority order
      if (remaining[j] > 0) {
        --remaining[j];
        if (j == i && remaining[j] == 0) return now + 1;
        break;
      }
    }
  }
  return 0;
}

TEST(RtaIteration, MatchesABruteForceScheduler) {
  std::mt19937 random(20261213);
  std::size_t checked_meets = 0;
  std::size_t checked_misses = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 2 + static_cast<std::size_t>(random() % 4);
    std::vector<std::int64_t> c(n);
    std::vector<std::int64_t> t(n);
    std::vector<Task> tasks;
    for (std::size_t j = 0; j < n; ++j) {
      t[j] = 3 + static_cast<std::int64_t>(random() % 30);
      c[j] = 1 + static_cast<std::int64_t>(random() % static_cast<std::uint32_t>(t[j] / 3 + 1));
      tasks.push_back(make_task("t" + std::to_string(j), static_cast<std::int64_t>(n - j),
                                c[j] * kMs, t[j] * kMs, t[j] * kMs));
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::int64_t simulated = simulated_response(c, t, i, t[i]);
      const pasillo::rta::ResponseTime r = pasillo::rta::response_time(tasks, i);
      ASSERT_EQ(r.meets, simulated != 0) << "trial " << trial << " task " << i;
      if (r.meets) {
        EXPECT_EQ(r.response, simulated * kMs) << "trial " << trial << " task " << i;
        ++checked_meets;
      } else {
        ++checked_misses;
      }
    }
  }
  EXPECT_GT(checked_meets, 300u);
  EXPECT_GT(checked_misses, 50u);
}

TEST(RtaParse, TimesAreExactDecimals) {
  Nanos value = 0;
  std::string why;
  ASSERT_TRUE(pasillo::rta::parse_time_ms("0.369", &value, &why));
  EXPECT_EQ(value, 369000);
  ASSERT_TRUE(pasillo::rta::parse_time_ms("126", &value, &why));
  EXPECT_EQ(value, 126 * kMs);
  ASSERT_TRUE(pasillo::rta::parse_time_ms("0.000001", &value, &why));
  EXPECT_EQ(value, 1);
  EXPECT_FALSE(pasillo::rta::parse_time_ms("0.0000001", &value, &why));
  EXPECT_FALSE(pasillo::rta::parse_time_ms("-1", &value, &why));
  EXPECT_EQ(why, "is negative");
  EXPECT_FALSE(pasillo::rta::parse_time_ms("1e3", &value, &why));
  EXPECT_FALSE(pasillo::rta::parse_time_ms("nan", &value, &why));
  EXPECT_FALSE(pasillo::rta::parse_time_ms(".", &value, &why));
  EXPECT_FALSE(pasillo::rta::parse_time_ms("1000001", &value, &why));
}

struct BadTable {
  const char* text;
  std::size_t line;
  const char* says;
};

void PrintTo(const BadTable& bad, std::ostream* os) {
  *os << '"' << bad.text << '"';
}

class RtaParseBad : public ::testing::TestWithParam<BadTable> {};

TEST_P(RtaParseBad, NamesTheLine) {
  const pasillo::rta::ParseResult table = pasillo::rta::parse_task_table(GetParam().text);
  EXPECT_FALSE(table.ok);
  EXPECT_TRUE(table.tasks.empty());
  EXPECT_EQ(table.error_line, GetParam().line) << table.error;
  EXPECT_NE(table.error.find(GetParam().says), std::string::npos) << table.error;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RtaParseBad,
    ::testing::Values(
        BadTable{"name,priority,C_ms,T_ms,D_ms\na,1,1,2,2\n", 1, "missing column 'B_ms'"},
        BadTable{"name,priority,C_ms,T_ms,D_ms,B_ms,X\n", 1, "unknown column 'X'"},
        BadTable{"name,priority,C_ms,T_ms,D_ms,B_ms\n", 1, "empty table"},
        BadTable{"# nothing\n\n", 2, "no header"},
        BadTable{"name,priority,C_ms,T_ms,D_ms,B_ms\n# c\na,1,x,2,2,0\n", 3, "C_ms 'x'"},
        BadTable{"name,priority,C_ms,T_ms,D_ms,B_ms\na,1,1,2,2,-0.5\n", 2, "negative"},
        BadTable{"name,priority,C_ms,T_ms,D_ms,B_ms\na,-1,1,2,2,0\n", 2, "priority"},
        BadTable{"name,priority,C_ms,T_ms,D_ms,B_ms\na,1.5,1,2,2,0\n", 2, "not an integer"},
        BadTable{"name,priority,C_ms,T_ms,D_ms,B_ms\na,1,1,2,2,0\na,2,1,2,2,0\n", 3,
                 "duplicate task name 'a'"},
        BadTable{"name,priority,C_ms,T_ms,D_ms,B_ms\na,1,1,2,3,0\n", 2, "D <= T"},
        BadTable{"name,priority,C_ms,T_ms,D_ms,B_ms\na,1,0,2,2,0\n", 2, "C_ms must be > 0"},
        BadTable{"name,priority,C_ms,T_ms,D_ms,B_ms\na,1,1,2,2\n", 2, "5 fields, the header has 6"},
        BadTable{"name,priority,C_ms,T_ms,D_ms,B_ms\n,1,1,2,2,0\n", 2, "name is empty"}));

TEST(RtaParse, ColumnsInAnyOrderCommentsAndCrlf) {
  const pasillo::rta::ParseResult table = pasillo::rta::parse_task_table(
      "# a comment\r\nB_ms,D_ms,T_ms,C_ms,priority,name\r\n\r\n0.5, 10, 20, 3, 7, worker\r\n");
  ASSERT_TRUE(table.ok) << table.error;
  ASSERT_EQ(table.tasks.size(), 1u);
  EXPECT_EQ(table.tasks[0].name, "worker");
  EXPECT_EQ(table.tasks[0].priority, 7);
  EXPECT_EQ(table.tasks[0].c, 3 * kMs);
  EXPECT_EQ(table.tasks[0].t, 20 * kMs);
  EXPECT_EQ(table.tasks[0].d, 10 * kMs);
  EXPECT_EQ(table.tasks[0].b, 500000);
  EXPECT_EQ(table.tasks[0].line, 4u);
}

}  // namespace
