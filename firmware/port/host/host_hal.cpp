// Host HAL: clock, fd-backed SCI ports and the CSV PWM log.
#include "firmware/port/host/host_hal.hpp"

#include <errno.h>
#include <time.h>
#include <unistd.h>

#include <cmath>

#include "components/common/serial/serial_port.hpp"

namespace pasillo {
namespace firmware {
namespace host {

namespace {

uint64_t monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000u + static_cast<uint64_t>(ts.tv_nsec) / 1000u;
}

}  // namespace

uint32_t MonotonicClock::now_us() {
  return static_cast<uint32_t>(monotonic_us() & 0xFFFFFFFFu);
}

uint32_t MonotonicClock::now_ms() {
  return static_cast<uint32_t>((monotonic_us() / 1000u) & 0xFFFFFFFFu);
}

size_t FdSciPort::read(uint8_t* out, size_t capacity) {
  if (fd_ < 0 || failed_) return 0u;
  const ssize_t n = ::read(fd_, out, capacity);
  if (n > 0) return static_cast<size_t>(n);
  // Raw ttys (VMIN = 0, VTIME = 0) return 0 when nothing is waiting; a hang-up is EIO.
  if (n == 0 || errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0u;
  failed_ = true;
  return 0u;
}

size_t FdSciPort::write(const uint8_t* data, size_t n) {
  if (fd_ < 0 || failed_ || n == 0u) return 0u;
  const ssize_t w = ::write(fd_, data, n);
  if (w > 0) return static_cast<size_t>(w);
  if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return 0u;
  failed_ = true;
  return 0u;
}

bool FdSciPort::set_baud(uint32_t baud) {
  if (fd_ < 0 || failed_) return false;
  std::string error;
  return serial::configure_raw(fd_, baud, "sci", true, &error);
}

bool CsvPwm::open(const std::string& path, std::string* error) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    *error = "cannot write the PWM log '" + path + "'";
    return false;
  }
  std::fputs("t_s,pulse_us\n", file_);
  std::fflush(file_);
  return true;
}

CsvPwm::~CsvPwm() {
  if (file_ != nullptr) std::fclose(file_);
}

void CsvPwm::configure(const hal::EpwmSetup& setup) {
  tbclk_hz_ = setup.tbclk_hz;
  write_row(setup.cmpa);
}

void CsvPwm::set_compare_a(uint16_t cmpa) {
  write_row(cmpa);
}

void CsvPwm::write_row(uint16_t cmpa) {
  if (file_ == nullptr || tbclk_hz_ == 0u) return;
  const long pulse =
      std::lround(static_cast<double>(cmpa) * 1.0e6 / static_cast<double>(tbclk_hz_));
  if (pulse == last_pulse_us_) return;
  last_pulse_us_ = pulse;
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  std::fprintf(file_, "%lld.%06ld,%ld\n", static_cast<long long>(ts.tv_sec), ts.tv_nsec / 1000,
               pulse);
  std::fflush(file_);
  ++rows_;
}

}  // namespace host
}  // namespace firmware
}  // namespace pasillo
