// pasillo-sim's live parameters (node "sim", docs/PARAMS_LIVE.md) through the real
// `pasillo param` against a running pasillo-sim (holding still, waiting for its link):
// list and get show the scenario's models and the pilot; a set of the speed and the
// laser's noise is accepted, taken by the flight loop and published on rt/param_events;
// the vehicle's dynamics and the pilot are refused as read only, an out-of-range rate
// with the table's reason, and --save is refused (no file to write).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <optional>
#include <string>
#include <vector>

#include "components/common/dds/topics.hpp"
#include "sim_test_files.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

using kit::ChildProcess;
using simtest::source_path;

struct CliRun {
  int status;
  std::string out;
  std::string err;
};

// `pasillo param ARGS... --timeout 20` to completion (a bound on failure on a busy machine).
CliRun param(const kit::LoopbackDomain& domain, std::vector<std::string> args) {
  std::vector<std::string> argv = {PASILLO_CLI, "param"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--timeout", "20"});
  ChildProcess cli(argv, domain.env());
  const std::optional<int> status = cli.wait_exit(60.0);
  EXPECT_TRUE(status.has_value()) << "pasillo param did not end";
  return CliRun{status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1, cli.stdout_text(),
                cli.stderr_text()};
}

TEST(SimParams, ListGetSetThroughTheCli) {
  kit::ShmGuard shm;
  {
    kit::LoopbackDomain domain("sim_params");
    auto events = domain.sample<pasillo::msg::ParamEventPubSubType>(dds::ParamEventsTopic::name,
                                                                    dds::ParamEventsTopic::qos);
    simtest::TempDir dir;
    ChildProcess sim({PASILLO_SIM, "--scenario", source_path("sim/scenarios/gap.yaml"),
                      "--laser-link", dir.path() + "/urg", "--link", dir.path() + "/link",
                      "--speed-m-s", "0.6", "--wait-for-link-s", "120"},
                     domain.env());
    ASSERT_TRUE(kit::wait_until([&] { return simtest::exists(dir.path() + "/urg"); }, 30.0))
        << sim.stderr_text();

    const CliRun list = param(domain, {"list", "sim"});
    ASSERT_EQ(list.status, 0) << list.err;
    for (const char* key : {"vehicle.speed_m_s", "vehicle.yaw_lag_s", "sensor.sigma_near_m",
                            "sensor.error_rate", "pilot.reaction_s"}) {
      EXPECT_NE(list.out.find(key), std::string::npos) << key << "\n" << list.out;
    }
    const CliRun get = param(domain, {"get", "sim", "vehicle.speed_m_s", "pilot.reaction_s",
                                      "sensor.spurious_rate", "--format", "json"});
    EXPECT_EQ(get.status, 0) << get.err;
    EXPECT_EQ(get.out,
              "{\"vehicle.speed_m_s\":\"0.6\",\"pilot.reaction_s\":\"1\","
              "\"sensor.spurious_rate\":\"0.002\"}\n")
        << "the scenario's (gap.yaml)";

    const CliRun set =
        param(domain, {"set", "sim", "vehicle.speed_m_s=0.8", "sensor.spurious_rate=0.05"});
    EXPECT_EQ(set.status, 0) << set.out << set.err;
    EXPECT_NE(set.out.find("sim: accepted"), std::string::npos) << set.out;
    ASSERT_TRUE(events->wait_for(1, 20.0));
    const pasillo::msg::ParamEvent e = *events->last();
    EXPECT_EQ(e.node(), "sim");
    ASSERT_EQ(e.changes().size(), 2u);
    EXPECT_EQ(e.changes()[0].key(), "vehicle.speed_m_s");
    EXPECT_EQ(e.changes()[0].old_value(), "0.6");
    EXPECT_EQ(e.changes()[0].new_value(), "0.8");
    EXPECT_EQ(e.changes()[1].key(), "sensor.spurious_rate");
    EXPECT_TRUE(kit::wait_until(
        [&] { return sim.stderr_text().find("params_applied speed_m_s=0.8") != std::string::npos; },
        10.0))
        << sim.stderr_text();

    const std::vector<std::pair<std::string, std::string>> refused = {
        {"vehicle.yaw_lag_s=0.3",
         "vehicle.yaw_lag_s: read only: the vehicle model is fixed at start"},
        {"pilot.reaction_s=2", "pilot.reaction_s: read only: the pilot model is fixed at start"},
        {"sensor.error_rate=2", "sensor.error_rate: must be in [0, 1], got '2'"},
    };
    for (const auto& r : refused) {
      const CliRun bad = param(domain, {"set", "sim", r.first});
      EXPECT_EQ(bad.status, 1) << r.first << ": " << bad.out << bad.err;
      EXPECT_NE(bad.err.find("pasillo: sim refused: " + r.second), std::string::npos) << bad.err;
    }
    const CliRun save = param(domain, {"set", "sim", "sensor.error_rate=0.01", "--save"});
    EXPECT_EQ(save.status, 1) << save.out << save.err;
    const CliRun after = param(domain, {"get", "sim", "vehicle.speed_m_s", "sensor.error_rate"});
    EXPECT_EQ(after.out, "vehicle.speed_m_s: 0.8\nsensor.error_rate: 0.002\n") << after.err;
    EXPECT_EQ(events->count(), 1u) << "refusals publish nothing";
    EXPECT_EQ(sim.terminate(10.0), std::optional<int>(0)) << sim.stderr_text();
  }
  EXPECT_TRUE(shm.new_files().empty()) << "Fast DDS files left in /dev/shm";
}

}  // namespace
}  // namespace pasillo
