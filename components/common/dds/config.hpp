// YAML configuration files (deploy/config/*.yaml) into the core config structs:
// unknown keys are rejected, every value is type- and range-checked, validate()
// is called, and every error is one line naming the file and the key.
#ifndef PASILLO_COMPONENTS_COMMON_DDS_CONFIG_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_CONFIG_HPP

#include <stdexcept>
#include <string>

#include "core/filter/median_filter.hpp"
#include "core/nav/navigator.hpp"
#include "core/scip/session_config.hpp"

namespace pasillo {
namespace dds {

/// A bad configuration file: "<file>[:<line>]: key '<key>': <reason>", one line.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Filter settings: `median: {half_window: K}` (missing keys keep their defaults).
core::MedianFilterConfig load_filter_config(const std::string& path);
/// Laser driver settings (`serial.baud`, `scan.{start_step, end_step, cluster,
/// three_char}`, `frame_id`): the SCIP session's own config plus the frame id.
struct LaserSettings {
  core::scip::SessionConfig
      scip;  ///< baud, start_step, end_step, cluster, three_char from the file
  std::string frame_id = "laser";  ///< LaserScan frame id, not empty
};
/// Reads a laser settings file; throws ConfigError naming file and key.
LaserSettings load_laser_config(const std::string& path);

/// Navigator settings: method, safety_radius_m and the axis, potential, nd and yaw
/// sections with the field names of core::NavigatorConfig.
core::NavigatorConfig load_navigator_config(const std::string& path);

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_CONFIG_HPP
