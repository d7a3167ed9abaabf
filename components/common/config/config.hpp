// The components' configuration files (deploy/config/{laser,filter,navigator}.yaml)
// read through their parameter tables (param_reader.hpp): unknown keys are
// rejected, every value is type- and range-checked, the struct is checked
// against its table, and every error is one line naming the file, line and key.
#ifndef PASILLO_COMPONENTS_COMMON_CONFIG_CONFIG_HPP
#define PASILLO_COMPONENTS_COMMON_CONFIG_CONFIG_HPP

#include <cstdint>
#include <string>

#include "components/common/diagnostics/diagnostics_params.hpp"
#include "components/common/yaml_section.hpp"
#include "core/common/params.hpp"
#include "core/filter/median_filter.hpp"
#include "core/nav/navigator.hpp"
#include "core/scip/session_config.hpp"

namespace pasillo {
namespace config {

/// The serial rates of the URG-04LX and the XBee ports [bit/s], as choices: core's one list.
inline constexpr const core::ParamChoice (&kSerialBaudChoices)[core::scip::kUrgRateCount] =
    core::scip::kUrgRateChoices;

/// Where the laser sits on the vehicle, published on rt/tf_static as the transform from
/// the parent frame (base_link) to the scan's frame: REP-103 axes of the parent; the
/// rotation is roll about x, then pitch about y, then yaw about z (tf2's setRPY).
struct LaserMount {
  double x_m = 0.0;        ///< [m] forward of the parent's origin
  double y_m = 0.0;        ///< [m] left
  double z_m = 0.0;        ///< [m] up
  double roll_rad = 0.0;   ///< [rad] about x
  double pitch_rad = 0.0;  ///< [rad] about y
  double yaw_rad = 0.0;    ///< [rad] about z, CCW positive
};

/// Laser driver settings (deploy/config/laser.yaml): the SCIP session (described once, by
/// core::scip::kSessionParams), the frame id and the mount. Ranges and docs:
/// kLaserSettingsParams.
struct LaserSettings {
  core::scip::SessionConfig session;                ///< scan request, rates, timeouts
  std::string frame_id = "laser";                   ///< LaserScan frame id, not empty
  std::string parent_frame_id = "base_link";        ///< rt/tf_static parent, not empty nor frame_id
  LaserMount mount;                                 ///< the laser in the parent frame
  diagnostics::LaserDiagnosticsConfig diagnostics;  ///< rt/diagnostics thresholds
};
/// The description of LaserSettings, as laser.yaml lays it out (session.*, frame_id,
/// parent_frame_id, mount.*, diagnostics.*).
extern const core::ParamTable kLaserSettingsParams;
/// Filter settings (deploy/config/filter.yaml): the median filter and the diagnostics.
struct FilterSettings {
  core::MedianFilterConfig median;                         ///< median:
  diagnostics::ScanConsumerDiagnosticsConfig diagnostics;  ///< diagnostics: thresholds
};
/// filter.yaml: `median:` holding MedianFilterConfig, `diagnostics:` its thresholds.
extern const core::ParamTable kFilterFileParams;

/// Filter settings: `median: {half_window: K}` (missing keys keep their defaults).
core::MedianFilterConfig load_filter_config(const std::string& path);
/// The whole filter file (median and diagnostics); throws ConfigError.
FilterSettings load_filter_settings(const std::string& path);
/// Reads a laser settings file; throws ConfigError naming file, line and key.
LaserSettings load_laser_config(const std::string& path);
/// Navigator file (deploy/config/navigator.yaml): core::kNavigatorParams' keys at the top
/// level (the firmware's nav: section has the same) and the host's `diagnostics:`.
struct NavigatorSettings {
  core::NavigatorConfig nav;                               ///< method, axis, potential, nd, yaw
  diagnostics::ScanConsumerDiagnosticsConfig diagnostics;  ///< diagnostics: thresholds
};
/// The description of NavigatorSettings, as navigator.yaml lays it out.
extern const core::ParamTable kNavigatorFileParams;

/// Navigator settings: kNavigatorParams' keys (method, safety_radius_m, axis, potential,
/// nd, yaw); a diagnostics: section is read and left out.
core::NavigatorConfig load_navigator_config(const std::string& path);
/// The whole navigator file (navigator and diagnostics); throws ConfigError.
NavigatorSettings load_navigator_settings(const std::string& path);

}  // namespace config
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_CONFIG_CONFIG_HPP
