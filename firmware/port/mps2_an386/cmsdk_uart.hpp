// hal::SciPort on a CMSDK APB UART, interrupt driven: the RX interrupt
// moves each byte into a ring the tasks read (a full ring holds reception
// until a read makes room); write() queues bytes in a TX ring that the TX
// interrupt (TX register emptied) drains.
#ifndef PASILLO_FIRMWARE_PORT_MPS2_AN386_CMSDK_UART_HPP
#define PASILLO_FIRMWARE_PORT_MPS2_AN386_CMSDK_UART_HPP

#include <stddef.h>
#include <stdint.h>

#include "firmware/hal/hal.hpp"
#include "firmware/port/mps2_an386/byte_ring.hpp"
#include "firmware/port/mps2_an386/mps2_regs.hpp"

namespace pasillo {
namespace mps2 {

class CmsdkUart final : public firmware::hal::SciPort {
 public:
  explicit CmsdkUart(uint32_t index) : index_(index) {}
  /// Programs the baud divisor, enables RX/TX and both interrupts in the NVIC.
  void init(uint32_t baud);

  size_t read(uint8_t* out, size_t capacity) override;
  size_t write(const uint8_t* data, size_t n) override;
  bool set_baud(uint32_t baud) override;

  void on_rx_interrupt();
  void on_tx_interrupt();
  /// Bytes received.
  uint32_t rx_bytes() const { return rx_bytes_; }
  /// Times the RX ring filled up and reception waited for the tasks.
  uint32_t rx_holds() const { return rx_holds_; }
  /// RX and TX interrupts taken (both handlers).
  uint32_t interrupts() const { return interrupts_; }

 private:
  void start_tx();  // caller has interrupts off
  void drain_rx();  // data register -> ring until empty or the ring is full

  uint32_t index_;
  ByteRing<2048> rx_;  // 178 ms at 115200 baud: a whole 682-reading scan and more
  ByteRing<1024> tx_;
  volatile bool tx_busy_ = false;
  volatile bool rx_held_ = false;
  volatile uint32_t rx_holds_ = 0u;
  volatile uint32_t rx_bytes_ = 0u;
  volatile uint32_t interrupts_ = 0u;
};

}  // namespace mps2
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_MPS2_AN386_CMSDK_UART_HPP
