// What the codec tests share: scratch paths of this process and test (CTest
// runs cases as parallel processes), whole-file reads, and planting a fault in
// the summary with its CRC made good again (so that the index checks, not the
// summary CRC, must find it).
#ifndef PASILLO_TESTS_COMPONENTS_MCAP_MCAP_TEST_FILES_HPP
#define PASILLO_TESTS_COMPONENTS_MCAP_MCAP_TEST_FILES_HPP

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <string>

#include "components/common/mcap/records.hpp"

namespace pasillo {
namespace mcap_test {

inline mcap::Bytes read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return mcap::Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void write_whole(const std::string& path, const mcap::Bytes& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

inline std::string scratch_path(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string id = test != nullptr ? test->name() : "none";
  for (char& c : id) {
    if (c == '/') c = '_';
  }
  return ::testing::TempDir() + "pasillo-mcap-" + std::to_string(::getpid()) + "-" + id + "-" +
         name;
}

inline uint64_t footer_offset(const mcap::Bytes& file) {
  return file.size() - 8 - 29;
}
inline uint64_t summary_start(const mcap::Bytes& file) {
  return mcap::load_u64(file.data() + footer_offset(file) + 9);
}

/// File offset of the content of the n-th summary record with `opcode` (0 if none).
inline uint64_t summary_record(const mcap::Bytes& file, mcap::Opcode opcode, int n = 0) {
  uint64_t pos = summary_start(file);
  while (pos + 9 <= footer_offset(file)) {
    const uint64_t size = mcap::load_u64(file.data() + pos + 1);
    if (file[pos] == static_cast<uint8_t>(opcode) && n-- == 0) return pos + 9;
    pos += 9 + size;
  }
  return 0;
}

/// The Footer's summary CRC recomputed after a planted change.
inline void refresh_summary_crc(mcap::Bytes& file) {
  const uint64_t footer = footer_offset(file);
  const uint64_t start = summary_start(file);
  const uint32_t crc = mcap::crc32(file.data() + start, footer + 9 + 16 - start);
  for (int i = 0; i < 4; ++i) file[footer + 9 + 16 + i] = static_cast<uint8_t>(crc >> (8 * i));
}

}  // namespace mcap_test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_MCAP_MCAP_TEST_FILES_HPP
