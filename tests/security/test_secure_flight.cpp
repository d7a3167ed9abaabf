// The secure flight (issue 7, section 2): pasillo-sim, pasillo-laser,
// pasillo-filter, pasillo-navigator --method nd and pasillo-gateway, every one on
// the secure profile with its own identity (its component name), fly a short
// gallery to the goal without a collision, as on the loopback profile; the
// secure observer follows rt/sim_state, while a plain loopback participant on
// the same domain receives none of it.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "pasillo/msg/SimStatePubSubTypes.h"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"
#include "tests/security/security_material.hpp"
#include "tests/security/test_participant.hpp"

namespace pasillo {
namespace {

using kit::ChildProcess;

using kit::source_path;

bool exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(std::filesystem::symlink_status(path, ec));
}

int exit_code(const std::optional<int>& status) {
  return status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
}

TEST(SecureFlight, TheRealChainOnTheSecureProfileReachesTheGoal) {
  kit::ShmGuard shm;
  sectest::Material material;
  ASSERT_NO_THROW(material = sectest::material());
  const int domain = kit::fresh_domain_id();
  const std::vector<std::string> env = sectest::secure_env(domain, material.genuine);
  sectest::TestParticipant observer(domain, "observer", material.genuine);
  auto states = observer.sample<pasillo::msg::SimStatePubSubType>("rt/sim_state", "telemetry");
  sectest::TestParticipant outsider(domain, "outsider", "");
  auto leaked = outsider.sample<pasillo::msg::SimStatePubSubType>("rt/sim_state", "telemetry");

  const std::string dir = ::testing::TempDir() + "secure-flight-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  ChildProcess sim(
      {PASILLO_SIM, "--scenario", std::string(PASILLO_SECURITY_TEST_DIR) + "/secure_gallery.yaml",
       "--seed", "1", "--laser-link", dir + "/urg", "--link", dir + "/link", "--trajectory",
       dir + "/flight.csv", "--config", source_path("deploy/config/firmware.yaml"),
       "--wait-for-link-s", "40"},
      env);
  ASSERT_TRUE(kit::wait_until([&] { return exists(dir + "/urg") || !sim.running(); }, 30.0));
  ASSERT_TRUE(exists(dir + "/urg")) << sim.stderr_text();
  const std::string config = source_path("deploy/config");
  std::vector<std::unique_ptr<ChildProcess>> chain;
  chain.push_back(
      std::make_unique<ChildProcess>(std::vector<std::string>{PASILLO_LASER, "--port", dir + "/urg",
                                                              "--config", config + "/laser.yaml"},
                                     env));
  chain.push_back(std::make_unique<ChildProcess>(
      std::vector<std::string>{PASILLO_FILTER, "--config", config + "/filter.yaml"}, env));
  chain.push_back(std::make_unique<ChildProcess>(
      std::vector<std::string>{PASILLO_NAVIGATOR, "--method", "nd", "--id", "nav_main", "--config",
                               config + "/navigator.yaml"},
      env));
  chain.push_back(std::make_unique<ChildProcess>(
      std::vector<std::string>{PASILLO_GATEWAY, "--port", dir + "/link", "--transport", "uart",
                               "--config", config + "/gateway.yaml"},
      env));

  const bool finished = kit::wait_until(
      [&] {
        auto last = states->last();
        return (last && last->finished()) || !sim.running();
      },
      90.0);
  const auto status = sim.wait_exit(10.0);
  std::string logs = "--- sim\n" + sim.stderr_text();
  for (auto& p : chain) logs += "--- chain\n" + p->stderr_text();
  ASSERT_TRUE(finished) << logs;
  EXPECT_EQ(exit_code(status), 0) << logs;
  ASSERT_GT(states->count(), 0u) << logs;
  const pasillo::msg::SimState last = *states->last();
  EXPECT_TRUE(last.goal_reached()) << logs;
  EXPECT_FALSE(last.collision()) << logs;
  EXPECT_EQ(leaked->count(), 0u) << "a plain participant received rt/sim_state";
  EXPECT_EQ(leaked->matched(), 0);

  std::smatch m;
  const std::string sim_log = sim.stderr_text();
  ASSERT_TRUE(std::regex_search(
      sim_log, m,
      std::regex("summary outcome=goal success=true time_s=([0-9.]+) distance_m=([0-9.]+) "
                 "min_clearance_m=([0-9.]+) collisions=0 progress=[0-9.]+ "
                 "realtime_factor=([0-9.]+)")))
      << logs;
  std::printf(
      "[ figures  ] secure flight (secure_gallery): time %s s, distance %s m, min clearance %s m, "
      "real-time factor %s, %zu rt/sim_state samples to the observer, %zu to the outsider\n",
      m[1].str().c_str(), m[2].str().c_str(), m[3].str().c_str(), m[4].str().c_str(),
      states->count(), leaked->count());
  for (auto& p : chain) EXPECT_EQ(p->terminate(10.0), std::optional<int>(0)) << p->stderr_text();
  std::filesystem::remove_all(dir);
  EXPECT_TRUE(shm.new_files().empty());
}

}  // namespace
}  // namespace pasillo
