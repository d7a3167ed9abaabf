// Start-up code of the mps2-an386 image: the vector table (qemu loads it at
// 0x0 and takes the initial SP and reset vector from it), the reset handler
// (FPU on, .data copied from flash, .bss zeroed, static constructors, main)
// and a default handler that parks the core.
#include <stdint.h>

#include "firmware/port/mps2_an386/mps2_regs.hpp"
#include "firmware/port/mps2_an386/vectors.hpp"

extern "C" {
// Linker script symbols (mps2_an386.ld).
extern uint32_t __stack_top;
extern uint32_t __data_load;
extern uint32_t __data_start;
extern uint32_t __data_end;
extern uint32_t __bss_start;
extern uint32_t __bss_end;
extern void (*__init_array_start)();
extern void (*__init_array_end)();
int main();

[[noreturn]] void Reset_Handler();
}

namespace {

[[noreturn]] void park() {
  for (;;) __asm volatile("wfi");
}

extern "C" void Default_Handler() {
  park();
}

using Vector = void (*)();
constexpr uint32_t kSystemVectors = 16u;

}  // namespace

extern "C" void Reset_Handler() {
  // CP10 and CP11 full access before any float instruction (the app is built with
  // -mfloat-abi=hard).
  pasillo::mps2::scb_cpacr() |= 0xFu << 20;
  __asm volatile("dsb\n isb" ::: "memory");
  const uint32_t* src = &__data_load;
  for (uint32_t* dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0u;
  for (void (**ctor)() = &__init_array_start; ctor < &__init_array_end; ++ctor) (*ctor)();
  main();
  park();
}

// Slots: initial SP, reset, NMI, HardFault, MemManage, BusFault, UsageFault, 4 reserved,
// SVCall, DebugMonitor, reserved, PendSV, SysTick, then the board's 32 lines.
extern "C" __attribute__((section(".vectors"), used))
const Vector g_vectors[kSystemVectors + pasillo::mps2::kIrqCount] = {
    reinterpret_cast<Vector>(&__stack_top),
    Reset_Handler,
    Default_Handler,  // NMI
    Default_Handler,  // HardFault
    Default_Handler,  // MemManage
    Default_Handler,  // BusFault
    Default_Handler,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    Default_Handler,  // SVCall
    Default_Handler,  // DebugMonitor
    nullptr,
    Default_Handler,  // PendSV
    Default_Handler,  // SysTick
    uart0_rx_isr,
    uart0_tx_isr,
    uart1_rx_isr,
    uart1_tx_isr,
    uart2_rx_isr,
    uart2_tx_isr,
    Default_Handler,
    Default_Handler,
    timer0_isr,  // line 8
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
};
