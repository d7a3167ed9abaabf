// A serial line between two processes made of two ptys joined by this test:
// side A (the gateway) and side B (the firmware) each open their pty link;
// a thread forwards bytes both ways and can inject bytes toward B or spoil
// the next bytes of the A -> B stream (corruption on the wire).
#ifndef PASILLO_TESTS_GATEWAY_LINE_TAP_HPP
#define PASILLO_TESTS_GATEWAY_LINE_TAP_HPP

#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "components/common/serial/pseudo_terminal.hpp"

namespace pasillo {
namespace test {

class LineTap {
 public:
  /// Creates both ptys with symlinks `a_link` and `b_link`; ok() tells.
  LineTap(const std::string& a_link, const std::string& b_link) {
    ok_ = a_.open(115200, a_link, &error_) && b_.open(115200, b_link, &error_);
    if (ok_) thread_ = std::thread([this] { run(); });
  }
  ~LineTap() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  LineTap(const LineTap&) = delete;
  LineTap& operator=(const LineTap&) = delete;

  bool ok() const { return ok_; }
  const std::string& error() const { return error_; }
  /// Queues bytes toward B, between two reads of A.
  void inject_to_b(const std::vector<uint8_t>& bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    inject_.insert(inject_.end(), bytes.begin(), bytes.end());
  }
  /// XORs the next `count` bytes from A to B with 0x55 (every `stride`-th byte).
  void corrupt_to_b(int count, int stride = 1) {
    std::lock_guard<std::mutex> lock(mutex_);
    corrupt_left_ = count * stride;
    stride_ = stride;
  }
  /// Bytes forwarded A -> B and B -> A.
  uint64_t a_to_b() const { return a_to_b_.load(); }
  uint64_t b_to_a() const { return b_to_a_.load(); }
  uint64_t corrupted() const { return corrupted_.load(); }

 private:
  static void write_all(int fd, const uint8_t* data, size_t n) {
    size_t done = 0;
    int spins = 0;
    // Nobody reading that side (a process restarting): the pty fills up, the rest is dropped.
    while (done < n && spins < 4) {
      const ssize_t w = ::write(fd, data + done, n - done);
      if (w > 0) {
        done += static_cast<size_t>(w);
      } else {
        ++spins;
        pollfd p{fd, POLLOUT, 0};
        ::poll(&p, 1, 5);
      }
    }
  }
  void run() {
    uint8_t buf[1024];
    while (!stop_) {
      pollfd fds[2] = {{a_.master_fd(), POLLIN, 0}, {b_.master_fd(), POLLIN, 0}};
      ::poll(fds, 2, 10);
      {
        std::vector<uint8_t> inject;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          inject.swap(inject_);
        }
        if (!inject.empty()) write_all(b_.master_fd(), inject.data(), inject.size());
      }
      if ((fds[0].revents & POLLIN) != 0) {
        const ssize_t n = ::read(a_.master_fd(), buf, sizeof(buf));
        if (n > 0) {
          {
            std::lock_guard<std::mutex> lock(mutex_);
            for (ssize_t i = 0; i < n && corrupt_left_ > 0; ++i, --corrupt_left_) {
              if (corrupt_left_ % stride_ == 0) {
                buf[i] ^= 0x55u;
                ++corrupted_;
              }
            }
          }
          write_all(b_.master_fd(), buf, static_cast<size_t>(n));
          a_to_b_ += static_cast<uint64_t>(n);
        }
      }
      if ((fds[1].revents & POLLIN) != 0) {
        const ssize_t n = ::read(b_.master_fd(), buf, sizeof(buf));
        if (n > 0) {
          write_all(a_.master_fd(), buf, static_cast<size_t>(n));
          b_to_a_ += static_cast<uint64_t>(n);
        }
      }
    }
  }

  serial::PseudoTerminal a_;
  serial::PseudoTerminal b_;
  bool ok_ = false;
  std::string error_;
  std::mutex mutex_;
  std::vector<uint8_t> inject_;
  int corrupt_left_ = 0;
  int stride_ = 1;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> a_to_b_{0};
  std::atomic<uint64_t> b_to_a_{0};
  std::atomic<uint64_t> corrupted_{0};
  std::thread thread_;
};

}  // namespace test
}  // namespace pasillo

#endif  // PASILLO_TESTS_GATEWAY_LINE_TAP_HPP
