// Yaw PWM (thesis 5.3.3): the ePWM time base for a 73 Hz frame from
// SYSCLKOUT, CMPA from the pulse width, and the yaw set-point [rad] to pulse
// [us] mapping with gain, dead band and clamp.
#ifndef PASILLO_FIRMWARE_APP_YAW_PWM_HPP
#define PASILLO_FIRMWARE_APP_YAW_PWM_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/params.hpp"
#include "core/common/status.hpp"
#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace firmware {

/// Pulse limits the autopilot's receiver input accepts [us].
constexpr uint16_t kPulseHardMinUs = 1000u;
constexpr uint16_t kPulseHardMaxUs = 2000u;

/// Yaw channel parameters. Ranges and docs: kPwmParams.
///
/// pulse = neutral + gain * (yaw - sign(yaw) * dead_band) for |yaw| > dead_band,
/// neutral inside the dead band (continuous at its edges), then clamped to
/// [pulse_min_us, pulse_max_us] and rounded to whole microseconds.
struct PwmConfig {
  uint32_t sysclkout_hz = 150000000u;  ///< [Hz] SYSCLKOUT
  float frequency_hz = 73.0f;          ///< [Hz] frame rate of the pulse train (thesis: 50-450)
  uint16_t pulse_min_us = 1000u;       ///< [us] clamp low
  uint16_t pulse_max_us = 2000u;       ///< [us] clamp high
  uint16_t neutral_us = 1500u;         ///< [us] no yaw, inside (min, max)
  float gain_us_per_rad = 500.0f;      ///< [us/rad] CCW-positive (left) yaw -> longer pulse, as
                                       ///< sim/pulse_mapping.hpp; negative for a reversed channel
  float dead_band_rad = 0.01f;         ///< [rad] |yaw| at or below gives neutral

  /// Ok, or the offending field and why (also checks that a prescaler fits): kPwmParams' check.
  core::ConfigCheck validate() const;
};

/// The description of PwmConfig (yaw_pwm.cpp).
extern const core::ParamTable kPwmParams;

/// Divisor of each TBCTL.HSPCLKDIV code 0..7.
extern const uint16_t kHspClkDivValues[8];

/// The time base chosen for a frequency: the smallest total divisor
/// HSPCLKDIV x CLKDIV whose TBPRD fits 16 bits (the finest resolution), ties
/// broken by the smaller HSPCLKDIV; TBPRD = round(TBCLK / f) - 1 (up-count).
struct PwmTiming {
  uint8_t hspclkdiv_code;      ///< TBCTL.HSPCLKDIV field
  uint8_t clkdiv_code;         ///< TBCTL.CLKDIV field
  uint16_t divisor;            ///< HSPCLKDIV x CLKDIV [-]
  uint32_t tbclk_hz;           ///< SYSCLKOUT / divisor (integer when exact) [Hz]
  double tbclk_exact_hz;       ///< SYSCLKOUT / divisor, not rounded [Hz]
  uint16_t tbprd;              ///< period register [ticks]
  double actual_frequency_hz;  ///< tbclk / (TBPRD + 1) [Hz]
};

/// Computes the time base; kInvalidArgument if no divisor fits or the inputs are bad.
core::Status compute_pwm_timing(uint32_t sysclkout_hz, float frequency_hz, PwmTiming* out);

/// CMPA for a pulse: round(pulse_us * tbclk / 1e6), at most TBPRD [ticks].
uint16_t pulse_to_cmpa(const PwmTiming& timing, float pulse_us);
/// Pulse that a CMPA value produces [us].
double cmpa_to_pulse_us(const PwmTiming& timing, uint16_t cmpa);

/// Set-point [rad] to pulse [us], whole microseconds, per PwmConfig (a
/// non-finite yaw gives neutral).
uint16_t yaw_to_pulse_us(const PwmConfig& config, float yaw_rad);

/// The ePWM set-up for a timing and an initial pulse [us].
hal::EpwmSetup make_epwm_setup(const PwmTiming& timing, uint16_t initial_pulse_us);

}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_APP_YAW_PWM_HPP
