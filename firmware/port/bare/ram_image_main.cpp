// The smallest freestanding image of the app and core, for the static RAM
// report (scripts/firmware_ram_report.sh): a stub HAL over volatile
// "registers", the App as a static, main() running the tasks forever.
#include <stddef.h>
#include <stdint.h>

#include "firmware/app/app.hpp"

namespace {

using namespace pasillo::firmware;

volatile uint32_t g_timer_us;
volatile uint16_t g_cmpa;
volatile uint8_t g_sci_data;

class StubClock : public hal::Clock {
 public:
  uint32_t now_us() { return g_timer_us; }
  uint32_t now_ms() { return g_timer_us / 1000u; }
};

class StubSci : public hal::SciPort {
 public:
  size_t read(uint8_t* out, size_t capacity) {
    if (capacity == 0u || g_sci_data == 0u) return 0u;
    out[0] = g_sci_data;
    return 1u;
  }
  size_t write(const uint8_t* data, size_t n) {
    for (size_t i = 0; i < n; ++i) g_sci_data = data[i];
    return n;
  }
};

class StubPwm : public hal::Epwm {
 public:
  void configure(const hal::EpwmSetup& setup) { g_cmpa = setup.cmpa; }
  void set_compare_a(uint16_t cmpa) { g_cmpa = cmpa; }
};

StubClock g_clock;
StubSci g_link;
StubSci g_laser;
StubPwm g_pwm;
const hal::Hal g_hal = {&g_clock, &g_link, &g_laser, &g_pwm, 0, 0, 0};
App g_app(FirmwareConfig(), g_hal);

}  // namespace

// Abstract HAL classes put this in their vtables; a trap, as the TI runtime does.
extern "C" void __cxa_pure_virtual() {
  for (;;) {
  }
}

int main() {
  if (!g_app.start().is_ok()) return 1;
  for (;;) g_app.step();
}
