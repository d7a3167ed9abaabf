// The soak's judgment (tests/soak/soak_judge.hpp): the slope test flags a leak
// of 1 MiB/min in a 60 s run and a slow one in an hour, passes a flat series
// with allocator noise and one-off steps of the size measured on the chain,
// and flags fds or threads that rise; the drop ledger counts drops,
// duplicates and unknown stamps; the CSV reads back what was written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "tests/soak/scan_ledger.hpp"
#include "tests/soak/soak_csv.hpp"
#include "tests/soak/soak_judge.hpp"

namespace pasillo {
namespace soak {
namespace {

// One row a second for `seconds`; rss(t) gives KiB, rounded to 4 KiB pages.
template <class Rss>
std::vector<Row> series(double seconds, Rss rss, int fds = 30, int threads = 12) {
  std::vector<Row> rows;
  for (double t = 1.0; t <= seconds; t += 1.0) {
    rows.push_back(Row{t, 4.0 * std::round(rss(t) / 4.0), fds, threads, 5.0});
  }
  return rows;
}

TEST(SoakJudge, SlopeOfALine) {
  EXPECT_NEAR(least_squares_slope({0, 1, 2, 3}, {1, 3, 5, 7}), 2.0, 1e-12);
  EXPECT_EQ(least_squares_slope({1}, {5}), 0.0);
  EXPECT_EQ(least_squares_slope({2, 2}, {1, 5}), 0.0);
}

TEST(SoakJudge, FlagsALeakOfOneMibPerMinuteInTheShortRun) {
  const GrowthLimits limits;
  const auto rows = series(60.0, [](double t) { return 30000.0 + 1024.0 * t / 60.0; });
  const ProcessVerdict v = judge_process("leaky", rows, 15.0, limits);
  EXPECT_FALSE(v.pass);
  EXPECT_NEAR(v.rss_slope_kib_per_min, 1024.0, 10.0);
  ASSERT_FALSE(v.reasons.empty());
  EXPECT_NE(v.reasons[0].find("RSS slope"), std::string::npos) << v.reasons[0];
  // The smallest leak per scan: one malloc chunk (32 B) at 40 Hz, 75 KiB/min.
  const auto per_scan = series(60.0, [](double t) { return 30000.0 + 32.0 * 40.0 * t / 1024.0; });
  EXPECT_FALSE(judge_process("per-scan", per_scan, 15.0, limits).pass);
}

TEST(SoakJudge, FlagsASlowLeakInTheHourRun) {
  // 100 B per scan at 40 Hz (234 KiB/min) fails the slope; 8 KiB/min (one double per frame of
  // a 20 fps viewer, kept forever) stays under the slope limit but not the growth limit.
  const GrowthLimits limits;
  const auto fast = series(3600.0, [](double t) { return 30000.0 + 234.0 * t / 60.0; });
  EXPECT_FALSE(judge_process("fast", fast, 360.0, limits).pass);
  const auto slow = series(3600.0, [](double t) { return 30000.0 + 8.0 * t / 60.0; });
  const ProcessVerdict v = judge_process("slow", slow, 360.0, limits);
  EXPECT_FALSE(v.pass);
  EXPECT_LT(v.rss_slope_kib_per_min, limits.rss_slope_kib_per_min);
  EXPECT_GT(v.rss_growth_kib, limits.rss_growth_kib);
}

TEST(SoakJudge, PassesAFlatSeriesWithNoiseAndAStep) {
  const GrowthLimits limits;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-8.0, 8.0);
  // Page-level noise in the short run; a one-off step of 132 KiB in the middle of an hour.
  const auto rows = series(60.0, [&](double) { return 40000.0 + noise(rng); });
  EXPECT_TRUE(judge_process("flat", rows, 15.0, limits).pass);
  const auto stepped =
      series(3600.0, [&](double t) { return 40000.0 + (t > 1800.0 ? 132.0 : 0.0); });
  const ProcessVerdict v = judge_process("stepped", stepped, 360.0, limits);
  EXPECT_TRUE(v.pass) << (v.reasons.empty() ? "" : v.reasons[0]);
}

TEST(SoakJudge, FlagsRisingFdsAndThreads) {
  const GrowthLimits limits;
  auto rows = series(60.0, [](double) { return 30000.0; });
  rows[40].fds += 1;
  EXPECT_FALSE(judge_process("fd", rows, 15.0, limits).pass);
  rows[40].fds -= 1;
  rows[50].threads += 1;
  EXPECT_FALSE(judge_process("thread", rows, 15.0, limits).pass);
  rows[50].threads -= 2;  // fewer is no growth
  EXPECT_TRUE(judge_process("fewer", rows, 15.0, limits).pass);
}

TEST(SoakJudge, TooFewSamplesFail) {
  const auto rows = series(20.0, [](double) { return 30000.0; });
  EXPECT_FALSE(judge_process("short", rows, 15.0, GrowthLimits{}).pass);
}

TEST(ScanLedger, CountsAnswersDropsDuplicatesAndUnknownStamps) {
  ScanLedger ledger(1000);
  ledger.sent(100, 0, false);  // warm-up: not judged
  ledger.sent(200, 10, true);
  ledger.sent(300, 20, true);
  ledger.sent(400, 30, true);
  ledger.answered(50, 5);     // before the stream: ignored
  ledger.answered(200, 510);  // 500 ns
  ledger.answered(200, 520);  // a held copy
  ledger.answered(400, 1030);
  ledger.answered(350, 40);  // never sent
  ledger.retire(1015);       // retires 100 and 200 (sent before 15)
  LedgerCounts c = ledger.counts();
  EXPECT_EQ(c.judged, 1u);
  EXPECT_EQ(c.answered, 1u);
  ledger.retire(0, true);
  c = ledger.counts();
  EXPECT_EQ(c.sent, 4u);
  EXPECT_EQ(c.judged, 3u);
  EXPECT_EQ(c.answered, 2u);
  EXPECT_EQ(c.dropped, 1u);  // 300
  EXPECT_EQ(c.duplicates, 1u);
  EXPECT_EQ(c.unknown, 1u);
  ledger.answered(300, 2000);  // too late: retired
  EXPECT_EQ(ledger.counts().unknown, 2u);
}

TEST(ScanLedger, LatencyPercentilesFromTheHistogram) {
  ScanLedger ledger(int64_t{10} * 1000000000);
  for (int i = 0; i < 100; ++i) {
    const int64_t stamp = 1000 + i;
    ledger.sent(stamp, 0, true);
    ledger.answered(stamp, (i < 99 ? 1 : 40) * 1000000LL);  // 99 at 1 ms, one at 40 ms
  }
  const LedgerCounts c = ledger.counts();
  EXPECT_NEAR(c.latency_p50_ms, 1.0, 0.051);
  EXPECT_NEAR(c.latency_p99_ms, 1.0, 0.051);
  EXPECT_DOUBLE_EQ(c.latency_max_ms, 40.0);
}

TEST(SoakCsv, ReadsBackWhatWasWritten) {
  const std::string path = ::testing::TempDir() + "soak-" + std::to_string(getpid()) + ".csv";
  std::FILE* out = std::fopen(path.c_str(), "w");
  ASSERT_NE(out, nullptr);
  std::fprintf(out, "%s\n", kCsvHeader);
  write_row(out, "filter", Row{1.0, 12345, 31, 12, 7.25});
  write_row(out, "navigator", Row{1.0, 23456, 32, 13, 9.5});
  write_row(out, "filter", Row{2.0, 12349, 31, 12, 7.0});
  std::fclose(out);
  std::map<std::string, std::vector<Row>> rows;
  std::vector<std::string> order;
  std::string error;
  ASSERT_TRUE(read_csv(path, &rows, &order, &error)) << error;
  EXPECT_EQ(order, (std::vector<std::string>{"filter", "navigator"}));
  ASSERT_EQ(rows["filter"].size(), 2u);
  EXPECT_DOUBLE_EQ(rows["filter"][1].rss_kib, 12349);
  EXPECT_EQ(rows["navigator"][0].threads, 13);
  EXPECT_DOUBLE_EQ(rows["filter"][0].cpu_pct, 7.25);
  std::remove(path.c_str());
  EXPECT_FALSE(read_csv(path, &rows, &order, &error));
}

}  // namespace
}  // namespace soak
}  // namespace pasillo
