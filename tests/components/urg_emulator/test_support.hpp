// Helpers for the emulator tests: a temporary folder, the emulator process
// started and ended by pid, a SCIP client over SerialPort, the log's raw values.
#ifndef PASILLO_TESTS_COMPONENTS_URG_EMULATOR_TEST_SUPPORT_HPP
#define PASILLO_TESTS_COMPONENTS_URG_EMULATOR_TEST_SUPPORT_HPP

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "components/common/serial/serial_port.hpp"
#include "core/common/scan.hpp"
#include "core/scip/parser.hpp"
#include "tests/kit/foreign_program.hpp"
#include "tests/kit/time_scale.hpp"

extern char** environ;

namespace pasillo {
namespace test {

/// A fresh folder under /tmp, removed with its files on destruction.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/pasillo-urg-test-XXXXXX";
    const char* d = ::mkdtemp(tmpl);
    path_ = d != nullptr ? d : "";
  }
  ~TempDir() {
    if (path_.empty()) return;
    if (DIR* dir = ::opendir(path_.c_str())) {
      while (dirent* e = ::readdir(dir)) {
        const std::string name = e->d_name;
        if (name != "." && name != "..") ::unlink((path_ + "/" + name).c_str());
      }
      ::closedir(dir);
    }
    ::rmdir(path_.c_str());
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// The folder's path.
  const std::string& path() const { return path_; }
  /// A path inside the folder.
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

/// True if `path` exists (a symlink counts, even dangling).
inline bool path_exists(const std::string& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0;
}

/// Reads a whole file.
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The emulator process; killed by pid and waited for on destruction.
class EmulatorProcess {
 public:
  /// Starts the emulator with `args`, stdout and stderr to files in `dir`.
  EmulatorProcess(const TempDir& dir, const std::vector<std::string>& args)
      : out_(dir.file("stdout.txt")), err_(dir.file("stderr.txt")) {
    std::vector<std::string> all = kit::with_emulator({PASILLO_URG_EMULATOR});  // arm64: qemu
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(&a[0]);
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~EmulatorProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  EmulatorProcess(const EmulatorProcess&) = delete;
  EmulatorProcess& operator=(const EmulatorProcess&) = delete;

  /// True if started.
  bool started() const { return pid_ > 0; }
  /// Waits up to `timeout_ms` for `path` to exist [ms].
  bool wait_for_path(const std::string& path, int timeout_ms) const {
    const auto end = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<int>(timeout_ms * kit::time_scale()));
    while (std::chrono::steady_clock::now() < end) {
      if (path_exists(path)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  /// Waits up to `timeout_ms` for the exit; its exit code, or -1 (then killed) [ms].
  int wait_exit(int timeout_ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (pid_ > 0) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      if (std::chrono::steady_clock::now() >= end) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }
  /// Sends `signal` and waits for the exit code.
  int stop(int signal = SIGTERM, int timeout_ms = 5000) {
    if (pid_ <= 0) return -1;
    ::kill(pid_, signal);
    return wait_exit(timeout_ms);
  }
  /// What the process wrote on stderr so far.
  std::string stderr_text() const { return read_text(err_); }

 private:
  pid_t pid_ = -1;
  std::string out_;
  std::string err_;
};

/// A good reply, copied out of the parser.
struct OwnedFrame {
  core::scip::Frame frame;          ///< the frame (pointers not valid; use the vectors)
  std::vector<uint32_t> ranges;     ///< raw values
  std::vector<std::string> params;  ///< "KEY:value" texts
  std::vector<core::scip::ParamLine> param_lines;  ///< the lines, for parse_angle_model
};

/// One parser event, copied.
struct Event {
  bool good = false;                  ///< a frame (else a rejection)
  OwnedFrame frame;                   ///< when good
  core::scip::Rejection rejection{};  ///< when not good
};

/// A SCIP client over SerialPort with the core parser.
class ScipClient {
 public:
  ScipClient() : storage_(core::kMaxScanReadings), parser_(storage_.data(), storage_.size()) {}

  /// Opens `path` at `baud` [bit/s].
  bool open(const std::string& path, uint32_t baud, std::string* error) {
    return port_.open(path, baud, error);
  }
  /// Sends a command line (LF added).
  bool send(const std::string& line) {
    std::string error;
    return port_.write(line + "\n", 1000, &error);
  }
  /// The next parser event within `timeout_ms` [ms]; false on timeout or a device error.
  bool next_event(Event* event, int timeout_ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    for (;;) {
      while (pos_ < buf_.size()) {
        const core::scip::ParseEvent e = parser_.feed(buf_[pos_++]);
        if (e == core::scip::ParseEvent::kFrame) {
          *event = Event{};
          event->good = true;
          const core::scip::Frame& f = parser_.frame();
          event->frame.frame = f;
          event->frame.ranges.assign(f.ranges, f.ranges + f.count);
          for (std::size_t i = 0; i < f.param_count; ++i) {
            event->frame.params.push_back(f.params[i].text);
            event->frame.param_lines.push_back(f.params[i]);
          }
          return true;
        }
        if (e == core::scip::ParseEvent::kRejected) {
          *event = Event{};
          event->rejection = parser_.rejection();
          return true;
        }
      }
      buf_.clear();
      pos_ = 0;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            end - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) return false;
      uint8_t tmp[4096];
      std::string error;
      const long n = port_.read(tmp, sizeof(tmp), static_cast<int>(left), &error);
      if (n < 0) {
        last_error_ = error;
        return false;
      }
      buf_.insert(buf_.end(), tmp, tmp + n);
    }
  }
  /// The next good frame within `timeout_ms` [ms], skipping rejections.
  bool next_frame(OwnedFrame* frame, int timeout_ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    Event e;
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            end - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0 || !next_event(&e, static_cast<int>(left))) return false;
      if (e.good) {
        *frame = e.frame;
        return true;
      }
    }
  }
  /// Raw bytes up to and including the next empty line ("\n\n") within `timeout_ms` [ms].
  std::string raw_reply(int timeout_ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    std::string out;
    for (;;) {
      while (pos_ < buf_.size()) {
        out.push_back(static_cast<char>(buf_[pos_++]));
        if (out.size() >= 2 && out.compare(out.size() - 2, 2, "\n\n") == 0) return out;
      }
      buf_.clear();
      pos_ = 0;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            end - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) return out;
      uint8_t tmp[4096];
      std::string error;
      const long n = port_.read(tmp, sizeof(tmp), static_cast<int>(left), &error);
      if (n < 0) return out;
      buf_.insert(buf_.end(), tmp, tmp + n);
    }
  }
  /// The port.
  serial::SerialPort& port() { return port_; }
  /// The parser.
  const core::scip::ScipParser& parser() const { return parser_; }
  /// The last device error seen by next_event().
  const std::string& last_error() const { return last_error_; }

 private:
  serial::SerialPort port_;
  std::vector<uint32_t> storage_;
  core::scip::ScipParser parser_;
  std::vector<uint8_t> buf_;
  std::size_t pos_ = 0;
  std::string last_error_;
};

/// Raw values (tokens 24..705) of every scan of a BreezySLAM .dat file.
inline std::vector<std::vector<uint32_t>> read_dat_raw(const std::string& path) {
  std::vector<std::vector<uint32_t>> scans;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::vector<std::string> tokens;
    std::string t;
    while (ss >> t) tokens.push_back(t);
    if (tokens.size() < 24 + 682) continue;
    std::vector<uint32_t> raw;
    for (std::size_t i = 0; i < 682; ++i) {
      raw.push_back(static_cast<uint32_t>(std::stoul(tokens[24 + i])));
    }
    scans.push_back(raw);
  }
  return scans;
}

/// What the emulator sends for a logged raw value in a `width`-character encoding: error codes
/// become 1, values beyond DMAX or the encoding become 0 (no return).
inline uint32_t expected_wire_value(uint32_t raw, unsigned width) {
  if (raw == 0) return 0;
  if (raw < 20) return 1;
  if (raw > 5600) return 0;
  if (width == 2 && raw > 4095) return 0;
  return raw;
}

}  // namespace test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_URG_EMULATOR_TEST_SUPPORT_HPP
