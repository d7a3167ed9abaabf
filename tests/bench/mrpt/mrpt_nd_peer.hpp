// MRPT's CHolonomicND configured to match our navigator (the mapping is in
// mrpt_nd_peer.cpp and docs/PERFORMANCE.md "ND against MRPT"): the scan becomes
// MRPT's obstacle sectors and the target outside the timed call, navigate() is
// the timed call, and its output becomes the free-command metric's Command.
#ifndef PASILLO_TESTS_BENCH_MRPT_MRPT_ND_PEER_HPP
#define PASILLO_TESTS_BENCH_MRPT_MRPT_ND_PEER_HPP

#include <memory>

#include "core/common/scan.hpp"
#include "core/eval/free_command.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace bench {

/// Our parameters in MRPT's terms.
struct MrptNdMapping {
  double range_m;           ///< obstacle distances are normalised by this (our R) [m]
  double vehicle_radius_m;  ///< disc the free travel is computed for (our diameter / 2) [m]
  double too_close;         ///< TOO_CLOSE_OBSTACLE: (Ds - radius) / R, normalised
  double target_distance;   ///< target at this normalised distance along the goal (1: R)
  bool disc_clearance;      ///< obstacles as the disc's free travel (else nearest range)
};

/// The mapping of config (safety radius, ND vehicle diameter and security distance).
MrptNdMapping mrpt_mapping_from(const core::NavigatorConfig& config);

/// One CHolonomicND with its input and output between calls.
class MrptNd {
 public:
  /// disc_clearance: MrptNdMapping::disc_clearance (false: bare ranges, no robot size).
  MrptNd(const core::NavigatorConfig& config, bool disc_clearance);
  ~MrptNd();
  MrptNd(const MrptNd&) = delete;
  MrptNd& operator=(const MrptNd&) = delete;

  /// Builds navigate()'s input from scan and goal_rad (our ND's goal) [rad]: not timed.
  void prepare(const core::ScanView& scan, float goal_rad);
  /// CHolonomicND::navigate() on the prepared input: the timed call.
  void navigate();
  /// The last output: desiredDirection, blocked on SITUATION_NO_WAY_FOUND.
  core::Command command() const;
  /// The mapping in use.
  const MrptNdMapping& mapping() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bench
}  // namespace pasillo

#endif  // PASILLO_TESTS_BENCH_MRPT_MRPT_ND_PEER_HPP
