// URG-04LX model: angles from PP, millimetre quantisation, encoding range,
// error codes, seeded noise statistics and fault rates.
#include <gtest/gtest.h>

#include <cmath>

#include "core/scip/angle_model.hpp"
#include "sim/urg_sensor.hpp"

namespace pasillo {
namespace sim {
namespace {

constexpr size_t kFront = 384 - 44;  // reading index of AFRT

UrgSensorConfig ideal() {
  UrgSensorConfig c;
  c.sigma_near_m = 0.0;
  c.sigma_relative = 0.0;
  return c;
}

World wall_ahead(double d) {
  World w;
  w.add_segment({{d, -50}, {d, 50}});
  return w;
}

TEST(UrgSensor, GeometryFollowsPp) {
  UrgSensor s(ideal(), 1);
  ASSERT_EQ(s.count(), 682u);
  const double step = 2.0 * M_PI / 1024.0;
  EXPECT_NEAR(s.angle(0), (44.0 - 384.0) * step, 1e-6);
  EXPECT_NEAR(s.angle(681), (725.0 - 384.0) * step, 1e-6);
  EXPECT_NEAR(s.angle(kFront), 0.0, 1e-6);
  UrgScan scan;
  s.scan(wall_ahead(2.0), Pose{}, &scan);
  EXPECT_FLOAT_EQ(scan.range_max_m, 4.095f);
  EXPECT_FLOAT_EQ(scan.range_min_m, 0.02f);
  EXPECT_NEAR(scan.view().angle_at(kFront), 0.0f, 1e-6f);
}

TEST(UrgSensor, QuantisesToMillimetresAndLimitsTheEncoding) {
  UrgSensor s(ideal(), 1);
  UrgScan scan;
  s.scan(wall_ahead(1.2344), Pose{}, &scan);
  EXPECT_EQ(scan.raw_mm[kFront], 1234u);
  EXPECT_FLOAT_EQ(scan.range_m[kFront], 1.234f);
  // A wall at 2 m seen at angle a is 2/cos(a) away: beyond 4.095 m there is no return.
  s.scan(wall_ahead(2.0), Pose{}, &scan);
  for (size_t i = 0; i < s.count(); ++i) {
    const double d = 2.0 / std::cos(s.angle(i));
    if (std::cos(s.angle(i)) <= 0.0 || d > 4.0955) {
      EXPECT_EQ(scan.raw_mm[i], 0u) << i;
      EXPECT_TRUE(std::isinf(scan.range_m[i])) << i;
    } else if (d < 4.0945) {
      EXPECT_EQ(scan.raw_mm[i], static_cast<uint32_t>(std::lround(d * 1000.0))) << i;
    }
  }
  EXPECT_EQ(s.encode(4.095), 4095u);
  EXPECT_EQ(s.encode(4.0956), 0u);
  EXPECT_EQ(s.encode(0.01), 1u);  // nearer than DMIN: an error code
  EXPECT_EQ(s.encode(std::numeric_limits<double>::infinity()), 0u);
}

// Sample mean and standard deviation of the front reading over many scans.
void front_stats(double d, uint64_t seed, double* mean, double* sd) {
  UrgSensor s(UrgSensorConfig{}, seed);
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double v = s.encode(d) * 0.001;
    sum += v;
    sum2 += v * v;
  }
  *mean = sum / n;
  *sd = std::sqrt(sum2 / n - *mean * *mean);
}

TEST(UrgSensor, NoiseMatchesTheDataSheetTolerance) {
  double mean = 0, sd = 0;
  front_stats(0.8, 7, &mean, &sd);  // +/-10 mm as 2 sigma: sigma 5 mm
  EXPECT_NEAR(mean, 0.8, 0.0005);
  EXPECT_NEAR(sd, 0.005, 0.0006);
  front_stats(3.0, 8, &mean, &sd);  // +/-1 % as 2 sigma: sigma 15 mm
  EXPECT_NEAR(mean, 3.0, 0.0015);
  EXPECT_NEAR(sd, 0.015, 0.0015);
}

TEST(UrgSensor, ErrorCodesAndSpuriousReadingsAtTheirRates) {
  UrgSensorConfig c = ideal();
  c.error_rate = 0.05;
  c.spurious_rate = 0.1;
  UrgSensor s(c, 3);
  size_t errors = 0, spurious = 0, total = 0;
  UrgScan scan;
  for (int k = 0; k < 60; ++k) {
    s.scan(wall_ahead(1.0), Pose{}, &scan);
    for (size_t i = 300; i < 380; ++i) {  // readings that see the wall within 1.05 m
      ++total;
      const double truth = 1.0 / std::cos(s.angle(i));
      if (scan.raw_mm[i] >= 1 && scan.raw_mm[i] < 20) {
        ++errors;
        EXPECT_TRUE(std::isnan(scan.range_m[i]));
      } else if (scan.range_m[i] < truth - 0.002) {
        ++spurious;
      }
    }
  }
  const double n = static_cast<double>(total);
  EXPECT_NEAR(static_cast<double>(errors) / n, 0.05, 0.012);
  // Spurious values are uniform in [20 mm, truth): nearly all fall below truth - 2 mm.
  EXPECT_NEAR(static_cast<double>(spurious) / n, 0.95 * 0.1, 0.02);
}

TEST(UrgSensor, SameSeedSameScan) {
  UrgSensorConfig c;
  c.error_rate = 0.01;
  c.spurious_rate = 0.01;
  UrgSensor a(c, 42), b(c, 42), other(c, 43);
  UrgScan sa, sb, so;
  const World w = wall_ahead(1.5);
  a.scan(w, Pose{0.1, 0.2, 0.3}, &sa);
  b.scan(w, Pose{0.1, 0.2, 0.3}, &sb);
  other.scan(w, Pose{0.1, 0.2, 0.3}, &so);
  EXPECT_EQ(sa.raw_mm, sb.raw_mm);
  EXPECT_NE(sa.raw_mm, so.raw_mm);
}

TEST(UrgSensor, RejectsBadConfig) {
  UrgSensorConfig c;
  c.end_step = 800;
  EXPECT_THROW(UrgSensor(c, 1), std::invalid_argument);
  c = UrgSensorConfig{};
  c.error_rate = 1.5;
  EXPECT_THROW(UrgSensor(c, 1), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace pasillo
