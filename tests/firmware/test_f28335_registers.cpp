// The F28335 port's register values, worked out by hand from SPRUG04/SPRUFZ5.
#include <gtest/gtest.h>

#include "firmware/app/yaw_pwm.hpp"
#include "firmware/port/f28335/register_values.hpp"

namespace pasillo {
namespace {

// 73 Hz set-up (test_yaw_pwm.cpp): HSPCLKDIV code 0, CLKDIV code 5, TBPRD 64211, CMPA 7031.
//   TBCTL = FREE_SOFT 11 (0xC000) | CLKDIV 101 << 10 (0x1400) | HSPCLKDIV 000 << 7
//         | SYNCOSEL 11 << 4 (0x0030) | PRDLD 0 (shadow) | PHSEN 0 | CTRMODE 00 (up) = 0xD430.
//   CMPCTL = 0 (CMPA shadowed, loaded at CTR = 0).
//   AQCTLA = CAU clear (01 << 4 = 0x0010) | ZRO set (10 = 0x0002) = 0x0012: high from 0 to CMPA.
TEST(F28335Registers, EpwmFor73Hz) {
  firmware::PwmTiming t;
  ASSERT_EQ(firmware::compute_pwm_timing(150000000u, 73.0f, &t), core::Status::kOk);
  const f28335::EpwmRegisterValues v =
      f28335::epwm_register_values(firmware::make_epwm_setup(t, 1500));
  EXPECT_EQ(v.tbctl, 0xD430u);
  EXPECT_EQ(v.tbprd, 64211u);
  EXPECT_EQ(v.cmpctl, 0x0000u);
  EXPECT_EQ(v.aqctla, 0x0012u);
  EXPECT_EQ(v.cmpa, 7031u);
}

// 50 Hz: HSPCLKDIV code 3 (/6) << 7 = 0x0180, CLKDIV code 3 (/8) << 10 = 0x0C00:
//   TBCTL = 0xC000 | 0x0C00 | 0x0180 | 0x0030 = 0xCDB0.
TEST(F28335Registers, EpwmFor50Hz) {
  firmware::PwmTiming t;
  ASSERT_EQ(firmware::compute_pwm_timing(150000000u, 50.0f, &t), core::Status::kOk);
  EXPECT_EQ(f28335::epwm_register_values(firmware::make_epwm_setup(t, 1500)).tbctl, 0xCDB0u);
}

// LSPCLK = 150 MHz / 4 = 37.5 MHz. 115200: 37.5e6 / (8 * 115200) = 40.69 -> 41 -> BRR 40 (0x28),
// actual 37.5e6 / 328 = 114329 bit/s (-0.76 %). 19200: 244.14 -> 244 -> BRR 243, 19211 bit/s.
// 9600: 488.28 -> 488 -> BRR 487 (0x01E7: SCIHBAUD 0x01, SCILBAUD 0xE7), 9605 bit/s.
TEST(F28335Registers, SciBaudRegister) {
  f28335::SciBaud b;
  ASSERT_TRUE(f28335::sci_baud(37500000u, 115200u, &b));
  EXPECT_EQ(b.brr, 40u);
  EXPECT_EQ(b.actual_baud, 114329u);
  ASSERT_TRUE(f28335::sci_baud(37500000u, 19200u, &b));
  EXPECT_EQ(b.brr, 243u);
  EXPECT_EQ(b.actual_baud, 19211u);
  ASSERT_TRUE(f28335::sci_baud(37500000u, 9600u, &b));
  EXPECT_EQ(b.brr, 0x01E7u);
  EXPECT_EQ(b.actual_baud, 9605u);
  EXPECT_FALSE(f28335::sci_baud(37500000u, 0u, &b));
  EXPECT_FALSE(f28335::sci_baud(37500000u, 5000000u, &b));  // ratio < 2
}

}  // namespace
}  // namespace pasillo
