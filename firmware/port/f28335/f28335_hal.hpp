// The HAL on the F28335 registers and SYS/BIOS: SCI ports with an RX ring
// filled by the receive interrupt, the yaw ePWM, CPU timer 1 as the
// microsecond clock, a GateMutexPri and semaphores. Kept thin.
#ifndef PASILLO_FIRMWARE_PORT_F28335_F28335_HAL_HPP
#define PASILLO_FIRMWARE_PORT_F28335_F28335_HAL_HPP

#include <stddef.h>
#include <stdint.h>

#include "firmware/hal/hal.hpp"
#include "firmware/port/f28335/bios_shim.hpp"
#include "firmware/port/f28335/f28335_regs.hpp"

namespace pasillo {
namespace f28335 {

/// Receive ring capacity per SCI port [bytes] (a power of two).
const uint16_t kSciRingSize = 512u;

/// One SCI module with its FIFOs; read() drains the ring the RX ISR fills,
/// write() fills the 16-level TX FIFO as far as it goes.
class Sci : public firmware::hal::SciPort {
 public:
  explicit Sci(SciRegs& regs)
      : regs_(regs), lspclk_hz_(0u), head_(0u), tail_(0u), errors_(0u), overruns_(0u) {}
  /// 8N1 at `baud` from LSPCLK [Hz], FIFOs on, RX FIFO interrupt at one word.
  bool init(uint32_t lspclk_hz, uint32_t baud);
  /// Call from the SCI RX interrupt: FIFO -> ring.
  void on_receive_interrupt();
  size_t read(uint8_t* out, size_t capacity);
  size_t write(const uint8_t* data, size_t n);
  /// Waits for the transmitter to empty, then reprograms BRR [bit/s].
  bool set_baud(uint32_t baud);
  uint32_t errors() const { return errors_; }      ///< framing/parity errors
  uint32_t overruns() const { return overruns_; }  ///< FIFO or ring overflows

 private:
  SciRegs& regs_;
  uint32_t lspclk_hz_;
  uint8_t ring_[kSciRingSize];
  volatile uint16_t head_;  // written by the ISR
  volatile uint16_t tail_;  // written by the task
  volatile uint32_t errors_;
  volatile uint32_t overruns_;
};

/// ePWM1, output A (GPIO0) is the yaw pulse.
class Epwm : public firmware::hal::Epwm {
 public:
  explicit Epwm(EpwmRegs& regs) : regs_(regs) {}
  void configure(const firmware::hal::EpwmSetup& setup);
  void set_compare_a(uint16_t cmpa);

 private:
  EpwmRegs& regs_;
};

/// CPU timer 1 counting down at 1 MHz, extended in software to 64 bits.
class TimerClock : public firmware::hal::Clock {
 public:
  explicit TimerClock(CpuTimerRegs& regs) : regs_(regs), last_(0u), high_(0u) {}
  /// Prescaler SYSCLKOUT / 1 MHz, period 2^32 - 1, free run.
  void init(uint32_t sysclkout_hz);
  uint32_t now_us();
  uint32_t now_ms();

 private:
  uint64_t now_us64();
  CpuTimerRegs& regs_;
  uint32_t last_;
  uint32_t high_;
};

/// SYS/BIOS GateMutexPri (priority inheritance).
class BiosGate : public firmware::hal::Gate {
 public:
  BiosGate() : handle_(0) {}
  void create() { handle_ = GateMutexPri_create(0, 0); }
  uint32_t enter() { return static_cast<uint32_t>(GateMutexPri_enter(handle_)); }
  void leave(uint32_t key) { GateMutexPri_leave(handle_, static_cast<IArg>(key)); }

 private:
  GateMutexPri_Handle handle_;
};

/// A SYS/BIOS counting semaphore.
class BiosSemaphore : public firmware::hal::Semaphore {
 public:
  BiosSemaphore() : handle_(0) {}
  void create() { handle_ = Semaphore_create(0, 0, 0); }
  void post() { Semaphore_post(handle_); }
  void pend() { Semaphore_pend(handle_, BIOS_WAIT_FOREVER); }

 private:
  Semaphore_Handle handle_;
};

/// Peripheral clocks and pin mux: ePWM1A on GPIO0, SCI-B (laser) on GPIO18/19,
/// SCI-C (XBee) on GPIO62/63, CPU timer 1.
void init_board();
/// Sets TBCLKSYNC: the ePWM time bases start counting (after Epwm::configure).
void start_time_bases();

}  // namespace f28335
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_F28335_F28335_HAL_HPP
