// Unit tests of the IDL <-> core conversions: LaserScan <-> ScanView round trips
// keep REP-117 values bit for bit (also through CDR), rejected shapes, the
// ROS 2 type name, and NavResult -> YawCommand / NavTelemetry.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "components/common/dds/conversions.hpp"
#include "core/nav/scan_interval.hpp"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/support/scene.hpp"

namespace pasillo {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
const float kNan = std::numeric_limits<float>::quiet_NaN();

uint32_t bits(float x) {
  uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

std::vector<float> sample_ranges() {
  std::vector<float> r(test::kUrgCount);
  for (size_t i = 0; i < r.size(); ++i) r[i] = 1.0f + 0.001f * static_cast<float>(i);
  r[3] = kInf;
  r[4] = kInf;
  r[10] = kNan;
  r[11] = -kInf;
  r[12] = 0.0f;
  r[681] = kNan;
  return r;
}

sensor_msgs::msg::LaserScan sample_scan() {
  sensor_msgs::msg::LaserScan msg;
  msg.header().frame_id("laser");
  msg.header().stamp().sec(1700000000);
  msg.header().stamp().nanosec(123456789u);
  msg.ranges(sample_ranges());
  msg.angle_min(static_cast<float>(test::kUrgAngleMin));
  msg.angle_increment(static_cast<float>(test::kUrgIncrement));
  msg.angle_max(msg.angle_min() + 681.0f * msg.angle_increment());
  msg.range_min(0.02f);
  msg.range_max(5.6f);
  msg.time_increment(0.0001f);
  msg.scan_time(0.1f);
  return msg;
}

void expect_same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(bits(a[i]), bits(b[i])) << "reading " << i;
}

TEST(Conversions, LaserScanToViewKeepsEverything) {
  const sensor_msgs::msg::LaserScan msg = sample_scan();
  core::ScanView view{};
  ASSERT_EQ(dds::to_scan_view(msg, &view), dds::ScanCheck::kOk);
  EXPECT_EQ(view.range_m, msg.ranges().data());
  EXPECT_EQ(view.count, 682u);
  EXPECT_EQ(view.angle_min_rad, msg.angle_min());
  EXPECT_EQ(view.angle_increment_rad, msg.angle_increment());
  EXPECT_EQ(view.range_min_m, 0.02f);
  EXPECT_EQ(view.range_max_m, 5.6f);
  EXPECT_EQ(core::classify_range(view.range_m[3]), core::ReadingKind::kNoReturn);
  EXPECT_EQ(core::classify_range(view.range_m[10]), core::ReadingKind::kError);
}

TEST(Conversions, RoundTripPreservesRep117Values) {
  const sensor_msgs::msg::LaserScan msg = sample_scan();
  core::ScanView view{};
  ASSERT_EQ(dds::to_scan_view(msg, &view), dds::ScanCheck::kOk);
  sensor_msgs::msg::LaserScan back;
  back.header(msg.header());
  dds::to_laser_scan(view, &back);
  expect_same_bits(back.ranges(), msg.ranges());
  EXPECT_TRUE(std::isnan(back.ranges()[10]));
  EXPECT_EQ(back.ranges()[3], kInf);
  EXPECT_EQ(back.ranges()[11], -kInf);
  EXPECT_EQ(back.angle_min(), msg.angle_min());
  EXPECT_EQ(back.angle_increment(), msg.angle_increment());
  EXPECT_NEAR(back.angle_max(), msg.angle_max(), 1e-6);
  EXPECT_EQ(back.range_min(), msg.range_min());
  EXPECT_EQ(back.range_max(), msg.range_max());
}

TEST(Conversions, ViewToLaserScanToView) {
  std::vector<float> ranges = sample_ranges();
  const core::ScanView view = test::urg_view(ranges);
  sensor_msgs::msg::LaserScan msg;
  dds::to_laser_scan(view, &msg);
  core::ScanView again{};
  ASSERT_EQ(dds::to_scan_view(msg, &again), dds::ScanCheck::kOk);
  EXPECT_EQ(again.count, view.count);
  EXPECT_EQ(again.angle_min_rad, view.angle_min_rad);
  EXPECT_EQ(again.angle_increment_rad, view.angle_increment_rad);
  for (size_t i = 0; i < view.count; ++i) EXPECT_EQ(bits(again.range_m[i]), bits(ranges[i]));
}

TEST(Conversions, CdrRoundTripPreservesRep117Values) {
  sensor_msgs::msg::LaserScan msg = sample_scan();
  msg.intensities({1.0f, 2.0f});
  sensor_msgs::msg::LaserScanPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      static_cast<uint32_t>(type.getSerializedSizeProvider(&msg)()));
  ASSERT_TRUE(type.serialize(&msg, &payload));
  sensor_msgs::msg::LaserScan back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  expect_same_bits(back.ranges(), msg.ranges());
  EXPECT_EQ(back.header().frame_id(), "laser");
  EXPECT_EQ(back.header().stamp().nanosec(), 123456789u);
  EXPECT_EQ(back.intensities(), msg.intensities());
}

TEST(Conversions, RosTypeNames) {
  EXPECT_STREQ(sensor_msgs::msg::LaserScanPubSubType().getName(),
               "sensor_msgs::msg::dds_::LaserScan_");
  EXPECT_STREQ(pasillo::msg::YawCommandPubSubType().getName(), "pasillo::msg::dds_::YawCommand_");
  EXPECT_STREQ(pasillo::msg::NavTelemetryPubSubType().getName(),
               "pasillo::msg::dds_::NavTelemetry_");
}

TEST(Conversions, RejectsBadShapes) {
  core::ScanView view{};
  sensor_msgs::msg::LaserScan empty = sample_scan();
  empty.ranges().clear();
  EXPECT_EQ(dds::to_scan_view(empty, &view), dds::ScanCheck::kEmpty);

  sensor_msgs::msg::LaserScan big = sample_scan();
  big.ranges().assign(core::kMaxScanReadings + 1, 1.0f);
  EXPECT_EQ(dds::to_scan_view(big, &view), dds::ScanCheck::kTooLong);

  sensor_msgs::msg::LaserScan zero_inc = sample_scan();
  zero_inc.angle_increment(0.0f);
  EXPECT_EQ(dds::to_scan_view(zero_inc, &view), dds::ScanCheck::kBadAngles);

  sensor_msgs::msg::LaserScan nan_min = sample_scan();
  nan_min.angle_min(kNan);
  EXPECT_EQ(dds::to_scan_view(nan_min, &view), dds::ScanCheck::kBadAngles);

  sensor_msgs::msg::LaserScan wrong_max = sample_scan();
  wrong_max.angle_max(wrong_max.angle_max() + 0.1f);
  EXPECT_EQ(dds::to_scan_view(wrong_max, &view), dds::ScanCheck::kBadAngles);

  sensor_msgs::msg::LaserScan limits = sample_scan();
  limits.range_max(0.01f);
  EXPECT_EQ(dds::to_scan_view(limits, &view), dds::ScanCheck::kBadLimits);
  limits.range_max(kNan);
  EXPECT_EQ(dds::to_scan_view(limits, &view), dds::ScanCheck::kBadLimits);

  EXPECT_STREQ(dds::scan_check_name(dds::ScanCheck::kTooLong), "too_long");
}

TEST(Conversions, StampInWholeMillisecondsIsTheCoresRule) {
  builtin_interfaces::msg::Time t;
  t.sec(12);
  t.nanosec(345600000u);
  EXPECT_EQ(dds::to_stamp_ms(t), pasillo::core::stamp_ms(12, 345600000u));
  EXPECT_EQ(dds::to_stamp_ms(t), 12346);  // rounded to the millisecond
  t.nanosec(345400000u);
  EXPECT_EQ(dds::to_stamp_ms(t), 12345);
}

TEST(Conversions, TimeFromClock) {
  const auto t =
      std::chrono::system_clock::time_point(std::chrono::nanoseconds(1700000000123456789LL));
  const builtin_interfaces::msg::Time stamp = dds::to_time(t);
  EXPECT_EQ(stamp.sec(), 1700000000);
  EXPECT_EQ(stamp.nanosec(), 123456789u);
}

TEST(Conversions, TimeFromAndToSeconds) {
  const builtin_interfaces::msg::Time t = dds::time_from_seconds(1700000000.25);
  EXPECT_EQ(t.sec(), 1700000000);
  EXPECT_EQ(t.nanosec(), 250000000u);
  EXPECT_DOUBLE_EQ(dds::to_seconds(t), 1700000000.25);
  // A fraction that rounds up to a whole second carries into sec (nanosec < 1e9).
  const builtin_interfaces::msg::Time up = dds::time_from_seconds(41.9999999999);
  EXPECT_EQ(up.sec(), 42);
  EXPECT_EQ(up.nanosec(), 0u);
  // Before the epoch: sec floors, nanosec stays positive.
  const builtin_interfaces::msg::Time before = dds::time_from_seconds(-1.5);
  EXPECT_EQ(before.sec(), -2);
  EXPECT_EQ(before.nanosec(), 500000000u);
  EXPECT_DOUBLE_EQ(dds::to_seconds(before), -1.5);
  // A clock time and its seconds agree to the nanosecond's rounding.
  const builtin_interfaces::msg::Time now = dds::now_time();
  const builtin_interfaces::msg::Time back = dds::time_from_seconds(dds::to_seconds(now));
  EXPECT_EQ(back.sec(), now.sec());
  EXPECT_NEAR(static_cast<double>(back.nanosec()), static_cast<double>(now.nanosec()), 1000.0);
}

TEST(Conversions, NavResultToYawCommandAndTelemetry) {
  // A 2 m corridor with a box ahead: ND finds gaps.
  test::Scene scene = test::corridor(2.0);
  scene.box(0.6, -0.2, 0.9, 0.2);
  const std::vector<float> ranges = scene.scan();
  const core::ScanView view = test::urg_view(ranges);
  core::NavigatorConfig config;
  static core::NavigatorWorkspace workspace;
  core::Navigator navigator(config, workspace);
  core::NavResult result{};
  ASSERT_EQ(navigator.step(view, 0.1f, &result), core::Status::kOk);
  ASSERT_EQ(result.method, core::Method::kNd);

  builtin_interfaces::msg::Time stamp;
  stamp.sec(5);
  const pasillo::msg::YawCommand cmd = dds::to_yaw_command(result, config, stamp, "nav_a", 42u);
  EXPECT_EQ(cmd.yaw_rad(), result.yaw_rad);
  EXPECT_EQ(cmd.yaw_rate_limit_rad_s(), config.yaw.max_rate_rad_s);
  EXPECT_EQ(cmd.method(), pasillo::msg::YawCommand_Constants::METHOD_ND);
  EXPECT_EQ(cmd.situation(), static_cast<uint8_t>(result.situation));
  EXPECT_EQ(cmd.source(), "nav_a");
  EXPECT_EQ(cmd.sequence_number(), 42u);
  EXPECT_EQ(cmd.stamp().sec(), 5);

  const pasillo::msg::NavTelemetry tel = dds::to_nav_telemetry(result, stamp, "nav_a", 7u, 123u);
  EXPECT_EQ(tel.gaps().size(), result.nd.gap_count);
  EXPECT_GT(tel.gaps().size(), 0u);
  EXPECT_EQ(tel.chosen_gap(), result.nd.chosen);
  if (result.nd.chosen >= 0) {
    EXPECT_EQ(tel.chosen_point().x_m(), result.nd.chosen_point_m.x);
    const core::NdGap& g = result.nd.gaps[result.nd.chosen];
    EXPECT_EQ(tel.gaps()[static_cast<size_t>(result.nd.chosen)].width_m(), g.width_m);
  }
  EXPECT_EQ(tel.axis_valid(), result.axis.valid);
  EXPECT_EQ(tel.axis_angle_rad(), result.axis.angle_rad);
  EXPECT_EQ(tel.yaw_rad(), result.yaw_rad);
  EXPECT_EQ(tel.compute_us(), 123u);
  EXPECT_EQ(tel.grid().rows(), 0u);
  EXPECT_TRUE(tel.grid().values().empty());

  core::PotentialGridSpec spec;
  spec.rows = 2;
  spec.cols = 3;
  const float values[6] = {1, 2, 3, 4, 5, 6};
  const pasillo::msg::NavTelemetry with_grid =
      dds::to_nav_telemetry(result, stamp, "nav_a", 8u, 1u, &spec, values);
  EXPECT_EQ(with_grid.grid().rows(), 2u);
  EXPECT_EQ(with_grid.grid().cols(), 3u);
  EXPECT_EQ(with_grid.grid().values(), std::vector<float>(values, values + 6));
}

// The quaternion of roll, pitch, yaw rotates a vector as Rz(yaw) Ry(pitch) Rx(roll) does
// (tf2's setRPY); it has unit norm, and the transform carries frames and translation.
TEST(Conversions, MountAsTransformStamped) {
  const dds::RollPitchYaw rpy{0.3, -0.2, 0.5};
  const geometry_msgs::msg::Quaternion q = dds::to_quaternion(rpy);
  EXPECT_NEAR(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w(), 1.0, 1e-12);
  const double v[3] = {1.0, 2.0, 3.0};
  // q v q*, expanded: v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z).
  const double u[3] = {q.x(), q.y(), q.z()};
  auto cross = [](const double* a, const double* b, double* out) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
  };
  double uv[3], uuv[3];
  cross(u, v, uv);
  cross(u, uv, uuv);
  double by_q[3];
  for (int i = 0; i < 3; ++i) by_q[i] = v[i] + 2.0 * q.w() * uv[i] + 2.0 * uuv[i];
  // Rx(roll), then Ry(pitch), then Rz(yaw).
  const double cr = std::cos(rpy.roll_rad), sr = std::sin(rpy.roll_rad);
  const double cp = std::cos(rpy.pitch_rad), sp = std::sin(rpy.pitch_rad);
  const double cy = std::cos(rpy.yaw_rad), sy = std::sin(rpy.yaw_rad);
  const double a[3] = {v[0], cr * v[1] - sr * v[2], sr * v[1] + cr * v[2]};
  const double b[3] = {cp * a[0] + sp * a[2], a[1], -sp * a[0] + cp * a[2]};
  const double c[3] = {cy * b[0] - sy * b[1], sy * b[0] + cy * b[1], b[2]};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(by_q[i], c[i], 1e-12) << i;
  // Yaw only: (0, 0, sin(yaw/2), cos(yaw/2)).
  const geometry_msgs::msg::Quaternion yaw = dds::to_quaternion({0.0, 0.0, 0.5});
  EXPECT_DOUBLE_EQ(yaw.z(), std::sin(0.25));
  EXPECT_DOUBLE_EQ(yaw.w(), std::cos(0.25));
  EXPECT_EQ(yaw.x(), 0.0);
  EXPECT_EQ(yaw.y(), 0.0);

  const geometry_msgs::msg::TransformStamped t = dds::to_transform_stamped(
      "base_link", "laser", {0.1, -0.2, 0.3}, rpy, dds::time_from_seconds(12.5));
  EXPECT_EQ(t.header().frame_id(), "base_link");
  EXPECT_EQ(t.child_frame_id(), "laser");
  EXPECT_EQ(t.header().stamp().sec(), 12);
  EXPECT_EQ(t.header().stamp().nanosec(), 500000000u);
  EXPECT_EQ(t.transform().translation().x(), 0.1);
  EXPECT_EQ(t.transform().translation().y(), -0.2);
  EXPECT_EQ(t.transform().translation().z(), 0.3);
  EXPECT_EQ(t.transform().rotation().w(), q.w());
}

}  // namespace
}  // namespace pasillo
