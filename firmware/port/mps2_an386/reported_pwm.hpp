// The yaw ePWM of a board without a PWM output (the AN386 has none): it keeps
// the time base and CMPA the app programs, and the time of the last change,
// for main's reporter to send on the debug UART as the pulse width.
#ifndef PASILLO_FIRMWARE_PORT_MPS2_AN386_REPORTED_PWM_HPP
#define PASILLO_FIRMWARE_PORT_MPS2_AN386_REPORTED_PWM_HPP

#include <stdint.h>

#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace mps2 {

class ReportedPwm final : public firmware::hal::Epwm {
 public:
  explicit ReportedPwm(firmware::hal::Clock* clock) : clock_(clock) {}
  void configure(const firmware::hal::EpwmSetup& setup) override {
    tbclk_hz_ = setup.tbclk_hz;
    set_compare_a(setup.cmpa);
  }
  void set_compare_a(uint16_t cmpa) override {
    if (cmpa == cmpa_ && changes_ != 0u) return;
    cmpa_ = cmpa;
    changed_us_ = clock_->now_us();
    ++changes_;
  }
  uint16_t cmpa() const { return cmpa_; }
  /// CMPA as a pulse width, rounded [us].
  uint32_t pulse_us() const {
    return tbclk_hz_ == 0u
               ? 0u
               : static_cast<uint32_t>((static_cast<uint64_t>(cmpa_) * 1000000u + tbclk_hz_ / 2u) /
                                       tbclk_hz_);
  }
  /// When CMPA last changed [us of the board clock].
  uint32_t changed_us() const { return changed_us_; }
  /// Number of CMPA changes (a reporter sends a line when it moves).
  uint32_t changes() const { return changes_; }

 private:
  firmware::hal::Clock* clock_;
  uint32_t tbclk_hz_ = 0u;
  uint16_t cmpa_ = 0u;
  uint32_t changed_us_ = 0u;
  uint32_t changes_ = 0u;
};

}  // namespace mps2
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_MPS2_AN386_REPORTED_PWM_HPP
