// IDL <-> core conversions (see conversions.hpp).
#include "components/common/dds/conversions.hpp"

#include <cmath>

#include "core/nav/scan_interval.hpp"

namespace pasillo {
namespace dds {

namespace msgc = pasillo::msg::YawCommand_Constants;

static_assert(msgc::METHOD_AXIS == static_cast<uint8_t>(core::Method::kAxis), "method ids");
static_assert(msgc::METHOD_POTENTIAL == static_cast<uint8_t>(core::Method::kPotential),
              "method ids");
static_assert(msgc::METHOD_ND == static_cast<uint8_t>(core::Method::kNd), "method ids");
static_assert(msgc::SITUATION_FREE == static_cast<uint8_t>(core::Situation::kFree), "ids");
static_assert(msgc::SITUATION_AVOIDING == static_cast<uint8_t>(core::Situation::kAvoiding),
              "situation ids");
static_assert(msgc::SITUATION_GAP == static_cast<uint8_t>(core::Situation::kGap), "ids");
static_assert(msgc::SITUATION_BLOCKED == static_cast<uint8_t>(core::Situation::kBlocked), "ids");
static_assert(msgc::SITUATION_LOCAL_MINIMUM == static_cast<uint8_t>(core::Situation::kLocalMinimum),
              "situation ids");
static_assert(msgc::SITUATION_NO_VALID_DATA == static_cast<uint8_t>(core::Situation::kNoValidData),
              "situation ids");

const char* scan_check_name(ScanCheck check) {
  switch (check) {
    case ScanCheck::kOk: return "ok";
    case ScanCheck::kEmpty: return "empty";
    case ScanCheck::kTooLong: return "too_long";
    case ScanCheck::kBadAngles: return "bad_angles";
    case ScanCheck::kBadLimits: return "bad_limits";
  }
  return "unknown";
}

ScanCheck to_scan_view(const sensor_msgs::msg::LaserScan& msg, core::ScanView* view) {
  const std::vector<float>& ranges = msg.ranges();
  if (ranges.empty()) return ScanCheck::kEmpty;
  if (ranges.size() > core::kMaxScanReadings) return ScanCheck::kTooLong;
  const float inc = msg.angle_increment();
  if (!std::isfinite(msg.angle_min()) || !std::isfinite(inc) || inc == 0.0f ||
      !std::isfinite(msg.angle_max())) {
    return ScanCheck::kBadAngles;
  }
  const double expected_max =
      static_cast<double>(msg.angle_min()) + static_cast<double>(ranges.size() - 1) * inc;
  if (std::fabs(expected_max - static_cast<double>(msg.angle_max())) >
      0.5 * std::fabs(static_cast<double>(inc))) {
    return ScanCheck::kBadAngles;
  }
  if (std::isnan(msg.range_min()) || std::isnan(msg.range_max()) || msg.range_min() < 0.0f ||
      msg.range_max() < msg.range_min()) {
    return ScanCheck::kBadLimits;
  }
  view->range_m = ranges.data();
  view->count = ranges.size();
  view->angle_min_rad = msg.angle_min();
  view->angle_increment_rad = inc;
  view->range_min_m = msg.range_min();
  view->range_max_m = msg.range_max();
  return ScanCheck::kOk;
}

void to_laser_scan(const core::ScanView& view, sensor_msgs::msg::LaserScan* msg) {
  msg->angle_min(view.angle_min_rad);
  msg->angle_max(view.angle_max_rad());
  msg->angle_increment(view.angle_increment_rad);
  msg->range_min(view.range_min_m);
  msg->range_max(view.range_max_m);
  msg->ranges().assign(view.range_m, view.range_m + view.count);
}

builtin_interfaces::msg::Time to_time(std::chrono::system_clock::time_point t) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch());
  const int64_t total = ns.count();
  int64_t sec = total / 1000000000;
  int64_t nsec = total % 1000000000;
  if (nsec < 0) {
    nsec += 1000000000;
    sec -= 1;
  }
  builtin_interfaces::msg::Time time;
  time.sec(static_cast<int32_t>(sec));
  time.nanosec(static_cast<uint32_t>(nsec));
  return time;
}

builtin_interfaces::msg::Time now_time() {
  return to_time(std::chrono::system_clock::now());
}

geometry_msgs::msg::Quaternion to_quaternion(const RollPitchYaw& rpy) {
  const double cr = std::cos(rpy.roll_rad / 2.0), sr = std::sin(rpy.roll_rad / 2.0);
  const double cp = std::cos(rpy.pitch_rad / 2.0), sp = std::sin(rpy.pitch_rad / 2.0);
  const double cy = std::cos(rpy.yaw_rad / 2.0), sy = std::sin(rpy.yaw_rad / 2.0);
  geometry_msgs::msg::Quaternion q;
  q.x(sr * cp * cy - cr * sp * sy);
  q.y(cr * sp * cy + sr * cp * sy);
  q.z(cr * cp * sy - sr * sp * cy);
  q.w(cr * cp * cy + sr * sp * sy);
  return q;
}

geometry_msgs::msg::TransformStamped to_transform_stamped(
    const std::string& parent, const std::string& child, const Translation& translation,
    const RollPitchYaw& rotation, const builtin_interfaces::msg::Time& stamp) {
  geometry_msgs::msg::TransformStamped t;
  t.header().stamp(stamp);
  t.header().frame_id(parent);
  t.child_frame_id(child);
  t.transform().translation().x(translation.x_m);
  t.transform().translation().y(translation.y_m);
  t.transform().translation().z(translation.z_m);
  t.transform().rotation(to_quaternion(rotation));
  return t;
}

builtin_interfaces::msg::Time time_from_seconds(double seconds) {
  double whole = std::floor(seconds);
  long nsec = std::lround((seconds - whole) * 1e9);
  if (nsec >= 1000000000L) {  // rounded up to the next second
    nsec -= 1000000000L;
    whole += 1.0;
  }
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<int32_t>(whole));
  t.nanosec(static_cast<uint32_t>(nsec));
  return t;
}

double to_seconds(const builtin_interfaces::msg::Time& t) {
  return static_cast<double>(t.sec()) + 1e-9 * static_cast<double>(t.nanosec());
}

int64_t to_stamp_ms(const builtin_interfaces::msg::Time& t) {
  return core::stamp_ms(t.sec(), t.nanosec());
}

pasillo::msg::YawCommand to_yaw_command(const core::NavResult& result,
                                        const core::NavigatorConfig& config,
                                        const builtin_interfaces::msg::Time& stamp,
                                        const std::string& source, uint32_t sequence_number) {
  pasillo::msg::YawCommand cmd;
  to_yaw_command(result, config, stamp, source, sequence_number, &cmd);
  return cmd;
}

void to_yaw_command(const core::NavResult& result, const core::NavigatorConfig& config,
                    const builtin_interfaces::msg::Time& stamp, const std::string& source,
                    uint32_t sequence_number, pasillo::msg::YawCommand* cmd) {
  cmd->stamp(stamp);
  cmd->yaw_rad(result.yaw_rad);
  cmd->yaw_rate_limit_rad_s(config.yaw.max_rate_rad_s);
  cmd->method(static_cast<uint8_t>(result.method));
  cmd->situation(static_cast<uint8_t>(result.situation));
  cmd->source() = source;  // assigns into the existing buffer
  cmd->sequence_number(sequence_number);
}

namespace {

void set_point(core::Point2 p, pasillo::msg::Point2* out) {
  out->x_m(p.x);
  out->y_m(p.y);
}

}  // namespace

pasillo::msg::NavTelemetry to_nav_telemetry(const core::NavResult& result,
                                            const builtin_interfaces::msg::Time& stamp,
                                            const std::string& source, uint32_t sequence_number,
                                            uint32_t compute_us,
                                            const core::PotentialGridSpec* grid_spec,
                                            const float* grid_values) {
  pasillo::msg::NavTelemetry t;
  to_nav_telemetry(result, stamp, source, sequence_number, compute_us, grid_spec, grid_values, &t);
  return t;
}

void to_nav_telemetry(const core::NavResult& result, const builtin_interfaces::msg::Time& stamp,
                      const std::string& source, uint32_t sequence_number, uint32_t compute_us,
                      const core::PotentialGridSpec* grid_spec, const float* grid_values,
                      pasillo::msg::NavTelemetry* telemetry) {
  pasillo::msg::NavTelemetry& t = *telemetry;
  t.stamp(stamp);
  t.source() = source;
  t.method(static_cast<uint8_t>(result.method));
  t.situation(static_cast<uint8_t>(result.situation));
  t.axis_valid(result.axis.valid);
  t.axis_angle_rad(result.axis.angle_rad);
  t.axis_confidence(result.axis.confidence);
  t.nearest_m(result.nearest_m);
  t.chosen_gap(-1);
  set_point(core::Point2{0.0f, 0.0f}, &t.chosen_point());
  std::vector<pasillo::msg::NavGap>& gaps = t.gaps();
  if (result.method == core::Method::kNd) {
    const size_t n =
        result.nd.gap_count < core::kNdMaxGaps ? result.nd.gap_count : core::kNdMaxGaps;
    gaps.resize(n);  // within the capacity: no allocation
    for (size_t i = 0; i < n; ++i) {
      const core::NdGap& g = result.nd.gaps[i];
      pasillo::msg::NavGap& gap = gaps[i];
      set_point(g.end_lo_m, &gap.end_lo());
      set_point(g.end_hi_m, &gap.end_hi());
      gap.width_m(g.width_m);
      gap.direction_rad(g.direction_rad);
      gap.candidate(g.candidate);
    }
    if (result.nd.chosen >= 0 && static_cast<size_t>(result.nd.chosen) < n) {
      t.chosen_gap(result.nd.chosen);
      set_point(result.nd.chosen_point_m, &t.chosen_point());
    }
  } else {
    gaps.clear();
    if (result.method == core::Method::kPotential && result.potential.valid) {
      set_point(result.potential.goal_m, &t.chosen_point());
    }
  }
  t.target_yaw_rad(result.target_yaw_rad);
  t.yaw_rad(result.yaw_rad);
  t.compute_us(compute_us);
  pasillo::msg::PotentialGrid& grid = t.grid();
  if (grid_spec != nullptr && grid_values != nullptr) {
    grid.rows(grid_spec->rows);
    grid.cols(grid_spec->cols);
    grid.x_min_m(grid_spec->x_min_m);
    grid.y_min_m(grid_spec->y_min_m);
    grid.cell_m(grid_spec->cell_m);
    grid.values().assign(grid_values, grid_values + grid_spec->cells());
  } else {
    grid.rows(0);
    grid.cols(0);
    grid.x_min_m(0.0f);
    grid.y_min_m(0.0f);
    grid.cell_m(0.0f);
    grid.values().clear();
  }
  t.sequence_number(sequence_number);
}

}  // namespace dds
}  // namespace pasillo
