// Yaw set-point to pulse width: gain, dead band, clamp, whole microseconds.
#include "sim/pulse_mapping.hpp"

#include <algorithm>
#include <cmath>

namespace pasillo {
namespace sim {

double PulseMapping::pulse_us(double yaw_rad) const {
  if (!std::isfinite(yaw_rad)) return neutral_us;
  const double offset = gain_us_per_rad * yaw_rad;
  if (std::fabs(offset) < dead_band_us) return neutral_us;
  return std::round(std::clamp(neutral_us + offset, min_us, max_us));
}

}  // namespace sim
}  // namespace pasillo
