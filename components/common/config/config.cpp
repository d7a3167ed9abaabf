// The component configs' file tables and loaders over the table-driven reader.
#include "components/common/config/config.hpp"

#include <stddef.h>

#include "components/common/config/param_reader.hpp"
#include "core/common/math.hpp"

namespace pasillo {
namespace config {

namespace {

core::ConfigCheck laser_rules(const void* object) {
  const LaserSettings& s = *static_cast<const LaserSettings*>(object);
  if (s.frame_id.empty()) return core::ConfigCheck::fail("frame_id", "must not be empty");
  if (s.parent_frame_id.empty()) {
    return core::ConfigCheck::fail("mount.parent_frame_id", "must not be empty");
  }
  if (s.parent_frame_id == s.frame_id) {
    return core::ConfigCheck::fail("frame_id", "must differ from mount.parent_frame_id");
  }
  return core::ConfigCheck::ok();
}

constexpr float kMountReachM = 10.0f;  // farthest mount from the parent's origin [m]

const core::ParamEntry kMountEntries[] = {
    core::param_text("parent_frame_id",
                     "rt/tf_static parent frame (default base_link), not empty nor frame_id"),
    core::param(PASILLO_PARAM_SLOT(LaserMount, x_m), "m", core::closed(-kMountReachM, kMountReachM),
                "laser origin forward of the parent's"),
    core::param(PASILLO_PARAM_SLOT(LaserMount, y_m), "m", core::closed(-kMountReachM, kMountReachM),
                "laser origin left of the parent's"),
    core::param(PASILLO_PARAM_SLOT(LaserMount, z_m), "m", core::closed(-kMountReachM, kMountReachM),
                "laser origin above the parent's"),
    core::param(PASILLO_PARAM_SLOT(LaserMount, roll_rad), "rad",
                core::closed(-core::kPi, core::kPi), "roll of the laser about the parent's x"),
    core::param(PASILLO_PARAM_SLOT(LaserMount, pitch_rad), "rad",
                core::closed(-core::kPi, core::kPi), "pitch about y (after the roll)"),
    core::param(PASILLO_PARAM_SLOT(LaserMount, yaw_rad), "rad", core::closed(-core::kPi, core::kPi),
                "yaw about z (after roll and pitch), CCW positive: where the scan's x points"),
};
const core::ParamTable kLaserMountParams = {
    "LaserMount", kMountEntries, sizeof kMountEntries / sizeof kMountEntries[0], nullptr};

const core::ParamEntry kLaserEntries[] = {
    core::param_group("session", offsetof(LaserSettings, session), core::scip::kSessionParams,
                      "the SCIP session: scan request, rates, timeouts (as the firmware's laser:)"),
    core::param_text("frame_id", "LaserScan.header.frame_id (default laser), not empty"),
    core::param_group("mount", offsetof(LaserSettings, mount), kLaserMountParams,
                      "where the laser sits on the vehicle: rt/tf_static parent -> frame_id"),
    core::param_group("diagnostics", offsetof(LaserSettings, diagnostics),
                      diagnostics::kLaserDiagnosticsParams,
                      "rt/diagnostics thresholds (docs/DIAGNOSTICS.md)"),
};

const core::ParamEntry kFilterFileEntries[] = {
    core::param_group("median", offsetof(FilterSettings, median), core::kMedianFilterParams,
                      "median filter"),
    core::param_group("diagnostics", offsetof(FilterSettings, diagnostics),
                      diagnostics::kScanConsumerDiagnosticsParams,
                      "rt/diagnostics thresholds (docs/DIAGNOSTICS.md)"),
};

const core::ParamEntry kNavigatorFileEntries[] = {
    core::param_include(offsetof(NavigatorSettings, nav), core::kNavigatorParams,
                        "the navigator (the firmware's nav: section has the same keys)"),
    core::param_group("diagnostics", offsetof(NavigatorSettings, diagnostics),
                      diagnostics::kScanConsumerDiagnosticsParams,
                      "rt/diagnostics thresholds (docs/DIAGNOSTICS.md)"),
};

}  // namespace

const core::ParamTable kNavigatorFileParams = {
    "navigator.yaml", kNavigatorFileEntries,
    sizeof kNavigatorFileEntries / sizeof kNavigatorFileEntries[0], nullptr};

const core::ParamTable kLaserSettingsParams = {
    "LaserSettings", kLaserEntries, sizeof kLaserEntries / sizeof kLaserEntries[0], laser_rules};
const core::ParamTable kFilterFileParams = {
    "filter.yaml", kFilterFileEntries, sizeof kFilterFileEntries / sizeof kFilterFileEntries[0],
    nullptr};

core::MedianFilterConfig load_filter_config(const std::string& path) {
  return load_filter_settings(path).median;
}

FilterSettings load_filter_settings(const std::string& path) {
  return load_params(path, kFilterFileParams, FilterSettings{});
}

LaserSettings load_laser_config(const std::string& path) {
  LaserSettings settings;
  const YAML::Node root =
      read_params_file(path, kLaserSettingsParams, &settings,
                       [&](const std::string& key, const std::string& text, const YAML::Node&) {
                         if (key == "frame_id") settings.frame_id = text;
                         if (key == "mount.parent_frame_id") {
                           settings.parent_frame_id = text;
                         }
                       });
  check_params(path, root, kLaserSettingsParams, &settings);
  return settings;
}

core::NavigatorConfig load_navigator_config(const std::string& path) {
  return load_navigator_settings(path).nav;
}

NavigatorSettings load_navigator_settings(const std::string& path) {
  return load_params(path, kNavigatorFileParams, NavigatorSettings{});
}

}  // namespace config
}  // namespace pasillo
