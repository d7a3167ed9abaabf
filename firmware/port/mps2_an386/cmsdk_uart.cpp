// The interrupt-driven CMSDK APB UART (see cmsdk_uart.hpp).
#include "firmware/port/mps2_an386/cmsdk_uart.hpp"

namespace pasillo {
namespace mps2 {

void CmsdkUart::init(uint32_t baud) {
  UartRegs& r = uart(index_);
  r.ctrl = 0u;
  r.bauddiv = kPclkHz / baud;
  r.intstatus = kUartIntTx | kUartIntRx;
  r.ctrl = kUartCtrlTxEnable | kUartCtrlRxEnable | kUartCtrlTxIrq | kUartCtrlRxIrq;
  enable_irq(irq_uart_rx(index_));
  enable_irq(irq_uart_tx(index_));
}

bool CmsdkUart::set_baud(uint32_t baud) {
  // On the chip the divisor would wait for the TX ring to drain; qemu sends at once.
  if (baud == 0u || kPclkHz / baud < 16u) return false;
  uart(index_).bauddiv = kPclkHz / baud;
  return true;
}

size_t CmsdkUart::read(uint8_t* out, size_t capacity) {
  size_t n = 0;
  while (n < capacity && rx_.pop(&out[n])) ++n;
  if (rx_held_ && n > 0u) {
    // Room again: take what waits in the data register, then let the interrupt run.
    const uint32_t key = irq_save();
    rx_held_ = false;
    drain_rx();
    if (!rx_held_) uart(index_).ctrl |= kUartCtrlRxIrq;
    irq_restore(key);
  }
  return n;
}

size_t CmsdkUart::write(const uint8_t* data, size_t n) {
  size_t taken = 0;
  while (taken < n && tx_.push(data[taken])) ++taken;
  const uint32_t key = irq_save();
  if (!tx_busy_) start_tx();
  irq_restore(key);
  return taken;
}

void CmsdkUart::start_tx() {
  uint8_t b;
  if (tx_.pop(&b)) {
    tx_busy_ = true;
    uart(index_).data = b;
  } else {
    tx_busy_ = false;
  }
}

void CmsdkUart::drain_rx() {
  UartRegs& r = uart(index_);
  while ((r.state & kUartStateRxFull) != 0u) {
    if (rx_.full()) {
      // Ring full: leave the byte in the data register and mask the interrupt (qemu then
      // holds the rest in its character device; on a chip the next byte would overrun).
      r.ctrl &= ~kUartCtrlRxIrq;
      rx_held_ = true;
      ++rx_holds_;
      return;
    }
    rx_.push(static_cast<uint8_t>(r.data));
    rx_bytes_ = rx_bytes_ + 1u;
  }
}

void CmsdkUart::on_rx_interrupt() {
  uart(index_).intstatus = kUartIntRx;
  ++interrupts_;
  drain_rx();
}

void CmsdkUart::on_tx_interrupt() {
  uart(index_).intstatus = kUartIntTx;
  ++interrupts_;
  start_tx();
}

}  // namespace mps2
}  // namespace pasillo
