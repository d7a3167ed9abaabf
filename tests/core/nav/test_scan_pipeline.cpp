// The scan-interval rule (first scan, steps, repeats, steps back, gaps, SCIP
// wraps, ROS stamps) and the pipeline's two stages against its one call.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/nav/scan_pipeline.hpp"
#include "core/scip/timestamp.hpp"
#include "tests/support/scene.hpp"

namespace pasillo {
namespace {

TEST(ScanInterval, FirstScanRepeatStepBackAndGapTakeTheDefaultPeriod) {
  core::ScanInterval interval;
  EXPECT_FALSE(interval.started());
  EXPECT_EQ(interval.next(5000), 0.1f);  // first scan
  EXPECT_EQ(interval.next(5099), static_cast<float>(99) * 0.001f);
  EXPECT_EQ(interval.next(5099), 0.1f);  // repeat
  EXPECT_EQ(interval.next(5000), 0.1f);  // step back: the reference moves back
  EXPECT_EQ(interval.next(5125), static_cast<float>(125) * 0.001f);
  EXPECT_EQ(interval.next(6125), 1.0f);  // exactly max_gap_ms is still an interval
  EXPECT_EQ(interval.next(7126), 0.1f);  // a gap
  EXPECT_EQ(interval.next(7226), static_cast<float>(100) * 0.001f);
  interval.reset();
  EXPECT_EQ(interval.next(7326), 0.1f);
}

TEST(ScanInterval, LookingDoesNotMoveTheReference) {
  core::ScanInterval interval;
  interval.accept(1000);
  EXPECT_EQ(interval.interval_s(1100), static_cast<float>(100) * 0.001f);
  EXPECT_EQ(interval.interval_s(1200), static_cast<float>(200) * 0.001f);
  interval.accept(1200);
  EXPECT_EQ(interval.interval_s(1300), static_cast<float>(100) * 0.001f);
}

TEST(ScanInterval, ConfigIsCheckedAndABadOneFallsBackToTheDefaults) {
  core::ScanIntervalConfig c;
  EXPECT_TRUE(c.validate().is_ok());
  c.default_period_s = 0.0f;
  EXPECT_STREQ(c.validate().field, "interval.default_period_s");
  c = core::ScanIntervalConfig();
  c.max_gap_ms = 0u;
  EXPECT_STREQ(c.validate().field, "interval.max_gap_ms");
  core::ScanInterval interval(c);
  interval.accept(0);
  EXPECT_EQ(interval.interval_s(1000), 1.0f);  // the default max_gap_ms of 1000
  c = core::ScanIntervalConfig();
  c.default_period_s = 0.125f;
  c.max_gap_ms = 2000u;
  core::ScanInterval custom(c);
  EXPECT_EQ(custom.next(0), 0.125f);
  EXPECT_EQ(custom.next(1900), static_cast<float>(1900) * 0.001f);
}

TEST(ScanInterval, ScipStampsAcrossTheWrapGiveTheElapsedTime) {
  core::scip::TimestampUnwrapper unwrap;
  core::ScanInterval interval;
  const uint32_t period = core::scip::kTimestampPeriod;
  EXPECT_EQ(interval.next(static_cast<int64_t>(unwrap.unwrap(period - 60u))), 0.1f);
  EXPECT_EQ(interval.next(static_cast<int64_t>(unwrap.unwrap(40u))),
            static_cast<float>(100) * 0.001f);
  EXPECT_EQ(unwrap.wraps(), 1u);
  // A sensor reset (step back) is no time: the default period, then the new stamps.
  EXPECT_EQ(interval.next(static_cast<int64_t>(unwrap.unwrap(10u))), 0.1f);
  EXPECT_EQ(interval.next(static_cast<int64_t>(unwrap.unwrap(110u))),
            static_cast<float>(100) * 0.001f);
}

TEST(ScanInterval, RosStampsRoundToTheMillisecond) {
  EXPECT_EQ(core::stamp_ms(12, 0u), 12000);
  EXPECT_EQ(core::stamp_ms(12, 499999u), 12000);
  EXPECT_EQ(core::stamp_ms(12, 500000u), 12001);
  EXPECT_EQ(core::stamp_ms(12, 999999999u), 13000);
  EXPECT_EQ(core::stamp_ms(-1, 5u), 0);
  EXPECT_EQ(core::seconds_to_ms(1.0994), 1099);
  EXPECT_EQ(core::seconds_to_ms(1.0996), 1100);
  // A half millisecond rounds as the ROS stamp of the same time does (stamp_ms), though
  // 260.1595 * 1000 is 260159.49999999997 in double (found by nav replay's test).
  EXPECT_EQ(core::seconds_to_ms(260.1595), core::stamp_ms(260, 159500000u));
  EXPECT_EQ(core::seconds_to_ms(260.1595), 260160);
  EXPECT_EQ(core::seconds_to_ms(0.9999996), 1000);
  EXPECT_EQ(core::seconds_to_ms(-1.0), 0);
  EXPECT_EQ(core::seconds_to_ms(std::nan("")), 0);
}

// A corridor with a box: filter + navigate in two stages equals step().
TEST(ScanPipeline, StagesEqualOneStepAndRejectedScansKeepTheInterval) {
  const test::Scene scene = test::corridor(2.0);
  const test::GeometryScan geometry = test::cast_scan(scene, test::LaserGeometry(), 0.0, 0.3, 0.2);
  core::PipelineConfig config;
  config.navigator.safety_radius_m = 2.5f;
  auto nd_a = std::make_unique<core::NdWorkspace>();
  auto nd_b = std::make_unique<core::NdWorkspace>();
  core::ScanPipeline whole(config, *nd_a);
  core::ScanPipeline staged(config, *nd_b);
  core::NavResult a{};
  core::NavResult b{};
  std::vector<float> fa(core::kMaxScanReadings), fb(core::kMaxScanReadings);
  const core::ScanView raw = geometry.view();
  for (int k = 0; k < 20; ++k) {
    const int64_t stamp = 1000 + 99 * k;
    ASSERT_EQ(whole.step(raw, stamp, fa.data(), fa.size(), &a), core::Status::kOk);
    ASSERT_EQ(staged.filter(raw, fb.data(), fb.size()), core::Status::kOk);
    core::ScanView filtered = raw;
    filtered.range_m = fb.data();
    ASSERT_EQ(staged.navigate(filtered, stamp, &b), core::Status::kOk);
    ASSERT_EQ(a.yaw_rad, b.yaw_rad) << k;
    ASSERT_EQ(whole.last_dt_s(), k == 0 ? 0.1f : static_cast<float>(99) * 0.001f);
  }
  // A rejected scan does not move the interval's reference.
  core::ScanView bad = raw;
  bad.range_m = nullptr;
  EXPECT_EQ(whole.navigate(bad, 3000, &a), core::Status::kInvalidArgument);
  ASSERT_EQ(whole.step(raw, 1000 + 99 * 20, fa.data(), fa.size(), &a), core::Status::kOk);
  EXPECT_EQ(whole.last_dt_s(), static_cast<float>(99) * 0.001f);
}

TEST(ScanPipeline, PotentialMethodSteersWithoutThePotentialWorkspace) {
  const test::Scene scene = test::corridor(2.0);
  const test::GeometryScan geometry = test::cast_scan(scene, test::LaserGeometry(), 0.0, 0.5, 0.3);
  core::PipelineConfig config;
  config.navigator.method = core::Method::kPotential;
  config.navigator.safety_radius_m = 2.5f;
  auto nd = std::make_unique<core::NdWorkspace>();
  core::ScanPipeline pipeline(config, *nd);
  core::NavResult out{};
  std::vector<float> f(core::kMaxScanReadings);
  ASSERT_EQ(pipeline.step(geometry.view(), 0, f.data(), f.size(), &out), core::Status::kOk);
  EXPECT_TRUE(out.potential.valid);
  EXPECT_TRUE(std::isfinite(out.yaw_rad));
  EXPECT_FALSE(pipeline.navigator().potential_field().built());
  EXPECT_EQ(pipeline.navigator().potential_field().build(geometry.view(), 0.0f),
            core::Status::kNoWorkspace);
}

}  // namespace
}  // namespace pasillo
