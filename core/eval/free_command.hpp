// The free-command share (issue 16, docs/ALGORITHMS.md "Free commands"): how
// often a navigator's commanded direction leaves room for the vehicle, the one
// quality figure of `pasillo nav offline` and of the MRPT side-by-side bench.
//
// - A commanded direction theta (vehicle frame of the scan, CCW positive) is
//   free when no usable reading lies within clearance_m (0.3 m, inclusive) of
//   the segment from the sensor to ray_length_m (0.6 m) along theta. A command
//   that reports "blocked" (no direction) is never free.
// - A scan counts when no usable reading is nearer than too_close_m (0.35 m):
//   a vehicle already inside that cannot be judged by where it turns.
// - The share is free / counted over a log.
#ifndef PASILLO_CORE_EVAL_FREE_COMMAND_HPP
#define PASILLO_CORE_EVAL_FREE_COMMAND_HPP

#include <stddef.h>

#include "core/common/scan.hpp"

namespace pasillo {
namespace core {

/// The geometry of the metric; the defaults are issue 16's definition.
struct FreeCommandConfig {
  float ray_length_m = 0.6f;  ///< [m] length of the commanded ray checked
  float clearance_m = 0.3f;   ///< [m] a reading at most this far from the ray blocks it
  float too_close_m = 0.35f;  ///< [m] scans with a reading nearer than this do not count
};

/// One navigator output as the metric sees it.
struct Command {
  bool blocked;         ///< the navigator reported no way ("blocked", a local minimum)
  float direction_rad;  ///< commanded direction, vehicle frame [rad] (ignored when blocked)
};

/// True when no usable reading of scan lies within config.clearance_m of the
/// first config.ray_length_m of the ray along direction_rad.
bool ray_is_free(const ScanView& scan, float direction_rad, const FreeCommandConfig& config);

/// True when the scan counts: no usable reading nearer than config.too_close_m.
bool scan_counts(const ScanView& scan, const FreeCommandConfig& config);

/// Counts of one log; add() one scan at a time.
struct FreeCommandTally {
  size_t scans = 0;    ///< scans seen
  size_t counted = 0;  ///< scans that count (vehicle not too close)
  size_t free = 0;     ///< counted scans whose command is free
  size_t blocked = 0;  ///< counted scans whose command was "blocked" (not free)

  /// Adds one scan and the command given on it.
  void add(const ScanView& scan, const Command& command, const FreeCommandConfig& config);
  /// free / counted in [0, 1]; 0 when nothing counted.
  double share() const;
  /// Scans left out (too close).
  size_t excluded() const { return scans - counted; }
  /// Counted scans whose direction passes within the clearance of a reading.
  size_t toward_reading() const { return counted - free - blocked; }
};

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_EVAL_FREE_COMMAND_HPP
