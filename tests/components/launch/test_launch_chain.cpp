// deploy/launch/replay.yaml under the real `pasillo launch`: the emulator, laser,
// filter and navigator come up and command rt/yaw_cmd; a crashed navigator is
// restarted; SIGINT leaves no process and no /dev/shm file behind.
#include <gtest/gtest.h>
#include <signal.h>

#include <regex>
#include <string>
#include <vector>

#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace {

using pasillo::kit::ChildProcess;
using pasillo::kit::LoopbackDomain;
using pasillo::kit::wait_until;

// pid of the last "started NAME (pid N)" line.
pid_t last_pid(const std::string& out, const std::string& name) {
  const std::regex re("started " + name + " \\(pid ([0-9]+)\\)");
  pid_t pid = -1;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator();
       ++it) {
    pid = static_cast<pid_t>(std::stol((*it)[1]));
  }
  return pid;
}

TEST(LaunchChain, ReplayLaunchFileCommandsYawRestartsACrashAndStopsClean) {
  pasillo::kit::ShmGuard shm;
  LoopbackDomain domain("launch_chain");
  auto yaw = domain.sample<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
  ChildProcess launch(
      {PASILLO_CLI, "launch", std::string(PASILLO_SOURCE_DIR) + "/deploy/launch/replay.yaml",
       "--arg", "method=potential"},
      domain.env());
  ASSERT_TRUE(wait_until([&] { return yaw->count() >= 10; }, 60.0)) << launch.stdout_text();
  EXPECT_EQ(yaw->last()->source(), "nav_main");
  EXPECT_EQ(yaw->last()->method(), 1);  // METHOD_POTENTIAL, from --arg
  const std::string out = launch.stdout_text();
  for (const char* name : {"urg", "laser", "filter", "navigator"}) {
    EXPECT_GT(last_pid(out, name), 0) << name << "\n" << out;
  }
  EXPECT_NE(out.find("[laser] "), std::string::npos) << "component logs are prefixed";

  // kill -9 the navigator: the launcher restarts it and commands resume.
  const pid_t navigator = last_pid(out, "navigator");
  ASSERT_EQ(::kill(navigator, SIGKILL), 0);
  ASSERT_TRUE(
      wait_until([&] { return last_pid(launch.stdout_text(), "navigator") != navigator; }, 30.0))
      << launch.stdout_text();
  const std::size_t before = yaw->count();
  EXPECT_TRUE(wait_until([&] { return yaw->count() >= before + 10; }, 60.0))
      << launch.stdout_text();

  std::vector<pid_t> pids;
  for (const char* name : {"urg", "laser", "filter", "navigator"})
    pids.push_back(last_pid(launch.stdout_text(), name));
  launch.signal(SIGINT);
  const auto status = launch.wait_exit(60.0);
  ASSERT_TRUE(status.has_value()) << launch.stdout_text();
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << launch.stdout_text();
  for (pid_t pid : pids) EXPECT_NE(::kill(pid, 0), 0) << "pid " << pid << " outlived the launch";
  // Every component ended on SIGTERM by itself (no SIGKILL needed).
  EXPECT_EQ(launch.stdout_text().find("ignored SIGTERM"), std::string::npos)
      << launch.stdout_text();
  EXPECT_TRUE(shm.new_files().empty());
}

}  // namespace
