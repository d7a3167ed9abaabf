// hal::Clock on CMSDK timer1 running free at PCLK (25 MHz, wraps every
// 171.8 s), extended to 64 bits by every read and by the 1 ms tick; also the
// raw counter for cost measurements (one tick = 40 ns of virtual time).
#ifndef PASILLO_FIRMWARE_PORT_MPS2_AN386_TIMER_CLOCK_HPP
#define PASILLO_FIRMWARE_PORT_MPS2_AN386_TIMER_CLOCK_HPP

#include <stdint.h>

#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace mps2 {

class TimerClock final : public firmware::hal::Clock {
 public:
  /// Starts timer1 free running from 0xFFFFFFFF (no interrupt).
  void init();
  uint32_t now_us() override { return static_cast<uint32_t>(ticks() / kTicksPerUs); }
  uint32_t now_ms() override { return static_cast<uint32_t>(ticks() / (kTicksPerUs * 1000u)); }
  /// PCLK ticks since init() (interrupt safe) [1/25 us].
  uint64_t ticks();
  /// The raw down-counting value, for a start/stop difference.
  static uint32_t raw();

  static constexpr uint32_t kTicksPerUs = 25u;

 private:
  uint64_t total_ = 0u;
  uint32_t last_raw_ = 0xFFFFFFFFu;
};

/// CMSDK timer0 as the 1 ms tick (the SYS/BIOS Clock tick on the F28335).
void start_tick_timer(uint32_t period_us);
/// Clears timer0's interrupt (first thing in its handler).
void acknowledge_tick_timer();

}  // namespace mps2
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_MPS2_AN386_TIMER_CLOCK_HPP
