// FrequencyStatus and LatencyWindow: rates over the sliding window against the
// expected range (OK inside, WARN outside the tolerance, ERROR when silent), and
// nearest-rank percentiles; time injected, no sleeps.
#include <gtest/gtest.h>

#include <string>

#include "components/common/diagnostics/counter_window.hpp"
#include "components/common/diagnostics/frequency_status.hpp"
#include "components/common/diagnostics/latency_window.hpp"

namespace pasillo {
namespace diagnostics {
namespace {

std::string value_of(const diagnostic_msgs::msg::DiagnosticStatus& s, const std::string& key) {
  for (const auto& kv : s.values()) {
    if (kv.key() == key) return kv.value();
  }
  return "";
}

// Runs `seconds` of events at `hz`, checking at 10 Hz from t0; returns the last status.
diagnostic_msgs::msg::DiagnosticStatus drive(FrequencyStatus* f, double t0, double seconds,
                                             double hz, double* t_end) {
  diagnostic_msgs::msg::DiagnosticStatus s;
  double next_event = t0;
  for (int i = 1; i <= static_cast<int>(seconds * 10.0 + 0.5); ++i) {
    const double t = t0 + i * 0.1;
    while (hz > 0.0 && next_event <= t) {
      f->tick();
      next_event += 1.0 / hz;
    }
    StatusBuilder b(&s);
    f->run(t, &b);
  }
  *t_end = t0 + seconds;
  return s;
}

FrequencyExpectation laser_like() {
  FrequencyExpectation e;
  e.min_hz = 8.0;
  e.max_hz = 10.0;
  e.tolerance = 0.1;
  e.window_s = 5.0;
  return e;
}

TEST(FrequencyStatus, InsideTheRangeIsOk) {
  FrequencyStatus f(laser_like());
  double t = 0;
  const auto s = drive(&f, 0.0, 10.0, 9.0, &t);
  EXPECT_EQ(s.level(), static_cast<uint8_t>(Level::kOk)) << s.message();
  EXPECT_NEAR(f.rate_hz(), 9.0, 0.3);
  EXPECT_FALSE(value_of(s, "rate_hz").empty());
}

TEST(FrequencyStatus, WithinTheToleranceIsOkBeyondItWarns) {
  FrequencyStatus ok(laser_like());
  double t = 0;
  EXPECT_EQ(drive(&ok, 0.0, 10.0, 7.5, &t).level(), static_cast<uint8_t>(Level::kOk));
  FrequencyStatus slow(laser_like());
  const auto s = drive(&slow, 0.0, 10.0, 5.0, &t);
  EXPECT_EQ(s.level(), static_cast<uint8_t>(Level::kWarn)) << s.message();
  EXPECT_NE(s.message().find("too low"), std::string::npos);
  FrequencyStatus fast(laser_like());
  EXPECT_EQ(drive(&fast, 0.0, 10.0, 12.0, &t).level(), static_cast<uint8_t>(Level::kWarn));
}

TEST(FrequencyStatus, NoEventForTheWindowIsAnErrorAndRecovers) {
  FrequencyStatus f(laser_like());
  double t = 0;
  drive(&f, 0.0, 10.0, 9.0, &t);
  const auto silent = drive(&f, t, 6.0, 0.0, &t);
  EXPECT_EQ(silent.level(), static_cast<uint8_t>(Level::kError)) << silent.message();
  const auto back = drive(&f, t, 10.0, 9.0, &t);
  EXPECT_EQ(back.level(), static_cast<uint8_t>(Level::kOk)) << back.message();
}

TEST(FrequencyStatus, AShortHistoryIsNotJudged) {
  FrequencyStatus f(laser_like());
  double t = 0;
  EXPECT_EQ(drive(&f, 0.0, 1.0, 2.0, &t).level(), static_cast<uint8_t>(Level::kOk));
}

TEST(LatencyWindow, NearestRankPercentilesOfTheLatestSamples) {
  LatencyWindow w;
  EXPECT_EQ(w.percentiles().samples, 0u);
  for (uint32_t i = 1; i <= 100; ++i) w.record(i);
  LatencyPercentiles p = w.percentiles();
  EXPECT_EQ(p.samples, 100u);
  EXPECT_EQ(p.p50_us, 50u);
  EXPECT_EQ(p.p99_us, 99u);
  EXPECT_EQ(p.max_us, 100u);
  // The ring keeps the latest kCapacity samples only.
  for (std::size_t i = 0; i < LatencyWindow::kCapacity; ++i) w.record(7);
  p = w.percentiles();
  EXPECT_EQ(p.samples, LatencyWindow::kCapacity);
  EXPECT_EQ(p.p99_us, 7u);
  EXPECT_EQ(p.max_us, 7u);
}

TEST(CounterWindow, ALongWindowSpansItsLengthAtTenChecksASecond) {
  CounterWindow w(60.0);
  uint64_t growth = 0;
  for (int i = 0; i <= 1200; ++i) growth = w.update(i * 0.1, static_cast<uint64_t>(i));
  EXPECT_NEAR(w.span_s(), 60.0, 0.6);
  EXPECT_NEAR(static_cast<double>(growth), 600.0, 6.0);
}

TEST(FrequencyStatus, ALongWindowSpansItsLength) {
  FrequencyExpectation e = laser_like();
  e.window_s = 60.0;
  FrequencyStatus f(e);
  double t = 0;
  const auto s = drive(&f, 0.0, 120.0, 9.0, &t);
  EXPECT_EQ(s.level(), static_cast<uint8_t>(Level::kOk)) << s.message();
  EXPECT_NEAR(std::stod(value_of(s, "window_s")), 60.0, 0.6);
}

TEST(CounterWindow, GrowthOverTheWindowOnly) {
  CounterWindow w(5.0);
  EXPECT_EQ(w.update(0.0, 10), 0u);
  EXPECT_EQ(w.update(1.0, 12), 2u);
  EXPECT_EQ(w.update(4.0, 13), 3u);
  // At 7 s the value of 0 s has left; the one of 1 s starts the window.
  EXPECT_EQ(w.update(7.0, 13), 1u);
  EXPECT_EQ(w.update(12.0, 13), 0u);
  EXPECT_EQ(w.update(13.0, 2), 0u);  // a counter that restarted
  EXPECT_EQ(w.update(14.0, 5), 3u);
}

}  // namespace
}  // namespace diagnostics
}  // namespace pasillo
