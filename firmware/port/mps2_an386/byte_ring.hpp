// A single-producer single-consumer byte ring between an interrupt handler
// and the tasks: the producer moves only head_, the consumer only tail_.
#ifndef PASILLO_FIRMWARE_PORT_MPS2_AN386_BYTE_RING_HPP
#define PASILLO_FIRMWARE_PORT_MPS2_AN386_BYTE_RING_HPP

#include <stddef.h>
#include <stdint.h>

namespace pasillo {
namespace mps2 {

/// Holds kCapacity - 1 bytes; kCapacity a power of two.
template <size_t kCapacity>
class ByteRing {
  static_assert((kCapacity & (kCapacity - 1u)) == 0u, "power of two");

 public:
  bool push(uint8_t b) {
    const size_t next = (head_ + 1u) & (kCapacity - 1u);
    if (next == tail_) return false;
    data_[head_] = b;
    head_ = next;
    return true;
  }
  bool pop(uint8_t* b) {
    if (tail_ == head_) return false;
    *b = data_[tail_];
    tail_ = (tail_ + 1u) & (kCapacity - 1u);
    return true;
  }
  bool empty() const { return tail_ == head_; }
  bool full() const { return ((head_ + 1u) & (kCapacity - 1u)) == tail_; }

 private:
  uint8_t data_[kCapacity];
  volatile size_t head_ = 0u;
  volatile size_t tail_ = 0u;
};

}  // namespace mps2
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_MPS2_AN386_BYTE_RING_HPP
