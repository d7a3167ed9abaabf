// CRC-16/CCITT-FALSE, bitwise (small code; messages are at most 84 bytes).
#include "core/link/crc16.hpp"

namespace pasillo {
namespace core {
namespace link {

uint16_t crc16(const uint8_t* data, size_t n, uint16_t crc) {
  if (data == nullptr) return crc;
  uint32_t reg = crc;
  for (size_t i = 0; i < n; ++i) {
    reg ^= static_cast<uint32_t>(data[i]) << 8u;
    for (int bit = 0; bit < 8; ++bit) {
      reg = (reg & 0x8000u) != 0u ? ((reg << 1u) ^ 0x1021u) : (reg << 1u);
    }
    reg &= 0xFFFFu;
  }
  return static_cast<uint16_t>(reg);
}

}  // namespace link
}  // namespace core
}  // namespace pasillo
