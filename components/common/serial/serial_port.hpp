// Host serial ports: a termios serial device in raw 8N1 mode at any of the
// URG/XBee baud rates (non-standard ones through termios2/BOTHER), with
// poll-based reads with a timeout and complete writes.
#ifndef PASILLO_COMPONENTS_COMMON_SERIAL_SERIAL_PORT_HPP
#define PASILLO_COMPONENTS_COMMON_SERIAL_SERIAL_PORT_HPP

#include <cstddef>
#include <cstdint>
#include <string>

namespace pasillo {
namespace serial {

/// True for the rates SerialPort accepts: the URG rates (core::scip::kUrgRateChoices: 19200,
/// 38400, 57600, 115200, 230400, 250000, 500000, 750000) [bit/s].
bool is_supported_baud(uint32_t baud);
/// The supported rates as text for messages: "19200, 38400, ..., 750000".
std::string supported_bauds_text();

/// Why `path` cannot be a serial port, for a one-line message: "missing", "permission denied",
/// "not a tty (a regular file)", "not a tty (a directory)", "not a tty"; "" when it is a
/// terminal that could be opened (the failure was something else).
std::string why_not_a_serial_port(const std::string& path);

/// Puts the terminal `fd` in raw 8N1 mode, no flow control, at `baud` [bit/s] (termios2,
/// BOTHER). `name` names the device in the one-line *error. `drain` waits for pending output.
bool configure_raw(int fd, uint32_t baud, const std::string& name, bool drain, std::string* error);

/// Output baud rate the terminal `fd` is set to [bit/s]; 0 on error.
uint32_t current_baud(int fd);

/// Reads up to `n` bytes from `fd`, waiting at most `timeout_ms` [ms] (< 0: forever). Returns
/// the bytes read, 0 on timeout, -1 on error or hangup (*error names `name`).
long read_some(int fd, uint8_t* out, std::size_t n, int timeout_ms, const std::string& name,
               std::string* error);

/// Writes all `n` bytes to `fd`, waiting at most `timeout_ms` [ms] in total for the device to
/// accept them (< 0: forever); false with a one-line *error naming `name` otherwise.
bool write_all(int fd, const uint8_t* data, std::size_t n, int timeout_ms, const std::string& name,
               std::string* error);

/// An open serial device, closed on destruction (move-only).
class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort();
  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Opens `path` in raw 8N1 at `baud` [bit/s]; false with a one-line *error naming the path.
  bool open(const std::string& path, uint32_t baud, std::string* error);
  /// Closes the device (no-op when closed).
  void close();
  /// Changes the baud rate [bit/s] after the pending output has been sent.
  bool set_baud(uint32_t baud, std::string* error);
  /// Reads up to `n` bytes within `timeout_ms` [ms]: bytes read, 0 on timeout, -1 on error.
  long read(uint8_t* out, std::size_t n, int timeout_ms, std::string* error);
  /// Writes all `n` bytes within `timeout_ms` [ms] (< 0: no limit).
  bool write(const uint8_t* data, std::size_t n, int timeout_ms, std::string* error);
  /// Writes a text (e.g. a command line with its LF) within `timeout_ms` [ms].
  bool write(const std::string& text, int timeout_ms, std::string* error);

  /// True while open.
  bool is_open() const { return fd_ >= 0; }
  /// The file descriptor, -1 when closed.
  int fd() const { return fd_; }
  /// The baud rate set last [bit/s].
  uint32_t baud() const { return baud_; }
  /// The device path.
  const std::string& path() const { return path_; }

 private:
  int fd_ = -1;
  uint32_t baud_ = 0;
  std::string path_;
};

}  // namespace serial
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_SERIAL_SERIAL_PORT_HPP
