// deploy/launch/flight_demo.yaml under the real `pasillo launch` on a short
// gallery: the launch ends by itself with the flight (exit 0, pasillo-sim is
// required), leaves the viewer's video and snapshot and the trajectory (all
// non-empty), and no process of the launch outlives it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include "sim_test_files.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

long file_size(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 ? static_cast<long>(st.st_size) : -1;
}

std::vector<pid_t> started_pids(const std::string& out) {
  const std::regex re("started [a-z_]+ \\(pid ([0-9]+)\\)");
  std::vector<pid_t> pids;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator();
       ++it) {
    pids.push_back(static_cast<pid_t>(std::stol((*it)[1])));
  }
  return pids;
}

TEST(FlightDemoLaunch, EndsWithTheFlightAndLeavesVideoSnapshotAndNoProcess) {
  kit::ShmGuard shm;
  const int domain = kit::fresh_domain_id();
  simtest::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string out = dir.path() + "/demo-out";
  kit::ChildProcess launch(
      {PASILLO_CLI, "launch", simtest::source_path("deploy/launch/flight_demo.yaml"), "--arg",
       "scenario=" + std::string(PASILLO_TEST_DIR) + "/short_gallery.yaml", "--arg", "out=" + out,
       "--arg", "time_limit_s=40"},
      kit::component_env(domain, simtest::source_path("deploy/profiles")));
  const auto status = launch.wait_exit(85.0);
  const std::string log = launch.stdout_text() + launch.stderr_text();
  ASSERT_TRUE(status.has_value()) << "the launch did not end with the flight\n" << log;
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      log, m,
      std::regex("summary outcome=goal success=true time_s=([0-9.]+) distance_m=[0-9.]+ "
                 "min_clearance_m=([0-9.]+) collisions=0 progress=[0-9.]+ "
                 "realtime_factor=([0-9.]+)")))
      << log;
  std::printf(
      "flight_demo.yaml on short_gallery: time %s s, min clearance %s m, real-time "
      "factor %s\n",
      m[1].str().c_str(), m[2].str().c_str(), m[3].str().c_str());
  EXPECT_GT(file_size(out + "/flight.avi"), 0) << log;
  EXPECT_GT(file_size(out + "/flight.png"), 0) << log;
  EXPECT_GT(file_size(out + "/trajectory.csv"), 100) << log;
  const std::vector<pid_t> pids = started_pids(launch.stdout_text());
  EXPECT_GE(pids.size(), 7u) << log;  // out, sim, laser, filter, navigator, gateway, viewer
  for (pid_t pid : pids) EXPECT_NE(::kill(pid, 0), 0) << "pid " << pid << " outlived the launch";
  EXPECT_TRUE(shm.new_files().empty());
}

}  // namespace
}  // namespace pasillo
