// The window tests' X server: a virtual display (Xvfb) on a free number, killed
// by pid at the end, and the X tools (xwd, xdotool) run on it.
#ifndef PASILLO_TESTS_COMPONENTS_VIEWER_VIRTUAL_DISPLAY_HPP
#define PASILLO_TESTS_COMPONENTS_VIEWER_VIRTUAL_DISPLAY_HPP

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tests/kit/child_process.hpp"

namespace pasillo {
namespace test {

// A virtual X display of this test, killed by pid at the end.
class VirtualDisplay {
 public:
  VirtualDisplay() {
    for (int n = 90 + static_cast<int>(getpid() % 50); n < 250; ++n) {
      const std::string lock = "/tmp/.X" + std::to_string(n) + "-lock";
      const std::string socket = "/tmp/.X11-unix/X" + std::to_string(n);
      if (std::filesystem::exists(lock) || std::filesystem::exists(socket)) continue;
      number_ = n;
      server_ = std::make_unique<kit::ChildProcess>(
          std::vector<std::string>{"/usr/bin/Xvfb", ":" + std::to_string(n), "-screen", "0",
                                   "1600x900x24", "-nolisten", "tcp"});
      if (kit::wait_until([&] { return std::filesystem::exists(socket); }, 10.0)) return;
      server_.reset();  // lost a race for the number: try the next one
    }
    number_ = -1;
  }
  ~VirtualDisplay() {
    if (server_ && server_->running()) server_->terminate();
  }
  bool ok() const { return number_ >= 0; }
  std::string name() const { return ":" + std::to_string(number_); }

 private:
  int number_ = -1;
  std::unique_ptr<kit::ChildProcess> server_;
};

// Runs a tool to its end on display; its exit code (-1 when it hung).
inline int run_tool(std::vector<std::string> argv, const std::string& display,
                    std::string* out = nullptr) {
  kit::ChildProcess tool(std::move(argv), {"DISPLAY=" + display});
  const std::optional<int> status = tool.wait_exit(30.0);
  if (!status) tool.terminate();
  if (out != nullptr) *out = tool.stdout_text();
  return status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
}

}  // namespace test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_VIEWER_VIRTUAL_DISPLAY_HPP
