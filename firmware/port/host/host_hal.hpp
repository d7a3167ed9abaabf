// The host port's HAL: CLOCK_MONOTONIC, SCI ports on non-blocking file
// descriptors (serial devices, ptys), the yaw ePWM as a CSV log of pulse
// changes, a no-op gate (the host runs the tasks from one thread).
#ifndef PASILLO_FIRMWARE_PORT_HOST_HOST_HAL_HPP
#define PASILLO_FIRMWARE_PORT_HOST_HOST_HAL_HPP

#include <cstdint>
#include <cstdio>
#include <string>

#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace firmware {
namespace host {

/// CLOCK_MONOTONIC in microseconds and milliseconds.
class MonotonicClock : public hal::Clock {
 public:
  uint32_t now_us() override;
  uint32_t now_ms() override;
};

/// An SCI port on a file descriptor in non-blocking mode (not owned).
class FdSciPort : public hal::SciPort {
 public:
  explicit FdSciPort(int fd) : fd_(fd) {}
  size_t read(uint8_t* out, size_t capacity) override;
  size_t write(const uint8_t* data, size_t n) override;
  /// Sets the device's rate (termios2) after pending output has drained [bit/s].
  bool set_baud(uint32_t baud) override;
  /// True once a read or write failed with something else than EAGAIN (e.g. hang-up).
  bool failed() const { return failed_; }
  int fd() const { return fd_; }

 private:
  int fd_;
  bool failed_ = false;
};

/// The ePWM as a CSV file `t_s,pulse_us`: one row per pulse change (and one at
/// configure), t_s the Unix time with microseconds, flushed per row.
class CsvPwm : public hal::Epwm {
 public:
  /// Opens (truncates) `path`; false with a one-line *error.
  bool open(const std::string& path, std::string* error);
  ~CsvPwm();
  void configure(const hal::EpwmSetup& setup) override;
  void set_compare_a(uint16_t cmpa) override;
  /// Rows written after the header.
  uint64_t rows() const { return rows_; }

 private:
  void write_row(uint16_t cmpa);
  std::FILE* file_ = nullptr;
  uint32_t tbclk_hz_ = 0;
  long last_pulse_us_ = -1;
  uint64_t rows_ = 0;
};

/// The host runs every task from one thread: nothing to exclude.
class NoGate : public hal::Gate {
 public:
  uint32_t enter() override { return 0u; }
  void leave(uint32_t) override {}
};

}  // namespace host
}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_HOST_HOST_HAL_HPP
