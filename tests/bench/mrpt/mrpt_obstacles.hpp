// What MRPT's holonomic methods take as obstacles (NavInput::obstacles), from
// one of our scans: a distance for each of N directions over [-pi, pi) (MRPT's
// sector centres), normalised by the range that counts (our safety radius R)
// and capped at 1. Two ways:
// - disc clearance (the benchmark's mapping): how far a disc of the vehicle's
//   radius travels straight along the direction before it touches a usable
//   reading; the TP-space of a straight-line holonomic trajectory for a
//   circular robot (what MRPT's reactive navigator builds with its PTGs), so the
//   robot's size enters MRPT's ND as it enters ours;
// - nearest range: the usable reading nearest the sector's direction, as a
//   bare laser scan (no robot size), for comparison.
// Directions outside the scan's field of view are unseen: 0, as our ND counts
// them blocked; readings that are not usable (+inf, NaN) are free: 1.
#ifndef PASILLO_TESTS_BENCH_MRPT_MRPT_OBSTACLES_HPP
#define PASILLO_TESTS_BENCH_MRPT_MRPT_OBSTACLES_HPP

#include <cstddef>
#include <vector>

#include "core/common/scan.hpp"

namespace pasillo {
namespace bench {

/// Sector k's direction [rad]: MRPT's index2alpha, pi * (-1 + (2k + 1) / n).
double sector_angle(std::size_t k, std::size_t n);

/// One sector per laser increment over the full circle (URG-04LX: 1024, 1 deg CARMEN: 360).
std::size_t sector_count_for(const core::ScanView& scan);

/// The normalised free travel of a disc of radius vehicle_radius_m along each
/// of the sectors directions (out resized to sectors), capped at range_m.
void straight_ray_clearance(const core::ScanView& scan, double vehicle_radius_m, double range_m,
                            std::size_t sectors, std::vector<double>* out);

/// The usable reading nearest each sector's direction / range_m, capped at 1
/// (out resized to sectors).
void nearest_range_sectors(const core::ScanView& scan, double range_m, std::size_t sectors,
                           std::vector<double>* out);

}  // namespace bench
}  // namespace pasillo

#endif  // PASILLO_TESTS_BENCH_MRPT_MRPT_OBSTACLES_HPP
