// Yaw PWM: prescaler, TBPRD and CMPA worked out by hand, checked against a
// brute-force reference, and the set-point to pulse mapping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "firmware/app/yaw_pwm.hpp"

namespace pasillo {
namespace firmware {
namespace {

// 73 Hz from 150 MHz, by hand:
//   TBPRD = TBCLK/f - 1 must fit 16 bits: 150e6 / (D * 73) <= 65536.5 -> D >= 31.35.
//   Products HSPCLKDIV x CLKDIV just above: 14x2 = 28 (too small), then 32 (1x32, 2x16,
//   4x8, 8x4). Ties go to the smaller HSPCLKDIV: /1 (code 0) x /32 (code 5).
//   TBCLK = 150e6 / 32 = 4 687 500 Hz; 4 687 500 / 73 = 64 212.33 -> 64 212 ticks,
//   TBPRD = 64 211 (0xFAD3); f = 4 687 500 / 64 212 = 73.00037 Hz; 0.2133 us per tick.
//   CMPA(1500 us) = 1500 * 4.6875 = 7031.25 -> 7031; CMPA(1000) = 4687.5 -> 4688 (half up);
//   CMPA(2000) = 9375 exactly.
TEST(YawPwmTiming, SeventyThreeHertzFromSysclkout150MHz) {
  PwmTiming t;
  ASSERT_EQ(compute_pwm_timing(150000000u, 73.0f, &t), core::Status::kOk);
  EXPECT_EQ(t.hspclkdiv_code, 0u);
  EXPECT_EQ(t.clkdiv_code, 5u);
  EXPECT_EQ(t.divisor, 32u);
  EXPECT_EQ(t.tbclk_hz, 4687500u);
  EXPECT_EQ(t.tbprd, 64211u);
  EXPECT_EQ(t.tbprd, 0xFAD3u);
  EXPECT_NEAR(t.actual_frequency_hz, 73.00037, 1e-4);
  EXPECT_EQ(pulse_to_cmpa(t, 1500.0f), 7031u);
  EXPECT_EQ(pulse_to_cmpa(t, 1000.0f), 4688u);
  EXPECT_EQ(pulse_to_cmpa(t, 2000.0f), 9375u);
  EXPECT_NEAR(cmpa_to_pulse_us(t, 7031u), 1499.9467, 1e-3);

  const hal::EpwmSetup s = make_epwm_setup(t, 1500u);
  EXPECT_EQ(s.tbprd, 64211u);
  EXPECT_EQ(s.cmpa, 7031u);
  EXPECT_EQ(s.hspclkdiv_code, 0u);
  EXPECT_EQ(s.clkdiv_code, 5u);
  EXPECT_EQ(s.tbclk_hz, 4687500u);
}

// 50 Hz: D >= 150e6 / (50 * 65536.5) = 45.78; the products 48 = 6x8 = 12x4 tie, the smaller
// HSPCLKDIV wins: /6 (code 3) x /8 (code 3). TBCLK = 3 125 000 Hz, 62 500 ticks, TBPRD 62 499.
// 400 Hz: D >= 5.72 -> 6 = /6 x /1: TBCLK 25 MHz, 62 500 ticks, TBPRD 62 499.
TEST(YawPwmTiming, OtherFrequenciesByHand) {
  PwmTiming t;
  ASSERT_EQ(compute_pwm_timing(150000000u, 50.0f, &t), core::Status::kOk);
  EXPECT_EQ(t.hspclkdiv_code, 3u);
  EXPECT_EQ(t.clkdiv_code, 3u);
  EXPECT_EQ(t.tbclk_hz, 3125000u);
  EXPECT_EQ(t.tbprd, 62499u);
  ASSERT_EQ(compute_pwm_timing(150000000u, 400.0f, &t), core::Status::kOk);
  EXPECT_EQ(t.hspclkdiv_code, 3u);
  EXPECT_EQ(t.clkdiv_code, 0u);
  EXPECT_EQ(t.tbclk_hz, 25000000u);
  EXPECT_EQ(t.tbprd, 62499u);
}

TEST(YawPwmTiming, RejectsImpossibleInputs) {
  PwmTiming t;
  EXPECT_EQ(compute_pwm_timing(150000000u, 0.0f, &t), core::Status::kInvalidArgument);
  EXPECT_EQ(compute_pwm_timing(150000000u, NAN, &t), core::Status::kInvalidArgument);
  // 0.5 Hz needs a divisor of 4578 > 14 * 128 = 1792.
  EXPECT_EQ(compute_pwm_timing(150000000u, 0.5f, &t), core::Status::kInvalidArgument);
  EXPECT_EQ(compute_pwm_timing(0u, 73.0f, &t), core::Status::kInvalidArgument);
  EXPECT_EQ(compute_pwm_timing(150000000u, 73.0f, nullptr), core::Status::kInvalidArgument);
}

// Reference: every (HSPCLKDIV, CLKDIV) pair, in integer arithmetic where possible.
struct Reference {
  int hsp_code = -1;
  int clk_code = -1;
  long long divisor = 0;
  long long tbprd = 0;
};
Reference reference_timing(uint32_t sysclk, double f) {
  static const int hsp[8] = {1, 2, 4, 6, 8, 10, 12, 14};
  Reference best;
  for (int h = 0; h < 8; ++h) {
    for (int c = 0; c < 8; ++c) {
      const long long d = static_cast<long long>(hsp[h]) * (1LL << c);
      const double ticks =
          std::floor(static_cast<double>(sysclk) / static_cast<double>(d) / f + 0.5);
      if (ticks - 1.0 > 65535.0 || ticks < 2.0) continue;
      // finest resolution = smallest divisor; then smaller HSPCLKDIV
      if (best.hsp_code < 0 || d < best.divisor || (d == best.divisor && h < best.hsp_code)) {
        best = Reference{h, c, d, static_cast<long long>(ticks) - 1};
      }
    }
  }
  return best;
}

TEST(YawPwmTiming, MatchesBruteForceReferenceFrom40To450Hz) {
  // PwmConfig accepts the thesis's 50-450 Hz (5.3.3); the time base is checked wider.
  int checked = 0;
  for (int tenth = 400; tenth <= 4500; tenth += 7) {
    const float f = static_cast<float>(tenth) / 10.0f;
    PwmTiming t;
    ASSERT_EQ(compute_pwm_timing(150000000u, f, &t), core::Status::kOk) << f;
    const Reference r = reference_timing(150000000u, static_cast<double>(f));
    ASSERT_GE(r.hsp_code, 0);
    EXPECT_EQ(t.hspclkdiv_code, r.hsp_code) << f;
    EXPECT_EQ(t.clkdiv_code, r.clk_code) << f;
    EXPECT_EQ(t.tbprd, r.tbprd) << f;
    // the period error is below one tick
    const double period_s = (t.tbprd + 1.0) / t.tbclk_exact_hz;
    EXPECT_LT(std::fabs(period_s - 1.0 / f), 1.0 / t.tbclk_exact_hz) << f;
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

TEST(YawPwmTiming, CmpaMatchesIntegerReferenceForEveryMicrosecond) {
  PwmTiming t;
  ASSERT_EQ(compute_pwm_timing(150000000u, 73.0f, &t), core::Status::kOk);
  for (long long pulse = 1000; pulse <= 2000; ++pulse) {
    const long long reference = (pulse * 4687500LL + 500000LL) / 1000000LL;  // round half up
    const uint16_t cmpa = pulse_to_cmpa(t, static_cast<float>(pulse));
    ASSERT_EQ(cmpa, reference) << pulse;
    // and the pulse is recovered to within half a tick (0.107 us): whole us are exact
    EXPECT_EQ(std::lround(cmpa_to_pulse_us(t, cmpa)), pulse);
  }
  EXPECT_EQ(pulse_to_cmpa(t, 1.0e9f), t.tbprd);  // never beyond the period
  EXPECT_EQ(pulse_to_cmpa(t, NAN), 0u);
}

// gain 500 us/rad, dead band 0.01 rad, clamp [1000, 2000], neutral 1500:
//   yaw 0.5 -> 1500 + 500 * 0.49 = 1745; yaw -0.5 -> 1255; yaw 0.01 -> 1500 (dead band);
//   yaw 0.03 -> 1500 + 500 * 0.02 = 1510; yaw 2 -> 1500 + 995 -> clamped 2000; yaw -2 -> 1000.
TEST(YawToPulse, GainDeadBandAndClampByHand) {
  PwmConfig c;
  EXPECT_EQ(yaw_to_pulse_us(c, 0.0f), 1500u);
  EXPECT_EQ(yaw_to_pulse_us(c, 0.5f), 1745u);
  EXPECT_EQ(yaw_to_pulse_us(c, -0.5f), 1255u);
  EXPECT_EQ(yaw_to_pulse_us(c, 0.01f), 1500u);
  EXPECT_EQ(yaw_to_pulse_us(c, -0.01f), 1500u);
  EXPECT_EQ(yaw_to_pulse_us(c, 0.03f), 1510u);
  EXPECT_EQ(yaw_to_pulse_us(c, 2.0f), 2000u);
  EXPECT_EQ(yaw_to_pulse_us(c, -2.0f), 1000u);
  EXPECT_EQ(yaw_to_pulse_us(c, NAN), 1500u);
  EXPECT_EQ(yaw_to_pulse_us(c, INFINITY), 1500u);
  c.pulse_min_us = 1200;
  c.pulse_max_us = 1800;
  EXPECT_EQ(yaw_to_pulse_us(c, 2.0f), 1800u);
  EXPECT_EQ(yaw_to_pulse_us(c, -2.0f), 1200u);
  c = PwmConfig();
  c.gain_us_per_rad = -400.0f;  // a reversed channel: 0.5 rad -> 1500 - 400 * 0.49 = 1304
  EXPECT_EQ(yaw_to_pulse_us(c, 0.5f), 1304u);
}

TEST(YawToPulse, MatchesReferenceOverTheRangeAndIsMonotonic) {
  PwmConfig c;
  c.gain_us_per_rad = 350.0f;
  c.dead_band_rad = 0.05f;
  long previous = 0;
  for (int i = -3000; i <= 3000; ++i) {
    const double yaw = i * 0.001;
    double ref = 1500.0;
    if (std::fabs(yaw) > 0.05) ref = 1500.0 + 350.0 * (yaw - std::copysign(0.05, yaw));
    ref = std::min(2000.0, std::max(1000.0, ref));
    const long expected = std::lround(ref);
    const long got = yaw_to_pulse_us(c, static_cast<float>(yaw));
    ASSERT_LE(std::labs(got - expected), 1) << yaw;  // float vs double rounding at .5
    ASSERT_GE(got, previous) << yaw;
    previous = got;
  }
}

TEST(PwmConfigValidate, NamesTheField) {
  PwmConfig c;
  EXPECT_TRUE(c.validate().is_ok());
  c.neutral_us = 2100;
  EXPECT_STREQ(c.validate().field, "pwm.neutral_us");
  c = PwmConfig();
  c.pulse_min_us = 900;
  EXPECT_STREQ(c.validate().field, "pwm.pulse_min_us");
  c = PwmConfig();
  c.pulse_max_us = 2001;
  EXPECT_STREQ(c.validate().field, "pwm.pulse_max_us");
  c = PwmConfig();
  c.frequency_hz = 20.0f;
  EXPECT_STREQ(c.validate().field, "pwm.frequency_hz");
  // The thesis's range (5.3.3): 50-450 Hz, both ends included.
  for (const float f : {50.0f, 73.0f, 450.0f}) {
    c.frequency_hz = f;
    EXPECT_TRUE(c.validate().is_ok()) << f;
  }
  for (const float f : {49.9f, 450.1f, 40.0f}) {
    c.frequency_hz = f;
    EXPECT_STREQ(c.validate().field, "pwm.frequency_hz") << f;
    EXPECT_STREQ(c.validate().reason, "must be in [50, 450] Hz") << f;
  }
  c = PwmConfig();
  c.dead_band_rad = -0.1f;
  EXPECT_STREQ(c.validate().field, "pwm.dead_band_rad");
  c = PwmConfig();
  c.gain_us_per_rad = NAN;
  EXPECT_STREQ(c.validate().field, "pwm.gain_us_per_rad");
  c = PwmConfig();
  c.sysclkout_hz = 100;
  EXPECT_STREQ(c.validate().field, "pwm.sysclkout_hz");
}

}  // namespace
}  // namespace firmware
}  // namespace pasillo
