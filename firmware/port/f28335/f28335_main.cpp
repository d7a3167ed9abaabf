// F28335 entry point: board set-up, the App as a static, the four SYS/BIOS
// tasks with the deadline-monotonic priorities of the app's task set
// (firmware/app/task_set.hpp), the SCI receive interrupts and the clocks that
// release the periodic work, then BIOS_start().
//   Laser reception (4): 10 ms clock; the SCI-B RX interrupt only fills the ring
//   XBee (3):            10 ms clock (link, failsafe, 5 Hz telemetry); SCI-C RX
//                        interrupt only fills the ring
//   Decode (2):          posted by the app when a scan frame is complete
//   Navigation (1):      posted by the app when a filtered scan is ready
// The receive interrupts post nothing, so every task has the period or minimum
// inter-arrival time that the response-time analysis (docs/RTA.md) assumes.
#include "firmware/app/app.hpp"
#include "firmware/port/f28335/bios_shim.hpp"
#include "firmware/port/f28335/f28335_hal.hpp"

namespace {

using pasillo::firmware::App;
using pasillo::firmware::FirmwareConfig;
namespace f28335 = pasillo::f28335;
namespace hal = pasillo::firmware::hal;

const uint32_t kSysclkoutHz = 150000000u;
const uint32_t kLspclkHz = kSysclkoutHz / 4u;  // LOSPCP reset value 2: SYSCLKOUT / 4
const uint32_t kLaserBaud = 19200u;  // URG-04LX power-on rate; the app switches it with SS
const uint32_t kXbeeBaud = 115200u;

f28335::Sci g_laser_sci(f28335::scib());
f28335::Sci g_xbee_sci(f28335::scic());
f28335::Epwm g_yaw_pwm(f28335::epwm1());
f28335::TimerClock g_clock(f28335::cpu_timer1());
f28335::BiosGate g_gate;
f28335::BiosSemaphore g_laser_wake;
f28335::BiosSemaphore g_decode_wake;
f28335::BiosSemaphore g_navigation_wake;
f28335::BiosSemaphore g_xbee_wake;

FirmwareConfig make_config() {
  FirmwareConfig c;
#if defined(PASILLO_FIRMWARE_STANDALONE)
  c.mode = pasillo::core::link::FirmwareMode::kStandalone;
  c.laser.autostart = true;
#endif
  return c;
}

const FirmwareConfig g_config = make_config();
const hal::Hal g_hal = {&g_clock, &g_xbee_sci,    &g_laser_sci,      &g_yaw_pwm,
                        &g_gate,  &g_decode_wake, &g_navigation_wake};
App g_app(g_config, g_hal);

void laser_task(UArg, UArg) {
  for (;;) {
    g_laser_wake.pend();
    g_app.laser_task();
  }
}
void decode_task(UArg, UArg) {
  for (;;) {
    g_decode_wake.pend();
    g_app.decode_task();
  }
}
void navigation_task(UArg, UArg) {
  for (;;) {
    g_navigation_wake.pend();
    g_app.navigation_task();
  }
}
void xbee_task(UArg, UArg) {
  for (;;) {
    g_xbee_wake.pend();
    g_app.xbee_task();
  }
}

void laser_rx_isr(UArg) {
  g_laser_sci.on_receive_interrupt();
}
void xbee_rx_isr(UArg) {
  g_xbee_sci.on_receive_interrupt();
}
void laser_tick(UArg) {
  g_laser_wake.post();
}
void xbee_tick(UArg) {
  g_xbee_wake.post();
}

void create_task(Task_FuncPtr fxn, Int priority, size_t stack_bytes) {
  Task_Params params;
  Task_Params_init(&params);
  params.priority = priority;
  params.stackSize = stack_bytes;
  Task_create(fxn, &params, 0);
}

void create_clock(Clock_FuncPtr fxn, UInt period_ticks) {
  Clock_Params params;
  Clock_Params_init(&params);
  params.period = period_ticks;
  params.startFlag = 1;
  Clock_create(fxn, period_ticks, &params, 0);
}

}  // namespace

int main() {
  f28335::init_board();
  g_clock.init(kSysclkoutHz);
  g_laser_sci.init(kLspclkHz, kLaserBaud);
  g_xbee_sci.init(kLspclkHz, kXbeeBaud);
  g_gate.create();
  g_laser_wake.create();
  g_decode_wake.create();
  g_navigation_wake.create();
  g_xbee_wake.create();
  if (!g_app.start().is_ok()) {
    for (;;) {
    }  // a bad built-in configuration: stay here (ePWM off, the autopilot sees no pulse)
  }
  f28335::start_time_bases();

  // Deadline-monotonic priorities from the app's task set; stacks in bytes (ND needs the most).
  const pasillo::firmware::TaskTiming* tasks = g_app.task_set().task;
  create_task(laser_task, tasks[pasillo::firmware::kLaserTask].priority, 1024u);
  create_task(xbee_task, tasks[pasillo::firmware::kXbeeTask].priority, 1536u);
  create_task(decode_task, tasks[pasillo::firmware::kDecodeTask].priority, 768u);
  create_task(navigation_task, tasks[pasillo::firmware::kNavigationTask].priority, 1536u);

  Hwi_Params hwi;
  Hwi_Params_init(&hwi);
  Hwi_create(PASILLO_INT_SCIRXINTB, laser_rx_isr, &hwi, 0);
  Hwi_create(PASILLO_INT_SCIRXINTC, xbee_rx_isr, &hwi, 0);
  // Clock tick = 1 ms (BIOS.clockTickPeriod default 1000 us).
  create_clock(laser_tick, pasillo::firmware::kLaserTaskPeriodMs);
  create_clock(xbee_tick, pasillo::firmware::kXbeeTaskPeriodMs);

  BIOS_start();
  return 0;
}
