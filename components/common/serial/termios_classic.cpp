// The classic termios fallback of the serial set-up (termios_classic.hpp).
#include "components/common/serial/termios_classic.hpp"

#include <termios.h>

#include <cerrno>
#include <cstring>

namespace pasillo {
namespace serial {
namespace {

struct Rate {
  uint32_t baud;
  speed_t code;
};
constexpr Rate kRates[] = {{19200u, B19200},   {38400u, B38400},   {57600u, B57600},
                           {115200u, B115200}, {230400u, B230400}, {500000u, B500000}};

}  // namespace

bool configure_raw_classic(int fd, uint32_t baud, const std::string& name, bool drain,
                           std::string* error) {
  const Rate* rate = nullptr;
  for (const Rate& r : kRates) rate = r.baud == baud ? &r : rate;
  if (rate == nullptr) {
    if (error != nullptr) {
      *error = name + ": " + std::to_string(baud) + " baud needs termios2, which this system lacks";
    }
    return false;
  }
  struct termios tio;
  if (tcgetattr(fd, &tio) != 0) {
    if (error != nullptr) *error = name + ": not a terminal: " + std::strerror(errno);
    return false;
  }
  cfmakeraw(&tio);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY | INPCK);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  tio.c_cflag |= static_cast<tcflag_t>(CREAD | CLOCAL);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (cfsetispeed(&tio, rate->code) != 0 || cfsetospeed(&tio, rate->code) != 0 ||
      tcsetattr(fd, drain ? TCSADRAIN : TCSANOW, &tio) != 0) {
    if (error != nullptr) {
      *error = name + ": cannot set " + std::to_string(baud) + " baud: " + std::strerror(errno);
    }
    return false;
  }
  return true;
}

uint32_t current_baud_classic(int fd) {
  struct termios tio;
  if (tcgetattr(fd, &tio) != 0) return 0;
  const speed_t code = cfgetospeed(&tio);
  for (const Rate& r : kRates) {
    if (r.code == code) return r.baud;
  }
  return 0;
}

}  // namespace serial
}  // namespace pasillo
