// The real pasillo-sim flown by the real chain, as on the quadcopter:
// pasillo-laser on the virtual URG-04LX's pty, pasillo-filter, pasillo-navigator
// --method nd, pasillo-gateway --transport uart on the firmware's link pty. The
// gallery flight must reach the goal without a collision (rt/sim_state read
// until finished; time, clearance and the real-time factor are printed), the
// simulator must end by itself with 0 and leave its trajectory; bad input
// exits 2 with one line; SIGTERM ends it cleanly.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "pasillo/msg/SimStatePubSubTypes.h"
#include "pasillo/msg/SimWorldPubSubTypes.h"
#include "sim_test_files.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

using kit::ChildProcess;
using simtest::exists;
using simtest::source_path;

// Starts the laser, filter, ND navigator and uart gateway once the simulator's laser pty
// (made last) exists; false with the simulator's output in *why when it never appears.
bool start_chain(const std::string& dir, const std::vector<std::string>& env, ChildProcess& sim,
                 std::vector<std::unique_ptr<ChildProcess>>* chain, std::string* why) {
  if (!kit::wait_until([&] { return exists(dir + "/urg") || !sim.running(); }, 30.0) ||
      !exists(dir + "/urg")) {
    *why = sim.stdout_text() + sim.stderr_text();
    return false;
  }
  const std::string config = source_path("deploy/config");
  chain->push_back(
      std::make_unique<ChildProcess>(std::vector<std::string>{PASILLO_LASER, "--port", dir + "/urg",
                                                              "--config", config + "/laser.yaml"},
                                     env));
  chain->push_back(std::make_unique<ChildProcess>(
      std::vector<std::string>{PASILLO_FILTER, "--config", config + "/filter.yaml"}, env));
  chain->push_back(std::make_unique<ChildProcess>(
      std::vector<std::string>{PASILLO_NAVIGATOR, "--method", "nd", "--id", "nav_main", "--config",
                               config + "/navigator.yaml"},
      env));
  chain->push_back(std::make_unique<ChildProcess>(
      std::vector<std::string>{PASILLO_GATEWAY, "--port", dir + "/link", "--transport", "uart",
                               "--config", config + "/gateway.yaml"},
      env));
  return true;
}

int exit_code(const std::optional<int>& status) {
  return status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
}

// The thesis's three field tests: a gallery with no obstacles, the way blocked
// with one passable gap, a gallery with two obstacles.
struct Flight {
  const char* family;
  const char* seed;
};
class ThesisFlight : public ::testing::TestWithParam<Flight> {};

TEST_P(ThesisFlight, FlownByTheRealChainReachesTheGoalWithoutCollision) {
  const Flight flight = GetParam();
  const std::string scenario = std::string("sim/scenarios/") + flight.family + ".yaml";
  kit::ShmGuard shm;
  kit::LoopbackDomain domain("sim_flight");
  auto states = domain.sample<pasillo::msg::SimStatePubSubType>("rt/sim_state", "telemetry");
  simtest::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  ChildProcess sim({PASILLO_SIM, "--scenario", source_path(scenario), "--seed", flight.seed,
                    "--laser-link", dir.path() + "/urg", "--link", dir.path() + "/link",
                    "--trajectory", dir.path() + "/flight.csv", "--config",
                    source_path("deploy/config/firmware.yaml"), "--wait-for-link-s", "30"},
                   domain.env());
  std::vector<std::unique_ptr<ChildProcess>> chain;
  std::string why;
  ASSERT_TRUE(start_chain(dir.path(), domain.env(), sim, &chain, &why)) << why;

  // rt/sim_world is transient local: a late reader still gets it.
  auto world = domain.sample<pasillo::msg::SimWorldPubSubType>("rt/sim_world", "state");
  EXPECT_TRUE(world->wait_for(1, 20.0));
  if (world->count() > 0) {
    EXPECT_EQ(world->last()->scenario(), flight.family);
    EXPECT_GE(world->last()->walls().size(), 3u);
    EXPECT_EQ(world->last()->goal().size(), 4u);
  }

  const bool finished = kit::wait_until(
      [&] {
        auto last = states->last();
        return (last && last->finished()) || !sim.running();
      },
      80.0);
  const auto status = sim.wait_exit(10.0);
  const std::string log = sim.stderr_text();
  ASSERT_TRUE(finished) << log;
  EXPECT_EQ(exit_code(status), 0) << log;
  ASSERT_GT(states->count(), 0u) << log;
  const pasillo::msg::SimState last = *states->last();
  EXPECT_TRUE(last.finished());
  EXPECT_TRUE(last.goal_reached()) << log;
  EXPECT_FALSE(last.collision()) << log;
  EXPECT_GT(last.min_clearance_m(), 0.3);  // the F450's footprint radius
  EXPECT_NEAR(last.progress(), 1.0, 1e-9);
  // Published at >= 10 Hz during the flight.
  EXPECT_GE(static_cast<double>(states->count()), 10.0 * last.sim_time_s()) << states->count();

  // One summary line with the figures; the trajectory has a row per 50 ms.
  std::smatch m;
  const std::regex summary(
      "summary outcome=goal success=true time_s=([0-9.]+) distance_m=([0-9.]+) "
      "min_clearance_m=([0-9.]+) collisions=0 progress=[0-9.]+ realtime_factor=([0-9.]+)");
  ASSERT_TRUE(std::regex_search(log, m, summary)) << log;
  std::printf(
      "%s (seed %s) flown by the chain: time %s s, distance %s m, min clearance %s m, "
      "real-time factor %s, %zu rt/sim_state samples\n",
      flight.family, flight.seed, m[1].str().c_str(), m[2].str().c_str(), m[3].str().c_str(),
      m[4].str().c_str(), states->count());
  // Real time by construction: steps are integrated when due, never ahead (a busy machine
  // only makes it skip behind, so the lower bound is loose).
  const double rtf = std::stod(m[4].str());
  EXPECT_GT(std::stod(m[2].str()), 5.0);  // it flew the scenario, not a hop
  EXPECT_GT(rtf, 0.5);
  EXPECT_LT(rtf, 1.01);
  std::ifstream csv(dir.path() + "/flight.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,yaw_rad,yaw_rate_rad_s,pulse_us,", 0), 0u) << header;
  size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_GE(static_cast<double>(rows), 10.0 * last.sim_time_s());

  for (auto& p : chain) EXPECT_EQ(p->terminate(10.0), std::optional<int>(0));
  EXPECT_TRUE(shm.new_files().empty());
}

INSTANTIATE_TEST_SUITE_P(Thesis, ThesisFlight,
                         ::testing::Values(Flight{"gallery", "3"}, Flight{"gap", "3"},
                                           Flight{"two_obstacles", "1"}),
                         [](const ::testing::TestParamInfo<Flight>& param_info) {
                           return std::string(param_info.param.family);
                         });

TEST(SimFlight, BadInputExitsTwoWithOneLine) {
  const std::vector<std::vector<std::string>> cases = {
      {PASILLO_SIM},
      {PASILLO_SIM, "--scenario", "/nonexistent/scenario.yaml"},
      {PASILLO_SIM, "--scenario", source_path("sim/scenarios/gallery.yaml"), "--speed-m-s", "9"},
      {PASILLO_SIM, "--scenario", source_path("sim/scenarios/gallery.yaml"), "--config",
       source_path("sim/scenarios/gallery.yaml")},
      {PASILLO_SIM, "--scenario", source_path("sim/scenarios/gallery.yaml"), "--link",
       "/nonexistent/dir/link"},
  };
  kit::LoopbackDomain domain("sim_bad_input");
  for (const auto& argv : cases) {
    ChildProcess p(argv, domain.env());
    const auto status = p.wait_exit(20.0);
    std::string args;
    for (const auto& a : argv) args += a + " ";
    EXPECT_EQ(exit_code(status), 2) << args << p.stderr_text();
    const std::string err = p.stderr_text();
    EXPECT_EQ(err.rfind("pasillo-sim: ", 0), 0u) << args << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << args << err;
  }
}

TEST(SimFlight, SigtermWhileWaitingForTheLinkEndsCleanly) {
  kit::ShmGuard shm;
  kit::LoopbackDomain domain("sim_sigterm");
  simtest::TempDir dir;
  ChildProcess sim(
      {PASILLO_SIM, "--scenario", source_path("sim/scenarios/gap.yaml"), "--laser-link",
       dir.path() + "/urg", "--link", dir.path() + "/link", "--wait-for-link-s", "60"},
      domain.env());
  ASSERT_TRUE(kit::wait_until([&] { return simtest::exists(dir.path() + "/urg"); }, 30.0))
      << sim.stderr_text();
  EXPECT_TRUE(simtest::exists(dir.path() + "/link"));
  EXPECT_EQ(sim.terminate(10.0), std::optional<int>(0)) << sim.stderr_text();
  EXPECT_FALSE(simtest::exists(dir.path() + "/urg")) << "the pty links are removed";
  EXPECT_FALSE(simtest::exists(dir.path() + "/link"));
  EXPECT_TRUE(shm.new_files().empty());
}

// Standalone: the firmware flies on its own (its SCIP session on the URG pty, its filter and
// navigator with the host's tuned navigator.yaml): no laser, filter or navigator process.
TEST(SimFlight, StandaloneFirmwareFliesTheGapAlone) {
  kit::ShmGuard shm;
  kit::LoopbackDomain domain("sim_standalone");
  simtest::TempDir dir;
  ChildProcess sim(
      {PASILLO_SIM, "--scenario", source_path("sim/scenarios/gap.yaml"), "--seed", "2",
       "--laser-link", dir.path() + "/urg", "--link", dir.path() + "/link", "--standalone",
       "--navigator-config", source_path("deploy/config/navigator.yaml"), "--filter-config",
       source_path("deploy/config/filter.yaml"), "--wait-for-link-s", "20"},
      domain.env());
  const auto code = sim.wait_exit(90.0);
  ASSERT_TRUE(code.has_value()) << sim.stderr_text();
  EXPECT_EQ(*code, 0) << sim.stderr_text();
  const std::string log = sim.stderr_text() + sim.stdout_text();
  EXPECT_NE(log.find("summary outcome=goal success=true"), std::string::npos) << log;
  EXPECT_NE(log.find("collisions=0"), std::string::npos) << log;
  EXPECT_TRUE(shm.new_files().empty());
}

}  // namespace
}  // namespace pasillo
