// The calibration loop (see icount_calibration.hpp).
#include "firmware/port/mps2_an386/icount_calibration.hpp"

#include "firmware/port/mps2_an386/mps2_regs.hpp"
#include "firmware/port/mps2_an386/timer_clock.hpp"

namespace pasillo {
namespace mps2 {

uint32_t time_calibration_loop() {
  const uint32_t key = irq_save();
  uint32_t n = kCalibrationInstructions / 2u;
  const uint32_t start = TimerClock::raw();
  // subs + bne: two instructions per iteration.
  __asm volatile(
      "1: subs %0, %0, #1\n"
      "   bne 1b\n"
      : "+r"(n)
      :
      : "cc");
  const uint32_t ticks = start - TimerClock::raw();
  irq_restore(key);
  return ticks;
}

}  // namespace mps2
}  // namespace pasillo
