// CHolonomicND with our parameters. The mapping (docs/PERFORMANCE.md):
// - our safety radius R (2.5 m): MRPT's unit distance (NavInput::maxObstacleDist
//   = 1, obstacles = free travel / R capped at 1): readings beyond R are free
//   for both;
// - our vehicle diameter (0.7 m): the robot radius of the straight-ray free
//   travel (mrpt_obstacles.hpp); MRPT's ND has no width parameter of
//   its own, so this is where the robot's size enters;
// - our security distance Ds (0.8 m): TOO_CLOSE_OBSTACLE = (Ds - radius) / R
//   (0.18; MRPT's default is 0.15): a gap whose direction has less free travel
//   is rejected, where ours pushes away from points nearer than Ds;
// - our goal (the principal axis, or the heading beyond 1 rad: NdResult::goal_rad):
//   MRPT's target, at distance R along it (nothing inside R: straight to it,
//   as ours);
// - one sector per laser increment over the full circle; the rest of MRPT's
//   options at their defaults.
#include "tests/bench/mrpt/mrpt_nd_peer.hpp"

#include <mrpt/nav/holonomic/CHolonomicND.h>
#include <cmath>
#include <vector>

#include "tests/bench/mrpt/mrpt_obstacles.hpp"

namespace pasillo {
namespace bench {

struct MrptNd::Impl {
  MrptNdMapping mapping;
  mrpt::nav::CHolonomicND nd;
  mrpt::nav::CAbstractHolonomicReactiveMethod::NavInput input;
  mrpt::nav::CAbstractHolonomicReactiveMethod::NavOutput output;
};

MrptNdMapping mrpt_mapping_from(const core::NavigatorConfig& config) {
  MrptNdMapping m;
  m.range_m = static_cast<double>(config.safety_radius_m);
  m.vehicle_radius_m = 0.5 * static_cast<double>(config.nd.vehicle_diameter_m);
  m.too_close =
      (static_cast<double>(config.nd.security_distance_m) - m.vehicle_radius_m) / m.range_m;
  m.target_distance = 1.0;
  m.disc_clearance = true;
  return m;
}

MrptNd::MrptNd(const core::NavigatorConfig& config, bool disc_clearance) : impl_(new Impl) {
  impl_->mapping = mrpt_mapping_from(config);
  impl_->mapping.disc_clearance = disc_clearance;
  impl_->nd.options.TOO_CLOSE_OBSTACLE = impl_->mapping.too_close;
  impl_->input.maxObstacleDist = 1.0;
  impl_->input.maxRobotSpeed = 1.0;
  impl_->input.targets.resize(1);
}

MrptNd::~MrptNd() = default;

void MrptNd::prepare(const core::ScanView& scan, float goal_rad) {
  const MrptNdMapping& m = impl_->mapping;
  if (m.disc_clearance) {
    straight_ray_clearance(scan, m.vehicle_radius_m, m.range_m, sector_count_for(scan),
                           &impl_->input.obstacles);
  } else {
    nearest_range_sectors(scan, m.range_m, sector_count_for(scan), &impl_->input.obstacles);
  }
  const double g = static_cast<double>(goal_rad);
  impl_->input.targets[0] = mrpt::math::TPoint2D(impl_->mapping.target_distance * std::cos(g),
                                                 impl_->mapping.target_distance * std::sin(g));
}

void MrptNd::navigate() {
  impl_->nd.navigate(impl_->input, impl_->output);
}

core::Command MrptNd::command() const {
  bool no_way = impl_->output.desiredSpeed <= 0.0;
  const auto record =
      std::dynamic_pointer_cast<mrpt::nav::CLogFileRecord_ND>(impl_->output.logRecord);
  if (record) no_way = record->situation == mrpt::nav::CHolonomicND::SITUATION_NO_WAY_FOUND;
  return core::Command{no_way, static_cast<float>(impl_->output.desiredDirection)};
}

const MrptNdMapping& MrptNd::mapping() const {
  return impl_->mapping;
}

}  // namespace bench
}  // namespace pasillo
