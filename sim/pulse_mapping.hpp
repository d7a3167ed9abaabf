// Yaw set-point to Naza yaw pulse, for the in-process batch simulation. The
// firmware (firmware/app) owns the real mapping; this one has the same
// parameters (gain, dead band, clamp) and should give way to the firmware's
// function once it lands.
#ifndef PASILLO_SIM_PULSE_MAPPING_HPP
#define PASILLO_SIM_PULSE_MAPPING_HPP

namespace pasillo {
namespace sim {

/// pulse = clamp(neutral + gain * yaw, min, max), neutral inside the dead band.
/// Default gain: the navigator's max_yaw_rad (1 rad) maps to full pulse (500 us).
/// A positive (CCW, left) set-point gives a pulse above neutral.
struct PulseMapping {
  double neutral_us = 1500.0;      ///< [us] no turn
  double gain_us_per_rad = 500.0;  ///< [us/rad] pulse offset per radian of yaw correction
  double dead_band_us = 5.0;       ///< [us] offsets smaller than this become neutral
  double min_us = 1000.0;          ///< [us] lower clamp
  double max_us = 2000.0;          ///< [us] upper clamp

  /// Pulse for the yaw correction yaw_rad [rad]; neutral for a non-finite input [us],
  /// rounded to whole microseconds as the ePWM compare register would be.
  double pulse_us(double yaw_rad) const;
};

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_PULSE_MAPPING_HPP
