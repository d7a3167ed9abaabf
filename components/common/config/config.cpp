// The component configs' file tables and loaders over the table-driven reader.
#include "components/common/config/config.hpp"

#include <stddef.h>

#include "components/common/config/param_reader.hpp"

namespace pasillo {
namespace config {

namespace {

core::ConfigCheck laser_rules(const void* object) {
  const LaserSettings& s = *static_cast<const LaserSettings*>(object);
  if (s.frame_id.empty()) return core::ConfigCheck::fail("frame_id", "must not be empty");
  return core::ConfigCheck::ok();
}

const core::ParamEntry kLaserEntries[] = {
    core::param_group("session", offsetof(LaserSettings, session), core::scip::kSessionParams,
                      "the SCIP session: scan request, rates, timeouts (as the firmware's laser:)"),
    core::param_text("frame_id", "LaserScan.header.frame_id (default laser), not empty"),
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
  const YAML::Node root = read_params_file(path, kLaserSettingsParams, &settings,
                                           [&](const std::string&, const std::string& text,
                                               const YAML::Node&) { settings.frame_id = text; });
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
