// Yaw PWM: prescaler search, TBPRD/CMPA arithmetic and the set-point mapping.
#include "firmware/app/yaw_pwm.hpp"

#include "core/common/math.hpp"

namespace pasillo {
namespace firmware {

const uint16_t kHspClkDivValues[8] = {1u, 2u, 4u, 6u, 8u, 10u, 12u, 14u};

namespace {

// Rounds a non-negative double to the nearest integer (halves up).
double round_half_up(double x) {
  const double floor_x = static_cast<double>(static_cast<uint64_t>(x));
  return (x - floor_x) >= 0.5 ? floor_x + 1.0 : floor_x;
}

}  // namespace

core::Status compute_pwm_timing(uint32_t sysclkout_hz, float frequency_hz, PwmTiming* out) {
  if (out == nullptr || sysclkout_hz == 0u || !core::is_finite(frequency_hz) ||
      frequency_hz <= 0.0f) {
    return core::Status::kInvalidArgument;
  }
  bool found = false;
  PwmTiming best{};
  for (uint8_t clk = 0; clk < 8u; ++clk) {
    for (uint8_t hsp = 0; hsp < 8u; ++hsp) {
      const uint16_t divisor = static_cast<uint16_t>(kHspClkDivValues[hsp] << clk);
      if (found &&
          (divisor > best.divisor || (divisor == best.divisor && hsp >= best.hspclkdiv_code))) {
        continue;
      }
      const double tbclk = static_cast<double>(sysclkout_hz) / static_cast<double>(divisor);
      const double ticks = round_half_up(tbclk / static_cast<double>(frequency_hz));
      if (ticks < 2.0 || ticks - 1.0 > 65535.0) continue;
      best.hspclkdiv_code = hsp;
      best.clkdiv_code = clk;
      best.divisor = divisor;
      best.tbclk_exact_hz = tbclk;
      best.tbclk_hz = static_cast<uint32_t>(round_half_up(tbclk));
      best.tbprd = static_cast<uint16_t>(ticks - 1.0);
      best.actual_frequency_hz = tbclk / ticks;
      found = true;
    }
  }
  if (!found) return core::Status::kInvalidArgument;
  *out = best;
  return core::Status::kOk;
}

uint16_t pulse_to_cmpa(const PwmTiming& timing, float pulse_us) {
  if (!core::is_finite(pulse_us) || pulse_us <= 0.0f) return 0u;
  const double ticks = round_half_up(static_cast<double>(pulse_us) * timing.tbclk_exact_hz / 1.0e6);
  if (ticks >= static_cast<double>(timing.tbprd)) return timing.tbprd;
  return static_cast<uint16_t>(ticks);
}

double cmpa_to_pulse_us(const PwmTiming& timing, uint16_t cmpa) {
  return static_cast<double>(cmpa) * 1.0e6 / timing.tbclk_exact_hz;
}

uint16_t yaw_to_pulse_us(const PwmConfig& config, float yaw_rad) {
  if (!core::is_finite(yaw_rad)) return config.neutral_us;
  const float magnitude = core::abs_f(yaw_rad);
  if (magnitude <= config.dead_band_rad) return config.neutral_us;
  const float effective =
      yaw_rad > 0.0f ? yaw_rad - config.dead_band_rad : yaw_rad + config.dead_band_rad;
  float pulse = static_cast<float>(config.neutral_us) + config.gain_us_per_rad * effective;
  pulse = core::clamp_f(pulse, static_cast<float>(config.pulse_min_us),
                        static_cast<float>(config.pulse_max_us));
  return static_cast<uint16_t>(pulse + 0.5f);
}

hal::EpwmSetup make_epwm_setup(const PwmTiming& timing, uint16_t initial_pulse_us) {
  hal::EpwmSetup setup;
  setup.tbprd = timing.tbprd;
  setup.hspclkdiv_code = timing.hspclkdiv_code;
  setup.clkdiv_code = timing.clkdiv_code;
  setup.cmpa = pulse_to_cmpa(timing, static_cast<float>(initial_pulse_us));
  setup.tbclk_hz = timing.tbclk_hz;
  return setup;
}

core::ConfigCheck PwmConfig::validate() const {
  using core::ConfigCheck;
  if (sysclkout_hz < 1000000u || sysclkout_hz > 300000000u) {
    return ConfigCheck::fail("pwm.sysclkout_hz", "must be in [1e6, 300e6] Hz");
  }
  if (!core::is_finite(frequency_hz) || frequency_hz < 40.0f || frequency_hz > 400.0f) {
    return ConfigCheck::fail("pwm.frequency_hz", "must be in [40, 400] Hz");
  }
  if (pulse_min_us < kPulseHardMinUs) {
    return ConfigCheck::fail("pwm.pulse_min_us", "must be >= 1000 us");
  }
  if (pulse_max_us > kPulseHardMaxUs) {
    return ConfigCheck::fail("pwm.pulse_max_us", "must be <= 2000 us");
  }
  if (!(neutral_us > pulse_min_us && neutral_us < pulse_max_us)) {
    return ConfigCheck::fail("pwm.neutral_us",
                             "must lie strictly between pulse_min_us and "
                             "pulse_max_us");
  }
  if (!core::is_finite(gain_us_per_rad) || core::abs_f(gain_us_per_rad) > 5000.0f) {
    return ConfigCheck::fail("pwm.gain_us_per_rad", "must be finite with |gain| <= 5000 us/rad");
  }
  if (!core::is_finite(dead_band_rad) || dead_band_rad < 0.0f || dead_band_rad > 0.5f) {
    return ConfigCheck::fail("pwm.dead_band_rad", "must be in [0, 0.5] rad");
  }
  PwmTiming timing;
  if (compute_pwm_timing(sysclkout_hz, frequency_hz, &timing) != core::Status::kOk) {
    return ConfigCheck::fail("pwm.frequency_hz", "no ePWM prescaler gives a 16-bit TBPRD");
  }
  const double period_us = 1.0e6 / timing.actual_frequency_hz;
  if (static_cast<double>(pulse_max_us) >= period_us) {
    return ConfigCheck::fail("pwm.frequency_hz", "period shorter than pulse_max_us");
  }
  return ConfigCheck::ok();
}

}  // namespace firmware
}  // namespace pasillo
