// What the firmware tells the debug UART (UART2), one line each:
//   boot mode=companion|standalone tbclk_hz= tbprd= trip_age_ms= timeout_ms=
//   calibration instructions= ticks= ns=                        (a timed loop, at boot)
//   pwm t_us= pulse_us= cmpa= failsafe=0|1 age_ms= trips=      (every change of CMPA,
//                                   the failsafe flag or the trip count: a trip on a pulse
//                                   that was neutral already is reported too)
//   scan n= decode_ticks= nav_ticks= total_ns= irqs=            (each navigated scan)
//   stat t_us= scans= navigated= good= bad= trips= pulse_us= laser_state= laser_holds=
//        laser_rx=
//                                                               (every second)
// t_us is the board clock (virtual time in qemu); one timer tick is 40 ns, so
// total_ns under `qemu -icount shift=0` is the instruction count of decode
// (raw -> metres -> median filter) + navigation (axis + ND + yaw + PWM).
#ifndef PASILLO_FIRMWARE_PORT_MPS2_AN386_DEBUG_REPORT_HPP
#define PASILLO_FIRMWARE_PORT_MPS2_AN386_DEBUG_REPORT_HPP

#include <stdint.h>

#include "core/common/status.hpp"
#include "firmware/app/app.hpp"
#include "firmware/port/mps2_an386/cmsdk_uart.hpp"
#include "firmware/port/mps2_an386/reported_pwm.hpp"
#include "firmware/port/mps2_an386/timer_clock.hpp"

namespace pasillo {
namespace mps2 {

class DebugReport {
 public:
  DebugReport(firmware::App* app, ReportedPwm* pwm, TimerClock* clock, const CmsdkUart* laser,
              CmsdkUart* out)
      : app_(app), pwm_(pwm), clock_(clock), laser_(laser), out_(out) {}
  void boot();
  void boot_failed(const core::ConfigCheck& check);
  /// A "pwm" line when CMPA, the failsafe flag or the trip count changed since the last one.
  void pulse_if_changed();
  /// Costs of the decode and navigation activations of one scan [timer ticks].
  void decode_cost(uint32_t ticks, uint32_t irqs);
  void navigation_cost(uint32_t ticks, uint32_t irqs);
  /// A "stat" line once a second.
  void every_second();

 private:
  firmware::App* app_;
  ReportedPwm* pwm_;
  TimerClock* clock_;
  const CmsdkUart* laser_;
  CmsdkUart* out_;
  uint32_t reported_changes_ = 0u;
  bool reported_failsafe_ = false;
  uint32_t reported_trips_ = 0u;
  uint32_t decode_ticks_ = 0u;
  uint32_t decode_irqs_ = 0u;
  uint32_t scans_ = 0u;
  uint32_t last_stat_ms_ = 0u;
};

}  // namespace mps2
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_MPS2_AN386_DEBUG_REPORT_HPP
