// Synthetic viewer input for the tests: scans cast in hand-built scenes as
// LaserScan messages, and the telemetry the real core navigator computes on
// them (converted by components/common/dds, as pasillo-navigator sends it).
#ifndef PASILLO_TESTS_COMPONENTS_VIEWER_SYNTHETIC_HPP
#define PASILLO_TESTS_COMPONENTS_VIEWER_SYNTHETIC_HPP

#include <memory>
#include <string>
#include <vector>

#include "components/common/dds/conversions.hpp"
#include "core/nav/navigator.hpp"
#include "pasillo/msg/NavTelemetry.h"
#include "sensor_msgs/msg/LaserScan.h"
#include "tests/support/scene.hpp"

namespace pasillo {
namespace test {

/// A URG-04LX LaserScan of scene seen from the origin.
inline sensor_msgs::msg::LaserScan laser_scan(const Scene& scene) {
  const std::vector<float> ranges = scene.scan();
  sensor_msgs::msg::LaserScan msg;
  dds::to_laser_scan(urg_view(ranges), &msg);
  msg.header().frame_id("laser");
  return msg;
}

/// One step of the core navigator on scan with method, as NavTelemetry (with the
/// potential grid attached when with_grid and the field was built).
inline pasillo::msg::NavTelemetry navigate(const sensor_msgs::msg::LaserScan& scan,
                                           core::Method method, bool with_grid = false) {
  core::NavigatorConfig config;
  config.method = method;
  config.safety_radius_m = 1.0f;  // the scenes below are drawn for R = 1 m (default 2.5 m)
  auto workspace = std::make_unique<core::NavigatorWorkspace>();
  core::Navigator navigator(config, *workspace);
  auto result = std::make_unique<core::NavResult>();
  core::ScanView view{};
  dds::to_scan_view(scan, &view);
  navigator.step(view, 0.1f, result.get());
  const core::PotentialGridSpec spec;
  std::vector<float> grid(spec.cells());
  const bool grid_ok = with_grid && navigator.potential_field().built() &&
                       navigator.potential_field().evaluate_grid(
                           spec, grid.data(), nullptr, nullptr, grid.size()) == core::Status::kOk;
  return dds::to_nav_telemetry(*result, scan.header().stamp(), "nav-test", 1, 1234,
                               grid_ok ? &spec : nullptr, grid_ok ? grid.data() : nullptr);
}

/// A corridor 3 m wide along x with a box obstacle ahead on the left: ND finds gaps.
inline Scene obstacle_corridor() {
  Scene s = corridor(3.0);
  s.box(0.8, 0.1, 1.2, 0.9);
  return s;
}

}  // namespace test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_VIEWER_SYNTHETIC_HPP
