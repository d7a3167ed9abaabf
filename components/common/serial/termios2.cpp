// Raw-mode and baud-rate set-up through the Linux termios2 interface (kept in
// its own file: <asm/termbits.h> clashes with glibc's <termios.h>); classic termios
// where termios2 is missing (termios_classic.cpp).
#include <asm/termbits.h>
#include <sys/ioctl.h>

#include <cerrno>
#include <cstring>

#include "components/common/serial/serial_port.hpp"
#include "components/common/serial/termios_classic.hpp"

namespace pasillo {
namespace serial {

bool configure_raw(int fd, uint32_t baud, const std::string& name, bool drain, std::string* error) {
  if (!is_supported_baud(baud)) {
    if (error != nullptr) {
      *error = name + ": unsupported baud rate " + std::to_string(baud) + " (" +
               supported_bauds_text() + ")";
    }
    return false;
  }
  struct termios2 tio;
  std::memset(&tio, 0, sizeof(tio));
  if (ioctl(fd, TCGETS2, &tio) != 0) {
    // ENOSYS: an emulator without termios2 (a kernel answers ENOTTY for a non-terminal).
    if (errno == ENOSYS) return configure_raw_classic(fd, baud, name, drain, error);
    if (error != nullptr) *error = name + ": not a terminal: " + std::strerror(errno);
    return false;
  }
  tio.c_iflag &= ~static_cast<tcflag_t>(IGNBRK | BRKINT | PARMRK | ISTRIP | INLCR | IGNCR | ICRNL |
                                        IXON | IXOFF | IXANY | INPCK);
  tio.c_oflag &= ~static_cast<tcflag_t>(OPOST);
  tio.c_lflag &= ~static_cast<tcflag_t>(ECHO | ECHONL | ICANON | ISIG | IEXTEN);
  tio.c_cflag &=
      ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS | CBAUD | (CBAUD << IBSHIFT));
  tio.c_cflag |= static_cast<tcflag_t>(CS8 | CREAD | CLOCAL | BOTHER | (BOTHER << IBSHIFT));
  tio.c_ispeed = baud;
  tio.c_ospeed = baud;
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (ioctl(fd, drain ? TCSETSW2 : TCSETS2, &tio) != 0) {
    if (error != nullptr) {
      *error = name + ": cannot set " + std::to_string(baud) + " baud: " + std::strerror(errno);
    }
    return false;
  }
  return true;
}

uint32_t current_baud(int fd) {
  struct termios2 tio;
  std::memset(&tio, 0, sizeof(tio));
  if (ioctl(fd, TCGETS2, &tio) != 0) return errno == ENOSYS ? current_baud_classic(fd) : 0;
  return static_cast<uint32_t>(tio.c_ospeed);
}

}  // namespace serial
}  // namespace pasillo
