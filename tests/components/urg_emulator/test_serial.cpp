// SerialPort and PseudoTerminal: raw bytes both ways at a given baud, read
// timeouts, baud changes, symlink life cycle, errors and descriptor hygiene.
#include <gtest/gtest.h>

#include <dirent.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include "components/common/serial/pseudo_terminal.hpp"
#include "components/common/serial/serial_port.hpp"
#include "test_support.hpp"

namespace serial = pasillo::serial;
using pasillo::test::TempDir;

namespace {

int open_fd_count() {
  int n = 0;
  if (DIR* dir = ::opendir("/proc/self/fd")) {
    while (::readdir(dir) != nullptr) ++n;
    ::closedir(dir);
  }
  return n;
}

std::string read_exactly(serial::SerialPort& port, std::size_t n, int timeout_ms) {
  std::string out;
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (out.size() < n && std::chrono::steady_clock::now() < end) {
    uint8_t buf[256];
    std::string error;
    const long got = port.read(buf, sizeof(buf), 50, &error);
    if (got < 0) break;
    out.append(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(got));
  }
  return out;
}

}  // namespace

TEST(SerialPort, SupportedBaudRates) {
  for (uint32_t b : {19200u, 38400u, 57600u, 115200u, 230400u, 250000u, 500000u, 750000u}) {
    EXPECT_TRUE(serial::is_supported_baud(b)) << b;
  }
  EXPECT_FALSE(serial::is_supported_baud(9600));
  EXPECT_FALSE(serial::is_supported_baud(0));
  EXPECT_FALSE(serial::is_supported_baud(1000000));
  // core's one list, as the messages name it
  EXPECT_EQ(serial::supported_bauds_text(),
            "19200, 38400, 57600, 115200, 230400, 250000, 500000, 750000");
}

TEST(SerialPort, MasterToSlaveAndBackAtNonStandardBaud) {
  TempDir dir;
  serial::PseudoTerminal pty;
  std::string error;
  ASSERT_TRUE(pty.open(19200, dir.file("tty"), &error)) << error;
  serial::SerialPort port;
  ASSERT_TRUE(port.open(dir.file("tty"), 250000, &error)) << error;
  EXPECT_EQ(serial::current_baud(port.fd()), 250000u);
  EXPECT_EQ(port.baud(), 250000u);

  const std::string hello = "MS0044072500000\n";
  ASSERT_TRUE(serial::write_all(pty.master_fd(), reinterpret_cast<const uint8_t*>(hello.data()),
                                hello.size(), 1000, "master", &error))
      << error;
  EXPECT_EQ(read_exactly(port, hello.size(), 2000), hello);

  // Every byte value passes unchanged (raw mode: no CR/LF mapping, no echo, no signals).
  std::string all;
  for (int i = 0; i < 256; ++i) all.push_back(static_cast<char>(i));
  ASSERT_TRUE(port.write(all, 1000, &error)) << error;
  std::string back;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (back.size() < all.size() && std::chrono::steady_clock::now() < end) {
    uint8_t buf[512];
    const long got = serial::read_some(pty.master_fd(), buf, sizeof(buf), 50, "master", &error);
    ASSERT_GE(got, 0) << error;
    back.append(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(got));
  }
  EXPECT_EQ(back, all);
}

TEST(SerialPort, BaudChangesAtRunTime) {
  serial::PseudoTerminal pty;
  std::string error;
  ASSERT_TRUE(pty.open(19200, "", &error)) << error;
  serial::SerialPort port;
  ASSERT_TRUE(port.open(pty.slave_path(), 19200, &error)) << error;
  for (uint32_t b : {115200u, 500000u, 750000u, 57600u}) {
    ASSERT_TRUE(port.set_baud(b, &error)) << error;
    EXPECT_EQ(serial::current_baud(port.fd()), b);
  }
  ASSERT_TRUE(pty.set_baud(230400, &error)) << error;
  EXPECT_EQ(serial::current_baud(port.fd()), 230400u);
  EXPECT_FALSE(port.set_baud(9600, &error));
  EXPECT_NE(error.find("9600"), std::string::npos);
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

TEST(SerialPort, ReadTimesOut) {
  serial::PseudoTerminal pty;
  std::string error;
  ASSERT_TRUE(pty.open(115200, "", &error)) << error;
  serial::SerialPort port;
  ASSERT_TRUE(port.open(pty.slave_path(), 115200, &error)) << error;
  uint8_t buf[16];
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(port.read(buf, sizeof(buf), 150, &error), 0);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0)
          .count();
  EXPECT_GE(ms, 100);
  EXPECT_LT(ms, 5000);
}

TEST(SerialPort, HangupIsAnError) {
  serial::PseudoTerminal pty;
  std::string error;
  ASSERT_TRUE(pty.open(115200, "", &error)) << error;
  serial::SerialPort port;
  ASSERT_TRUE(port.open(pty.slave_path(), 115200, &error)) << error;
  pty.close();
  uint8_t buf[16];
  EXPECT_LT(port.read(buf, sizeof(buf), 1000, &error), 0);
  EXPECT_NE(error.find(port.path()), std::string::npos);
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

TEST(SerialPort, OpenErrorsNameTheDevice) {
  serial::SerialPort port;
  std::string error;
  EXPECT_FALSE(port.open("/nonexistent/ttyUSB9", 115200, &error));
  EXPECT_NE(error.find("/nonexistent/ttyUSB9"), std::string::npos);
  EXPECT_EQ(error.find('\n'), std::string::npos);
  EXPECT_FALSE(port.is_open());

  error.clear();
  EXPECT_FALSE(port.open("/dev/null", 115200, &error));
  EXPECT_NE(error.find("/dev/null"), std::string::npos);
  EXPECT_NE(error.find("not a terminal"), std::string::npos);

  serial::PseudoTerminal pty;
  ASSERT_TRUE(pty.open(19200, "", &error)) << error;
  error.clear();
  EXPECT_FALSE(port.open(pty.slave_path(), 12345, &error));
  EXPECT_NE(error.find("12345"), std::string::npos);
  EXPECT_NE(error.find(pty.slave_path()), std::string::npos);
  EXPECT_FALSE(port.write("x", 100, &error));
}

TEST(PseudoTerminal, SymlinkLifeCycle) {
  TempDir dir;
  const std::string link = dir.file("urg");
  std::string error;
  {
    serial::PseudoTerminal pty;
    ASSERT_TRUE(pty.open(19200, link, &error)) << error;
    EXPECT_EQ(pty.link_path(), link);
    EXPECT_EQ(pty.client_path(), link);
    char target[256] = {};
    ASSERT_GT(::readlink(link.c_str(), target, sizeof(target) - 1), 0);
    EXPECT_EQ(pty.slave_path(), target);

    serial::PseudoTerminal moved(std::move(pty));
    EXPECT_FALSE(pty.is_open());
    EXPECT_TRUE(moved.is_open());
    EXPECT_TRUE(pasillo::test::path_exists(link));
  }
  EXPECT_FALSE(pasillo::test::path_exists(link));

  // A stale symlink is replaced; a regular file is never touched.
  ASSERT_EQ(::symlink("/dev/pts/does-not-exist", link.c_str()), 0);
  {
    serial::PseudoTerminal pty;
    ASSERT_TRUE(pty.open(19200, link, &error)) << error;
  }
  EXPECT_FALSE(pasillo::test::path_exists(link));
  { std::ofstream(dir.file("plain")) << "keep"; }
  serial::PseudoTerminal pty;
  EXPECT_FALSE(pty.open(19200, dir.file("plain"), &error));
  EXPECT_NE(error.find("plain"), std::string::npos);
  EXPECT_EQ(pasillo::test::read_text(dir.file("plain")), "keep");
  EXPECT_FALSE(pty.is_open());
}

TEST(PseudoTerminal, NoDescriptorLeaks) {
  const int before = open_fd_count();
  {
    TempDir dir;
    std::string error;
    for (int i = 0; i < 20; ++i) {
      serial::PseudoTerminal pty;
      ASSERT_TRUE(pty.open(115200, dir.file("l"), &error)) << error;
      serial::SerialPort port;
      ASSERT_TRUE(port.open(dir.file("l"), 115200, &error)) << error;
      serial::SerialPort other;
      other = std::move(port);
      EXPECT_TRUE(other.is_open());
      EXPECT_FALSE(port.is_open());
      EXPECT_FALSE(port.open("/nonexistent", 115200, &error));
    }
  }
  EXPECT_EQ(open_fd_count(), before);
}
