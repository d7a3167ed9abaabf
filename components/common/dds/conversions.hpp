// The one place that converts between the IDL topic types and the core types:
// LaserScan <-> core::ScanView (REP-117 values kept as they are), NavResult ->
// YawCommand / NavTelemetry, the laser state code, a mount as a TransformStamped, and time stamps:
// clock time or seconds <-> builtin_interfaces Time.
#ifndef PASILLO_COMPONENTS_COMMON_DDS_CONVERSIONS_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_CONVERSIONS_HPP

#include <chrono>
#include <cstdint>
#include <string>

#include "builtin_interfaces/msg/Time.h"
#include "core/common/scan.hpp"
#include "core/link/messages.hpp"
#include "core/nav/navigator.hpp"
#include "core/nav/potential_field.hpp"
#include "geometry_msgs/msg/TransformStamped.h"
#include "pasillo/msg/LaserState.h"
#include "pasillo/msg/NavTelemetry.h"
#include "pasillo/msg/YawCommand.h"
#include "sensor_msgs/msg/LaserScan.h"

namespace pasillo {
namespace dds {

/// Why a LaserScan cannot be used as a core scan.
enum class ScanCheck : uint8_t {
  kOk = 0,
  kEmpty,      ///< no readings
  kTooLong,    ///< more than core::kMaxScanReadings readings
  kBadAngles,  ///< angle_min/angle_increment not finite, increment 0, or angle_max inconsistent
  kBadLimits,  ///< range_min/range_max NaN, negative, or range_max < range_min
};

/// Stable lower-case name of a check result, for logs ("ok", "empty", ...).
const char* scan_check_name(ScanCheck check);

/// Views msg's ranges as a core scan without copying (valid while msg lives and is not
/// resized); angle_max must equal angle_min + (n-1)*increment within half an increment.
ScanCheck to_scan_view(const sensor_msgs::msg::LaserScan& msg, core::ScanView* view);

/// Writes view's angles [rad], range limits [m] and ranges [m] into msg (angle_max from the
/// readings); header, time_increment, scan_time and intensities are left untouched.
void to_laser_scan(const core::ScanView& view, sensor_msgs::msg::LaserScan* msg);

static_assert(pasillo::msg::LaserState_Constants::UNINITIALISED ==
                  static_cast<uint8_t>(core::link::LaserStateCode::kUninitialised),
              "laser state codes");
static_assert(pasillo::msg::LaserState_Constants::STOPPED ==
                  static_cast<uint8_t>(core::link::LaserStateCode::kStopped),
              "laser state codes");
static_assert(pasillo::msg::LaserState_Constants::SENDING ==
                  static_cast<uint8_t>(core::link::LaserStateCode::kSending),
              "laser state codes");

/// A laser state as LaserState.state (LaserState_Constants: UNINITIALISED, STOPPED, SENDING);
/// also FirmwareTelemetry.laser_state, which carries the same codes. Header-only, so that the
/// gateway's link conversions use it without the DDS library.
inline uint8_t to_laser_state(core::link::LaserStateCode state) {
  return static_cast<uint8_t>(state);
}

/// A clock time as a ROS 2 Time (seconds and nanoseconds since the epoch).
builtin_interfaces::msg::Time to_time(std::chrono::system_clock::time_point t);
/// The current wall-clock time as a ROS 2 Time.
builtin_interfaces::msg::Time now_time();
/// A time in seconds since the epoch (a scan's stamp) as a ROS 2 Time, rounded to the
/// nanosecond (nanosec always in 0..999999999) [s].
builtin_interfaces::msg::Time time_from_seconds(double seconds);
/// A ROS 2 Time as seconds since the epoch [s].
double to_seconds(const builtin_interfaces::msg::Time& t);
/// A ROS 2 Time as the core's scan-interval stamp: whole milliseconds (core::stamp_ms) [ms].
int64_t to_stamp_ms(const builtin_interfaces::msg::Time& t);

/// A translation [m], REP-103 axes.
struct Translation {
  double x_m;  ///< [m] forward
  double y_m;  ///< [m] left
  double z_m;  ///< [m] up
};
/// A rotation as roll, pitch, yaw [rad].
struct RollPitchYaw {
  double roll_rad;   ///< [rad] about x
  double pitch_rad;  ///< [rad] about y
  double yaw_rad;    ///< [rad] about z
};
/// The rotation roll about x, then pitch about y, then yaw about z (fixed axes, tf2's
/// Quaternion::setRPY) as a unit quaternion.
geometry_msgs::msg::Quaternion to_quaternion(const RollPitchYaw& rpy);
/// The transform from frame parent to frame child (the child's origin and axes in the
/// parent), as tf2 stores it.
geometry_msgs::msg::TransformStamped to_transform_stamped(
    const std::string& parent, const std::string& child, const Translation& translation,
    const RollPitchYaw& rotation, const builtin_interfaces::msg::Time& stamp);

/// The yaw command of one navigator step; rate limit [rad/s] from config.yaw.
pasillo::msg::YawCommand to_yaw_command(const core::NavResult& result,
                                        const core::NavigatorConfig& config,
                                        const builtin_interfaces::msg::Time& stamp,
                                        const std::string& source, uint32_t sequence_number);
/// The same, written into *cmd in place: no allocation once cmd->source() holds source.
void to_yaw_command(const core::NavResult& result, const core::NavigatorConfig& config,
                    const builtin_interfaces::msg::Time& stamp, const std::string& source,
                    uint32_t sequence_number, pasillo::msg::YawCommand* cmd);

/// The telemetry of one navigator step, compute time [us]; with grid_spec and grid_values
/// (grid_spec->cells() floats) the potential grid is attached, else it is left empty.
pasillo::msg::NavTelemetry to_nav_telemetry(const core::NavResult& result,
                                            const builtin_interfaces::msg::Time& stamp,
                                            const std::string& source, uint32_t sequence_number,
                                            uint32_t compute_us,
                                            const core::PotentialGridSpec* grid_spec = nullptr,
                                            const float* grid_values = nullptr);
/// The same, written into *telemetry in place (every field set): no allocation once its
/// gaps hold core::kNdMaxGaps, its source the id and, with a grid, its values the cells.
void to_nav_telemetry(const core::NavResult& result, const builtin_interfaces::msg::Time& stamp,
                      const std::string& source, uint32_t sequence_number, uint32_t compute_us,
                      const core::PotentialGridSpec* grid_spec, const float* grid_values,
                      pasillo::msg::NavTelemetry* telemetry);

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_CONVERSIONS_HPP
