// CRC-16/CCITT-FALSE against published check values and a bitwise reference.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/link/crc16.hpp"

namespace plink = pasillo::core::link;

namespace {

// Textbook MSB-first CRC: message bits shifted through the register one at a time.
uint16_t reference_crc(const std::vector<uint8_t>& data) {
  uint32_t reg = 0xFFFFu;
  for (uint8_t byte : data) {
    for (int bit = 7; bit >= 0; --bit) {
      const uint32_t in = (static_cast<uint32_t>(byte) >> bit) & 1u;
      const uint32_t top = (reg >> 15) & 1u;
      reg = (reg << 1) & 0xFFFFu;
      if ((top ^ in) != 0u) reg ^= 0x1021u;
    }
  }
  return static_cast<uint16_t>(reg);
}

TEST(Crc16, KnownValues) {
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(plink::crc16(check, sizeof(check)), 0x29B1u);
  EXPECT_EQ(plink::crc16(check, 0), 0xFFFFu);
  const uint8_t a[] = {'A'};
  EXPECT_EQ(plink::crc16(a, 1), 0xB915u);  // CRC-16/CCITT-FALSE("A")
  const uint8_t zeros[2] = {0, 0};
  EXPECT_EQ(plink::crc16(zeros, 2), 0x1D0Fu);
}

TEST(Crc16, ContinuesAcrossChunks) {
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  const uint16_t part = plink::crc16(check, 4);
  EXPECT_EQ(plink::crc16(check + 4, 5, part), 0x29B1u);
}

TEST(Crc16, MatchesReferenceOnRandomData) {
  std::mt19937 rng(20261213u);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<uint8_t> data(rng() % 100u);
    for (auto& b : data) b = static_cast<uint8_t>(rng());
    ASSERT_EQ(plink::crc16(data.data(), data.size()), reference_crc(data)) << "trial " << trial;
  }
}

}  // namespace
