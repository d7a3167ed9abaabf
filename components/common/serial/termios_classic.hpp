// Raw mode through the classic termios interface, the fallback of termios2.cpp where
// termios2 is missing (qemu-user 7.2 answers TCGETS2 with ENOSYS, docs/ARM64.md):
// only the rates with a Bxxx constant (19200 to 230400, 500000).
#ifndef PASILLO_COMPONENTS_COMMON_SERIAL_TERMIOS_CLASSIC_HPP
#define PASILLO_COMPONENTS_COMMON_SERIAL_TERMIOS_CLASSIC_HPP

#include <cstdint>
#include <string>

namespace pasillo {
namespace serial {

/// configure_raw (serial_port.hpp) with tcgetattr/tcsetattr; a rate without a Bxxx
/// constant is an error naming termios2.
bool configure_raw_classic(int fd, uint32_t baud, const std::string& name, bool drain,
                           std::string* error);

/// current_baud (serial_port.hpp) with tcgetattr [bit/s]; 0 on error.
uint32_t current_baud_classic(int fd);

}  // namespace serial
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_SERIAL_TERMIOS_CLASSIC_HPP
