// The yaw channel in pasillo-sim: CMPA to pulse with the firmware's 73 Hz time
// base (golden values of tests/firmware/test_app_companion.cpp), and the
// firmware app's set-points flying the vehicle through PulseEpwm exactly as a
// reference Vehicle flown with yaw_to_pulse_us' pulse.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "firmware/app/app.hpp"
#include "sim/pulse_epwm.hpp"
#include "tests/firmware/fake_hal.hpp"
#include "tests/firmware/link_frames.hpp"

namespace pasillo {
namespace sim {
namespace {

firmware::PwmTiming timing_73hz() {
  firmware::PwmTiming t{};
  EXPECT_EQ(firmware::compute_pwm_timing(150000000u, 73.0f, &t), core::Status::kOk);
  return t;
}

TEST(PulseEpwm, CmpaBecomesThePulseOfTheTimeBase) {
  const firmware::PwmTiming t = timing_73hz();
  PulseEpwm pwm(t, 1500.0);
  EXPECT_FALSE(pwm.configured());
  pwm.configure(firmware::make_epwm_setup(t, 1500));
  EXPECT_TRUE(pwm.configured());
  EXPECT_EQ(pwm.period_mismatches(), 0u);
  EXPECT_EQ(pwm.cmpa(), 7031u);  // 1500 us * 4.6875 ticks/us
  EXPECT_NEAR(pwm.pulse_us(), 1499.95, 0.01);
  pwm.set_compare_a(8180u);  // the firmware's CMPA for 1745 us
  EXPECT_NEAR(pwm.pulse_us(), 8180.0 / 4.6875, 1e-9);
  EXPECT_NEAR(pwm.pulse_us(), 1745.0, 0.11);  // within half a tick (0.107 us)
  firmware::hal::EpwmSetup other = firmware::make_epwm_setup(t, 1500);
  other.tbprd = static_cast<uint16_t>(other.tbprd - 1);
  pwm.configure(other);
  EXPECT_EQ(pwm.period_mismatches(), 1u);
}

// The firmware app (companion mode, fake clock and link) driving PwmDrivenVehicle.
class FirmwareFliesTheVehicle : public ::testing::Test {
 protected:
  void SetUp() override {
    timing_ = timing_73hz();
    pwm_ = std::make_unique<PulseEpwm>(timing_, 1500.0);
    hal_ = firmware::hal::Hal{&clock_, &link_, nullptr, pwm_.get(), nullptr, nullptr, nullptr};
    app_ = std::make_unique<firmware::App>(config_, hal_);
    ASSERT_TRUE(app_->start().is_ok());
    vehicle_config_.drift_sigma_m_s = 0.0;
  }
  void send_setpoint(float yaw_rad) {
    link_.inject(firmware::test::frame_message(firmware::test::make_setpoint(yaw_rad), false));
  }
  firmware::test::FakeClock clock_;
  firmware::test::FakeSci link_;
  firmware::PwmTiming timing_{};
  std::unique_ptr<PulseEpwm> pwm_;
  firmware::hal::Hal hal_{};
  firmware::FirmwareConfig config_;
  std::unique_ptr<firmware::App> app_;
  sim::VehicleConfig vehicle_config_;
};

TEST_F(FirmwareFliesTheVehicle, SetpointsTurnItAsTheReferencePulseWould) {
  sim::Vehicle vehicle(vehicle_config_, sim::Pose{0.0, 0.0, 0.0}, 3);
  sim::Vehicle reference(vehicle_config_, sim::Pose{0.0, 0.0, 0.0}, 3);
  PwmDrivenVehicle driven(*pwm_, vehicle);
  EXPECT_NEAR(pwm_->pulse_us(), 1500.0, 0.06);  // neutral after start()

  // 2 s of left set-points every 100 ms, then 2 s of right ones; 10 ms vehicle steps.
  for (int phase = 0; phase < 2; ++phase) {
    const float yaw = phase == 0 ? 0.4f : -0.3f;
    const double expected_pulse = firmware::yaw_to_pulse_us(config_.pwm, yaw);
    for (int k = 0; k < 200; ++k) {
      if (k % 10 == 0) send_setpoint(yaw);
      clock_.advance_ms(10);
      app_->step();
      // The pulse the ePWM really makes: whole-tick CMPA, within half a tick.
      ASSERT_NEAR(pwm_->pulse_us(), expected_pulse, 0.11) << "phase " << phase << " k " << k;
      driven.step(0.01);
      reference.step(
          firmware::cmpa_to_pulse_us(
              timing_, firmware::pulse_to_cmpa(timing_, static_cast<float>(expected_pulse))),
          0.01);
      ASSERT_DOUBLE_EQ(driven.state().pose.yaw, reference.state().pose.yaw);
    }
    if (phase == 0) {
      // 0.4 rad -> 1695 us -> 0.39 * 1.5 rad/s once the 0.2 s lag settles: turned left.
      EXPECT_NEAR(vehicle.state().yaw_rate_rad_s, vehicle.commanded_rate(1695.0), 0.01);
      EXPECT_GT(vehicle.state().pose.yaw, 0.9);
      EXPECT_GT(vehicle.state().pose.y, 0.1);
    }
  }
  EXPECT_LT(vehicle.state().yaw_rate_rad_s, 0.0);  // now turning right
  EXPECT_NEAR(vehicle.state().pose.x, reference.state().pose.x, 1e-12);
  EXPECT_NEAR(vehicle.state().pose.y, reference.state().pose.y, 1e-12);
}

TEST_F(FirmwareFliesTheVehicle, NoSetpointsForTheFailsafeTimeGiveNeutralAndAStraightLine) {
  sim::Vehicle vehicle(vehicle_config_, sim::Pose{0.0, 0.0, 0.2}, 3);
  PwmDrivenVehicle driven(*pwm_, vehicle);
  send_setpoint(0.8f);
  clock_.advance_ms(10);
  app_->step();
  EXPECT_GT(pwm_->pulse_us(), 1800.0);
  clock_.advance_ms(301);  // failsafe.timeout_ms = 300
  app_->step();
  EXPECT_NEAR(pwm_->pulse_us(), 1500.0, 0.06);
  for (int k = 0; k < 300; ++k) driven.step(0.01);  // the lag dies out
  const double yaw = vehicle.state().pose.yaw;
  EXPECT_NEAR(vehicle.commanded_rate(pwm_->pulse_us()), 0.0, 1e-3);
  for (int k = 0; k < 100; ++k) driven.step(0.01);
  EXPECT_NEAR(vehicle.state().pose.yaw, yaw, 1e-3);
}

}  // namespace
}  // namespace sim
}  // namespace pasillo
