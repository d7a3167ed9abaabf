// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no xor-out)
// over application messages; the XBee checksum is only 8 bits.
#ifndef PASILLO_CORE_LINK_CRC16_HPP
#define PASILLO_CORE_LINK_CRC16_HPP

#include <stddef.h>
#include <stdint.h>

namespace pasillo {
namespace core {
namespace link {

/// Initial value of the CRC register.
constexpr uint16_t kCrc16Init = 0xFFFFu;

/// CRC of `n` bytes continuing from `crc`; crc16("123456789") == 0x29B1.
uint16_t crc16(const uint8_t* data, size_t n, uint16_t crc = kCrc16Init);

}  // namespace link
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_LINK_CRC16_HPP
