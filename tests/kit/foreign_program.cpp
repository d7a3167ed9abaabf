// The emulator in front of arm64 programs (tests/kit/foreign_program.hpp).
#include "tests/kit/foreign_program.hpp"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace pasillo {
namespace kit {

bool is_aarch64_program(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[20] = {};
  if (!in.read(reinterpret_cast<char*>(header), sizeof header)) return false;
  const bool elf = header[0] == 0x7f && header[1] == 'E' && header[2] == 'L' && header[3] == 'F';
  const bool little_endian = header[5] == 1;
  constexpr std::uint16_t kMachineAarch64 = 183;  // EM_AARCH64, e_machine at offset 18
  const auto machine = static_cast<std::uint16_t>(header[18] | (header[19] << 8));
  return elf && little_endian && machine == kMachineAarch64;
}

std::vector<std::string> with_emulator(std::vector<std::string> argv) {
  const char* emulator = std::getenv("PASILLO_TEST_EMULATOR");
  if (emulator == nullptr || *emulator == '\0' || argv.empty() || !is_aarch64_program(argv[0])) {
    return argv;
  }
  std::vector<std::string> wrapped;
  std::istringstream words(emulator);
  for (std::string word; words >> word;) wrapped.push_back(word);
  wrapped.insert(wrapped.end(), argv.begin(), argv.end());
  return wrapped;
}

}  // namespace kit
}  // namespace pasillo
