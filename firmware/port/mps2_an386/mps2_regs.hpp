// The MPS2 AN386 (Cortex-M4F) as qemu-system-arm's mps2-an386 emulates it
// (qemu hw/arm/mps2.c, hw/char/cmsdk-apb-uart.c, hw/timer/cmsdk-apb-timer.c):
// the CMSDK APB UARTs and timers this port uses, their IRQ lines and the
// Cortex-M system registers (NVIC, SCB CPACR).
#ifndef PASILLO_FIRMWARE_PORT_MPS2_AN386_MPS2_REGS_HPP
#define PASILLO_FIRMWARE_PORT_MPS2_AN386_MPS2_REGS_HPP

#include <stdint.h>

namespace pasillo {
namespace mps2 {

/// Peripheral clock of the CMSDK UARTs and timers (qemu's SYSCLK_FRQ) [Hz].
constexpr uint32_t kPclkHz = 25000000u;

/// CMSDK APB UART (ARM DDI0479C 4.3).
struct UartRegs {
  volatile uint32_t data;       ///< 0x00 RX/TX byte
  volatile uint32_t state;      ///< 0x04 bit0 TX full, bit1 RX full, bits 2/3 overruns (W1C)
  volatile uint32_t ctrl;       ///< 0x08 enables, see kUartCtrl*
  volatile uint32_t intstatus;  ///< 0x0C read: status; write 1: clear
  volatile uint32_t bauddiv;    ///< 0x10 PCLK / baud, >= 16
};
constexpr uint32_t kUartStateTxFull = 1u << 0;
constexpr uint32_t kUartStateRxFull = 1u << 1;
constexpr uint32_t kUartCtrlTxEnable = 1u << 0;
constexpr uint32_t kUartCtrlRxEnable = 1u << 1;
constexpr uint32_t kUartCtrlTxIrq = 1u << 2;
constexpr uint32_t kUartCtrlRxIrq = 1u << 3;
constexpr uint32_t kUartIntTx = 1u << 0;
constexpr uint32_t kUartIntRx = 1u << 1;

/// CMSDK APB timer (ARM DDI0479C 4.4): 32-bit down counter at PCLK.
struct TimerRegs {
  volatile uint32_t ctrl;       ///< 0x00 bit0 enable, bit3 interrupt enable
  volatile uint32_t value;      ///< 0x04 current count
  volatile uint32_t reload;     ///< 0x08 loaded at zero
  volatile uint32_t intstatus;  ///< 0x0C read: status; write 1: clear
};
constexpr uint32_t kTimerCtrlEnable = 1u << 0;
constexpr uint32_t kTimerCtrlIrq = 1u << 3;

/// UART n's registers (UART0..2 at 0x40004000 + n * 0x1000).
inline UartRegs& uart(uint32_t n) {
  return *reinterpret_cast<UartRegs*>(0x40004000u + n * 0x1000u);
}
/// Timer n's registers (timer0 0x40000000, timer1 0x40001000).
inline TimerRegs& timer(uint32_t n) {
  return *reinterpret_cast<TimerRegs*>(0x40000000u + n * 0x1000u);
}

/// External interrupt numbers (NVIC lines, vector index - 16).
constexpr uint32_t irq_uart_rx(uint32_t n) {
  return 2u * n;
}
constexpr uint32_t irq_uart_tx(uint32_t n) {
  return 2u * n + 1u;
}
constexpr uint32_t kIrqTimer0 = 8u;
constexpr uint32_t kIrqTimer1 = 9u;
constexpr uint32_t kIrqCount = 32u;  // qemu's num-irq for the AN385/AN386

/// NVIC set-enable register for lines 0..31.
inline volatile uint32_t& nvic_iser0() {
  return *reinterpret_cast<volatile uint32_t*>(0xE000E100u);
}
/// SCB coprocessor access control (CP10/CP11 full access enables the FPU).
inline volatile uint32_t& scb_cpacr() {
  return *reinterpret_cast<volatile uint32_t*>(0xE000ED88u);
}

inline void enable_irq(uint32_t line) {
  nvic_iser0() = 1u << line;
}
inline uint32_t irq_save() {
  uint32_t primask;
  __asm volatile("mrs %0, primask\n cpsid i" : "=r"(primask)::"memory");
  return primask;
}
inline void irq_restore(uint32_t primask) {
  __asm volatile("msr primask, %0" ::"r"(primask) : "memory");
}

}  // namespace mps2
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_MPS2_AN386_MPS2_REGS_HPP
