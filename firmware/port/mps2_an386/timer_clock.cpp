// The free-running clock and the tick timer (see timer_clock.hpp).
#include "firmware/port/mps2_an386/timer_clock.hpp"

#include "firmware/port/mps2_an386/mps2_regs.hpp"

namespace pasillo {
namespace mps2 {

void TimerClock::init() {
  TimerRegs& t = timer(1);
  t.ctrl = 0u;
  t.reload = 0xFFFFFFFFu;
  t.value = 0xFFFFFFFFu;
  last_raw_ = 0xFFFFFFFFu;
  total_ = 0u;
  t.ctrl = kTimerCtrlEnable;
}

uint32_t TimerClock::raw() {
  return timer(1).value;
}

uint64_t TimerClock::ticks() {
  const uint32_t key = irq_save();
  const uint32_t now = raw();
  total_ += static_cast<uint32_t>(last_raw_ - now);  // down counter: elapsed modulo 2^32
  last_raw_ = now;
  const uint64_t t = total_;
  irq_restore(key);
  return t;
}

void start_tick_timer(uint32_t period_us) {
  TimerRegs& t = timer(0);
  t.ctrl = 0u;
  t.reload = period_us * TimerClock::kTicksPerUs - 1u;
  t.value = period_us * TimerClock::kTicksPerUs - 1u;
  t.intstatus = 1u;
  t.ctrl = kTimerCtrlEnable | kTimerCtrlIrq;
  enable_irq(kIrqTimer0);
}

void acknowledge_tick_timer() {
  timer(0).intstatus = 1u;
}

}  // namespace mps2
}  // namespace pasillo
