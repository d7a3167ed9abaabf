// `pasillo sim batch` as a process: JSON summary fields and values, the
// trajectory CSV, the single-scenario mode and one-line errors with exit 2.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/kit/child_process.hpp"

namespace {

struct Result {
  int code = -1;
  std::string out;
  std::string err;
};

Result run(std::vector<std::string> args) {
  args.insert(args.begin(), {PASILLO_CLI, "sim", "batch"});
  pasillo::kit::ChildProcess child(args);
  Result r;
  const auto status = child.wait_exit(120.0);
  if (status && WIFEXITED(*status)) r.code = WEXITSTATUS(*status);
  r.out = child.stdout_text();
  r.err = child.stderr_text();
  return r;
}

TEST(SimBatchCli, JsonSummaryOfAFamily) {
  const Result r = run(
      {"--family", "gallery", "--method", "nd", "--runs", "3", "--seed", "2", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["family"], "gallery");
  EXPECT_EQ(j["method"], "nd");
  EXPECT_EQ(j["seed"], 2);
  EXPECT_EQ(j["runs"], 3);
  EXPECT_EQ(j["successes"], 3);
  EXPECT_DOUBLE_EQ(j["success_rate"].get<double>(), 1.0);
  EXPECT_EQ(j["collisions"], 0);
  EXPECT_GT(j["min_clearance_m"].get<double>(), 0.3);
  EXPECT_GT(j["mean_time_s"].get<double>(), 20.0);
  EXPECT_GT(j["rms_centering_m"].get<double>(), 0.0);
  EXPECT_TRUE(j["failing_seeds"].empty());
  EXPECT_EQ(j["blocked_reported"], 0);
  EXPECT_GT(j["sim_s_per_wall_s"].get<double>(), 1.0);  // faster than real time
}

// The firmware app itself navigates (standalone mode on the simulated URG's bytes): the same
// outcomes as the in-process pipeline on a family where both succeed, and a dead end blocked.
TEST(SimBatchCli, FirmwareNavigatorFliesTheBatch) {
  for (const char* family : {"gallery", "dead_end"}) {
    const Result fw =
        run({"--family", family, "--navigator", "firmware", "--runs", "3", "--format", "json"});
    ASSERT_EQ(fw.code, 0) << fw.err;
    const nlohmann::json j = nlohmann::json::parse(fw.out);
    EXPECT_EQ(j["navigator"], "firmware");
    EXPECT_EQ(j["successes"], 3) << family;
    EXPECT_EQ(j["collisions"], 0) << family;
    if (std::string(family) == "dead_end") {
      EXPECT_EQ(j["blocked_reported"], 3);
    }
  }
  const Result bad = run({"--family", "gallery", "--navigator", "fpga"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--navigator"), std::string::npos) << bad.err;
}

TEST(SimBatchCli, DeadEndFailuresAreListedBySeed) {
  const Result r =
      run({"--family", "dead_end", "--method", "axis", "--runs", "2", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["successes"], 0);
  EXPECT_EQ(j["failing_seeds"], nlohmann::json::array({1, 2}));
  EXPECT_EQ(j["failing_outcomes"]["1"], "collision");
}

TEST(SimBatchCli, ScenarioFileAndTrajectory) {
  const std::string csv = ::testing::TempDir() + "/sim_batch_cli.csv";
  const Result r = run({"--scenario", std::string(PASILLO_SIM_SCENARIO_DIR) + "/pipe.yaml",
                        "--runs", "2", "--trajectory", csv});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("successes        2 / 2"), std::string::npos) << r.out;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,yaw_rad,", 0), 0u);
  size_t rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_GT(rows, 300u);  // ~35 s at 10 scans per second
  std::remove(csv.c_str());
}

TEST(SimBatchCli, BadInputIsOneLineAndExitTwo) {
  const std::string bad = ::testing::TempDir() + "/sim_batch_bad.yaml";
  std::ofstream(bad)
      << "family: x\nwalls:\n  - segment: [0, 0, \"w\", 0]\nstart: {x_m: 0, y_m: 0}\n";
  const std::vector<std::vector<std::string>> cases = {
      {"--family", "no_such_family"},
      {"--scenario", bad},
      {"--family", "gallery", "--scenario", bad},
      {"--family", "gallery", "--method", "spiral"},
      {"--family", "gallery", "--navigator-config", "/nonexistent.yaml"},
  };
  for (const auto& c : cases) {
    const Result r = run(c);
    EXPECT_EQ(r.code, 2) << c[0] << " " << c[1];
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // exactly one line
  }
  const Result r = run({"--scenario", bad});
  EXPECT_NE(r.err.find(bad + ":3: key 'walls[0].segment[2]'"), std::string::npos) << r.err;
  std::remove(bad.c_str());
  // The overrides are checked by the vehicle's parameter table.
  for (const char* speed : {"-0.5", "12"}) {
    const Result s = run({"--family", "gallery", "--runs", "1", "--speed-m-s", speed});
    EXPECT_EQ(s.code, 2) << speed;
    EXPECT_NE(s.err.find("--speed-m-s " + std::string(speed) + ": must be in [0, 10] m/s"),
              std::string::npos)
        << s.err;
  }
  const Result y = run({"--family", "gallery", "--runs", "1", "--max-yaw-rate-rad-s", "0"});
  EXPECT_EQ(y.code, 2);
  EXPECT_NE(y.err.find("--max-yaw-rate-rad-s 0: must be in [0.01, 20] rad/s"), std::string::npos)
      << y.err;
  EXPECT_EQ(run({"--family", "gallery", "--runs", "1", "--speed-m-s", "0.4"}).code, 0);
}

}  // namespace
