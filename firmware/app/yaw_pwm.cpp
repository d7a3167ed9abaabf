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

namespace {

core::ConfigCheck pwm_rules(const void* object) {
  using core::ConfigCheck;
  const PwmConfig& c = *static_cast<const PwmConfig*>(object);
  if (!(c.neutral_us > c.pulse_min_us && c.neutral_us < c.pulse_max_us)) {
    return ConfigCheck::fail("neutral_us",
                             "must lie strictly between pulse_min_us and pulse_max_us");
  }
  PwmTiming timing;
  if (compute_pwm_timing(c.sysclkout_hz, c.frequency_hz, &timing) != core::Status::kOk) {
    return ConfigCheck::fail("frequency_hz", "no ePWM prescaler gives a 16-bit TBPRD");
  }
  const double period_us = 1.0e6 / timing.actual_frequency_hz;
  if (static_cast<double>(c.pulse_max_us) >= period_us) {
    return ConfigCheck::fail("frequency_hz", "period shorter than pulse_max_us");
  }
  return ConfigCheck::ok();
}

const core::ParamEntry kPwmEntries[] = {
    core::param(PASILLO_PARAM_SLOT(PwmConfig, sysclkout_hz), "Hz",
                core::counts(1000000u, 300000000u), "SYSCLKOUT of the F28335 (150 MHz)"),
    core::param(PASILLO_PARAM_SLOT(PwmConfig, frequency_hz), "Hz", core::closed(50.0f, 450.0f),
                "frame rate of the yaw pulse train; the thesis (5.3.3) allows 50-450 Hz, flies 73"),
    core::param(PASILLO_PARAM_SLOT(PwmConfig, pulse_min_us), "us",
                core::counts(kPulseHardMinUs, kPulseHardMaxUs), "pulse clamp low"),
    core::param(PASILLO_PARAM_SLOT(PwmConfig, pulse_max_us), "us",
                core::counts(kPulseHardMinUs, kPulseHardMaxUs), "pulse clamp high"),
    core::param(PASILLO_PARAM_SLOT(PwmConfig, neutral_us), "us",
                core::counts(kPulseHardMinUs, kPulseHardMaxUs),
                "no yaw, also the failsafe pulse; strictly between the clamps"),
    core::param(PASILLO_PARAM_SLOT(PwmConfig, gain_us_per_rad), "us/rad",
                core::closed(-5000.0f, 5000.0f),
                "CCW-positive (left) yaw -> longer pulse; negative for a reversed channel"),
    core::param(PASILLO_PARAM_SLOT(PwmConfig, dead_band_rad), "rad", core::closed(0.0f, 0.5f),
                "|yaw| at or below gives the neutral pulse"),
};

}  // namespace

const core::ParamTable kPwmParams = {"PwmConfig", kPwmEntries,
                                     sizeof kPwmEntries / sizeof kPwmEntries[0], pwm_rules};

core::ConfigCheck PwmConfig::validate() const {
  return core::params_check(kPwmParams, this, "pwm.");
}

}  // namespace firmware
}  // namespace pasillo
