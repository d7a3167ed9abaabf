// Serial devices: open, raw 8N1 set-up, reads with a timeout, complete writes.
#include "components/common/serial/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <utility>

#include "core/scip/session_config.hpp"

namespace pasillo {
namespace serial {
namespace {

// Remaining milliseconds until `deadline`, -1 for no deadline.
int remaining_ms(bool has_deadline, std::chrono::steady_clock::time_point deadline) {
  if (!has_deadline) return -1;
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now());
  return left.count() <= 0 ? 0 : static_cast<int>(left.count());
}

}  // namespace

bool is_supported_baud(uint32_t baud) {
  return core::scip::is_urg_rate(baud);
}

std::string why_not_a_serial_port(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return "missing";
    if (errno == EACCES) return "permission denied";
    return std::strerror(errno);
  }
  if (S_ISREG(st.st_mode)) return "not a tty (a regular file)";
  if (S_ISDIR(st.st_mode)) return "not a tty (a directory)";
  if (::access(path.c_str(), R_OK | W_OK) != 0) return "permission denied";
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return errno == EACCES ? "permission denied" : std::strerror(errno);
  const bool tty = ::isatty(fd) == 1;
  ::close(fd);
  return tty ? "" : "not a tty";
}

std::string supported_bauds_text() {
  std::string text;
  for (const core::ParamChoice& c : core::scip::kUrgRateChoices) {
    if (!text.empty()) text += ", ";
    text += c.name;
  }
  return text;
}

long read_some(int fd, uint8_t* out, std::size_t n, int timeout_ms, const std::string& name,
               std::string* error) {
  if (fd < 0) {
    if (error != nullptr) *error = name + ": not open";
    return -1;
  }
  const bool has_deadline = timeout_ms >= 0;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(has_deadline ? timeout_ms : 0);
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, remaining_ms(has_deadline, deadline));
    if (r < 0) {
      if (errno == EINTR) continue;
      if (error != nullptr) *error = name + ": poll failed: " + std::strerror(errno);
      return -1;
    }
    if (r == 0) return 0;
    if ((p.revents & POLLIN) != 0) {
      const ssize_t got = ::read(fd, out, n);
      if (got > 0) return static_cast<long>(got);
      if (got < 0 && (errno == EAGAIN || errno == EINTR)) continue;
      if (error != nullptr) {
        *error = got == 0 ? name + ": device closed (end of file)"
                          : name + ": read failed: " + std::strerror(errno);
      }
      return -1;
    }
    if ((p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) {
      if (error != nullptr) *error = name + ": device hung up";
      return -1;
    }
  }
}

bool write_all(int fd, const uint8_t* data, std::size_t n, int timeout_ms, const std::string& name,
               std::string* error) {
  if (fd < 0) {
    if (error != nullptr) *error = name + ": not open";
    return false;
  }
  const bool has_deadline = timeout_ms >= 0;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(has_deadline ? timeout_ms : 0);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd, data + done, n - done);
    if (w > 0) {
      done += static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno != EAGAIN) {
      if (error != nullptr) *error = name + ": write failed: " + std::strerror(errno);
      return false;
    }
    pollfd p{fd, POLLOUT, 0};
    const int r = ::poll(&p, 1, remaining_ms(has_deadline, deadline));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) {
      if (error != nullptr) {
        *error = r == 0 ? name + ": write timed out after " + std::to_string(done) + " of " +
                              std::to_string(n) + " bytes"
                        : name + ": poll failed: " + std::strerror(errno);
      }
      return false;
    }
    if ((p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0 && (p.revents & POLLOUT) == 0) {
      if (error != nullptr) *error = name + ": device hung up";
      return false;
    }
  }
  return true;
}

SerialPort::~SerialPort() {
  close();
}

SerialPort::SerialPort(SerialPort&& other) noexcept
    : fd_(other.fd_), baud_(other.baud_), path_(std::move(other.path_)) {
  other.fd_ = -1;
}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    baud_ = other.baud_;
    path_ = std::move(other.path_);
    other.fd_ = -1;
  }
  return *this;
}

bool SerialPort::open(const std::string& path, uint32_t baud, std::string* error) {
  close();
  if (!is_supported_baud(baud)) {
    return configure_raw(-1, baud, path, false, error);  // reports the unsupported rate
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (error != nullptr) *error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  if (!configure_raw(fd, baud, path, false, error)) {
    ::close(fd);
    return false;
  }
  fd_ = fd;
  baud_ = baud;
  path_ = path;
  return true;
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool SerialPort::set_baud(uint32_t baud, std::string* error) {
  if (fd_ < 0) {
    if (error != nullptr) *error = path_ + ": not open";
    return false;
  }
  if (!configure_raw(fd_, baud, path_, true, error)) return false;
  baud_ = baud;
  return true;
}

long SerialPort::read(uint8_t* out, std::size_t n, int timeout_ms, std::string* error) {
  return read_some(fd_, out, n, timeout_ms, path_, error);
}

bool SerialPort::write(const uint8_t* data, std::size_t n, int timeout_ms, std::string* error) {
  return write_all(fd_, data, n, timeout_ms, path_, error);
}

bool SerialPort::write(const std::string& text, int timeout_ms, std::string* error) {
  return write_all(fd_, reinterpret_cast<const uint8_t*>(text.data()), text.size(), timeout_ms,
                   path_, error);
}

}  // namespace serial
}  // namespace pasillo
