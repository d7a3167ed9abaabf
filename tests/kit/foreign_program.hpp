// Runs the arm64 programs of a cross build on this machine: the command line
// of $PASILLO_TEST_EMULATOR (e.g. "qemu-aarch64-static -L SYSROOT", set by the
// cross build's tests, docs/ARM64.md) goes in front of an aarch64 ELF program.
#ifndef PASILLO_TESTS_KIT_FOREIGN_PROGRAM_HPP
#define PASILLO_TESTS_KIT_FOREIGN_PROGRAM_HPP

#include <string>
#include <vector>

namespace pasillo {
namespace kit {

/// True when `path` is an ELF file for aarch64.
bool is_aarch64_program(const std::string& path);

/// `argv` itself, or with the emulator's words in front when $PASILLO_TEST_EMULATOR
/// is set and argv[0] is an aarch64 program (the kernel has no binfmt for it).
std::vector<std::string> with_emulator(std::vector<std::string> argv);

}  // namespace kit
}  // namespace pasillo

#endif  // PASILLO_TESTS_KIT_FOREIGN_PROGRAM_HPP
