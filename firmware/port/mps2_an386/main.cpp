// mps2-an386 entry point: the App as a static on the board's UARTs (UART0:
// link to the gateway, UART1: the URG, UART2: debug), timer1 as the clock,
// timer0's 1 ms tick releasing the laser and xbee tasks every 10 ms as the
// SYS/BIOS clocks do on the F28335 (firmware/port/f28335/f28335_main.cpp),
// the tasks dispatched by priority (task_scheduler.hpp). The board has no
// PWM output: the yaw pulse is reported on the debug UART (debug_report.hpp).
#include "firmware/app/app.hpp"
#include "firmware/port/mps2_an386/cmsdk_uart.hpp"
#include "firmware/port/mps2_an386/debug_report.hpp"
#include "firmware/port/mps2_an386/reported_pwm.hpp"
#include "firmware/port/mps2_an386/task_scheduler.hpp"
#include "firmware/port/mps2_an386/timer_clock.hpp"
#include "firmware/port/mps2_an386/vectors.hpp"

namespace {

using pasillo::firmware::App;
using pasillo::firmware::FirmwareConfig;
namespace fw = pasillo::firmware;
namespace mps2 = pasillo::mps2;

const uint32_t kLaserBaud = 19200u;  // URG-04LX power-on rate; the app switches it with SS
const uint32_t kLinkBaud = 115200u;
const uint32_t kDebugBaud = 115200u;
const uint32_t kTickUs = 1000u;  // the SYS/BIOS Clock tick of the F28335 port
const uint32_t kTicksPerMs = 1000u / kTickUs;

mps2::TimerClock g_clock;
mps2::CmsdkUart g_link(0u);
mps2::CmsdkUart g_laser(1u);
mps2::CmsdkUart g_debug(2u);
mps2::ReportedPwm g_pwm(&g_clock);
mps2::TaskScheduler g_scheduler;
volatile uint32_t g_ticks = 0u;

// The config struct's defaults (deploy/config/firmware.yaml holds the same values, checked
// by test_firmware_config): the one source of truth, as in the F28335 port.
FirmwareConfig make_config() {
  FirmwareConfig c;
#if defined(PASILLO_FIRMWARE_STANDALONE)
  c.mode = pasillo::core::link::FirmwareMode::kStandalone;
  c.laser.autostart = true;
#endif
  return c;
}

const FirmwareConfig g_config = make_config();
const fw::hal::Hal g_hal = {&g_clock,
                            &g_link,
                            &g_laser,
                            &g_pwm,
                            nullptr,  // no gate: tasks run to completion, ISRs touch only rings
                            &g_scheduler.semaphore(fw::kDecodeTask),
                            &g_scheduler.semaphore(fw::kNavigationTask)};
App g_app(g_config, g_hal);
mps2::DebugReport g_report(&g_app, &g_pwm, &g_clock, &g_laser, &g_debug);

uint32_t interrupts_taken() {
  return g_ticks + g_link.interrupts() + g_laser.interrupts();
}

}  // namespace

extern "C" {
void uart0_rx_isr() {
  g_link.on_rx_interrupt();
}
void uart0_tx_isr() {
  g_link.on_tx_interrupt();
}
void uart1_rx_isr() {
  g_laser.on_rx_interrupt();
}
void uart1_tx_isr() {
  g_laser.on_tx_interrupt();
}
void uart2_rx_isr() {
  uint8_t ignored[16];
  g_debug.on_rx_interrupt();
  while (g_debug.read(ignored, sizeof ignored) != 0u) {
  }
}
void uart2_tx_isr() {
  g_debug.on_tx_interrupt();
}
void timer0_isr() {
  mps2::acknowledge_tick_timer();
  const uint32_t t = g_ticks + 1u;
  g_ticks = t;
  if (t % (fw::kLaserTaskPeriodMs * kTicksPerMs) == 0u) {
    g_scheduler.semaphore(fw::kLaserTask).post();
  }
  if (t % (fw::kXbeeTaskPeriodMs * kTicksPerMs) == 0u) g_scheduler.semaphore(fw::kXbeeTask).post();
  if (t % (1000u * kTicksPerMs) == 0u) g_clock.ticks();  // the 64-bit extension never misses a wrap
}
}

int main() {
  g_clock.init();
  g_debug.init(kDebugBaud);
  g_link.init(kLinkBaud);
  g_laser.init(kLaserBaud);
  const pasillo::core::ConfigCheck started = g_app.start();
  if (!started.is_ok()) {
    g_report.boot_failed(started);
    for (;;) __asm volatile("wfi");  // a bad built-in configuration: no pulse at all
  }
  g_scheduler.set_priorities(g_app.task_set());
  g_report.boot();
  mps2::start_tick_timer(kTickUs);
  for (;;) {
    const fw::TaskId id = g_scheduler.take_next();
    switch (id) {
      case fw::kLaserTask: g_app.laser_task(); break;
      case fw::kXbeeTask:
        g_app.xbee_task();
        g_report.every_second();
        break;
      case fw::kDecodeTask: {
        const uint32_t irqs = interrupts_taken();
        const uint32_t start = mps2::TimerClock::raw();
        if (g_app.decode_task()) {
          g_report.decode_cost(start - mps2::TimerClock::raw(), interrupts_taken() - irqs);
        }
        break;
      }
      case fw::kNavigationTask: {
        const uint32_t irqs = interrupts_taken();
        const uint32_t start = mps2::TimerClock::raw();
        if (g_app.navigation_task()) {
          g_report.navigation_cost(start - mps2::TimerClock::raw(), interrupts_taken() - irqs);
        }
        break;
      }
      default: g_scheduler.wait_for_interrupt(); break;
    }
    g_report.pulse_if_changed();
  }
}
