// `pasillo nav replay` and `pasillo nav offline FILE.mcap` as real processes over
// recordings built from the real log exp1.dat (flight_recording.hpp): the
// recorded configuration reproduces every set-point bit for bit, another one is
// found diverging at the first scan where the core pipeline's set-points differ,
// nav offline reads the recording as it reads the log, and bad input is one line.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/components/replay/flight_recording.hpp"
#include "tests/kit/child_process.hpp"

namespace {

namespace kit = pasillo::kit;
namespace rt = pasillo::replay_test;
using nlohmann::json;

const std::string kCli = PASILLO_CLI;
const std::string kConfigA = std::string(PASILLO_SOURCE_DIR) + "/deploy/config/navigator.yaml";

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

CliRun run_cli(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kCli};
  argv.insert(argv.end(), args.begin(), args.end());
  kit::ChildProcess child(argv);
  CliRun result;
  const std::optional<int> status = child.wait_exit(120.0);
  if (status && WIFEXITED(*status)) result.status = WEXITSTATUS(*status);
  result.out = child.stdout_text();
  result.err = child.stderr_text();
  return result;
}

// Scratch files named by process and test (CTest runs the cases as parallel processes).
std::string scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return ::testing::TempDir() + "/pasillo_replay_" + std::to_string(getpid()) + "_" + info->name() +
         "_" + name;
}

// Configuration B: A with twice the ND gap hysteresis margin.
std::string write_config_b() {
  std::ifstream in(kConfigA);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = yaml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) yaml.replace(at, from.size(), to);
  };
  replace("hysteresis_margin_rad: 0.15", "hysteresis_margin_rad: 0.3");
  const std::string path = scratch("b.yaml");
  std::ofstream(path) << yaml;
  return path;
}

pasillo::core::NavigatorConfig config_b_struct() {
  pasillo::core::NavigatorConfig c;  // deploy/config/navigator.yaml holds the defaults
  c.nd.hysteresis_margin_rad = 0.3f;
  return c;
}

class NavReplay : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = scratch("flight.mcap");
    ASSERT_TRUE(rt::write_flight(path_, rt::FlightPlan(), &flight_));
    ASSERT_EQ(flight_.scans, 756u);
  }
  void TearDown() override { std::remove(path_.c_str()); }
  std::string path_;
  rt::Flight flight_;
};

TEST_F(NavReplay, RecordedConfigurationReproducesEveryCommandBitForBit) {
  const CliRun run = run_cli(
      {"nav", "replay", path_, "--config", kConfigA, "--source", "nav_a", "--format", "json"});
  ASSERT_EQ(run.status, 0) << run.err << run.out;
  const json j = json::parse(run.out);
  EXPECT_EQ(j["scans"], flight_.scans);
  EXPECT_EQ(j["commands"], flight_.commands);
  EXPECT_EQ(j["paired"], flight_.commands);
  EXPECT_EQ(j["exact"], flight_.commands);
  EXPECT_EQ(j["agree_share"], 1.0);
  EXPECT_EQ(j["fed"], flight_.consumed.size());
  EXPECT_EQ(j["not_consumed"], flight_.scans - flight_.consumed.size());
  EXPECT_EQ(j["held_copies"], flight_.held_copies);
  EXPECT_EQ(j["unpaired_commands"], 0);
  EXPECT_EQ(j["sequence_gaps"], 0);
  EXPECT_EQ(j["max_error_rad"], 0.0);
  EXPECT_TRUE(j["first_divergence"].is_null());
  EXPECT_EQ(j["other_sources"], json::array({"nav_b"}));
}

TEST_F(NavReplay, CsvRowsCarryTheRecordedAndReplayedFloats) {
  const CliRun run = run_cli(
      {"nav", "replay", path_, "--config", kConfigA, "--source", "nav_a", "--format", "csv"});
  ASSERT_EQ(run.status, 0) << run.err;
  std::istringstream rows(run.out);
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line.rfind("scan,stamp_s,fed,rejected,recorded_yaw_rad,replayed_yaw_rad", 0), 0u);
  std::size_t fed = 0, i = 0;
  while (std::getline(rows, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) f.push_back(cell);
    ASSERT_GE(f.size(), 6u) << line;
    if (f[2] != "1") continue;
    ASSERT_LT(fed, flight_.yaw.size());
    EXPECT_EQ(std::stof(f[4]), flight_.yaw[fed]) << line;  // %.9g reads back bit for bit
    EXPECT_EQ(std::stof(f[5]), flight_.yaw[fed]) << line;
    ++fed;
    ++i;
  }
  EXPECT_EQ(fed, flight_.consumed.size());
  EXPECT_NE(run.err.find("bit-identical (100.0 %)"), std::string::npos) << run.err;
}

TEST_F(NavReplay, AnotherConfigurationDivergesAtTheFirstScanWhereThePipelineDiffers) {
  const std::vector<float> b = rt::steer_consumed(rt::kExp1, flight_.consumed, config_b_struct());
  ASSERT_EQ(b.size(), flight_.yaw.size());
  std::size_t first = 0, differing = 0;
  bool found = false;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b[k] == flight_.yaw[k]) continue;
    ++differing;
    if (!found) first = k;
    found = true;
  }
  ASSERT_TRUE(found) << "configuration B steers exp1.dat like A: choose another B";
  const std::string config_b = write_config_b();
  const CliRun run = run_cli(
      {"nav", "replay", path_, "--config", config_b, "--source", "nav_a", "--format", "json"});
  std::remove(config_b.c_str());
  ASSERT_EQ(run.status, 1) << run.err << run.out;
  const json j = json::parse(run.out);
  const json& d = j["first_divergence"];
  EXPECT_EQ(d["scan"], flight_.consumed[first]);
  EXPECT_EQ(d["recorded_yaw_rad"].get<float>(), flight_.yaw[first]);
  EXPECT_EQ(d["replayed_yaw_rad"].get<float>(), b[first]);
  EXPECT_EQ(j["paired"].get<std::size_t>() - j["exact"].get<std::size_t>(), differing);
  std::printf(
      "config B: first divergence at scan %zu (t %.3f s), %zu of %zu set-points differ, "
      "max error %.4f rad\n",
      d["scan"].get<std::size_t>(), d["t_s"].get<double>(), differing, b.size(),
      j["max_error_rad"].get<double>());
}

TEST_F(NavReplay, ToleranceAndPictures) {
  const std::string svg = scratch("yaw.svg"), png = scratch("yaw.png");
  const std::string config_b = write_config_b();
  const CliRun run = run_cli({"nav", "replay", path_, "--config", config_b, "--source", "nav_a",
                              "--tolerance", "10", "--svg", svg, "--png", png});
  std::remove(config_b.c_str());
  EXPECT_EQ(run.status, 0) << run.err << run.out;  // every error is below 10 rad
  EXPECT_NE(run.out.find("first divergence  none"), std::string::npos) << run.out;
  std::ifstream s(svg);
  std::string head;
  std::getline(s, head);
  EXPECT_EQ(head.rfind("<svg", 0), 0u) << head;
  std::ifstream p(png, std::ios::binary);
  char magic[8] = {};
  p.read(magic, 8);
  EXPECT_EQ(std::memcmp(magic, "\x89PNG\r\n\x1a\n", 8), 0);
  std::remove(svg.c_str());
  std::remove(png.c_str());
}

TEST_F(NavReplay, FeedingEveryScanIsAWhatIfNotTheFlight) {
  const CliRun run = run_cli({"nav", "replay", path_, "--config", kConfigA, "--source", "nav_a",
                              "--feed", "all", "--format", "json"});
  ASSERT_NE(run.status, 2) << run.err;
  const json j = json::parse(run.out);
  EXPECT_EQ(j["fed"], flight_.scans);
  EXPECT_EQ(j["paired"], flight_.commands);
  // The scans nav_a missed move its rate limit's reference and its ND hysteresis.
  EXPECT_LT(j["exact"].get<std::size_t>(), flight_.commands);
  std::printf("--feed all: %zu/%zu bit-identical, first divergence %s\n",
              j["exact"].get<std::size_t>(), j["paired"].get<std::size_t>(),
              j["first_divergence"].dump().c_str());
}

TEST_F(NavReplay, OtherNavigatorReplaysWithItsMethod) {
  const CliRun run = run_cli({"nav", "replay", path_, "--config", kConfigA, "--source", "nav_b",
                              "--method", "axis", "--format", "json"});
  ASSERT_EQ(run.status, 0) << run.err << run.out;
  const json j = json::parse(run.out);
  EXPECT_EQ(j["exact"], flight_.scans);
  EXPECT_EQ(j["not_consumed"], 0);
}

TEST(NavReplaySelect, RecordedMethodSwitchIsFollowed) {
  rt::FlightPlan plan;
  plan.switch_at = 300;
  rt::Flight flight;
  const std::string path = scratch("switch.mcap");
  ASSERT_TRUE(rt::write_flight(path, plan, &flight));
  const CliRun run = run_cli(
      {"nav", "replay", path, "--config", kConfigA, "--source", "nav_a", "--format", "json"});
  EXPECT_EQ(run.status, 0) << run.err << run.out;
  const json j = json::parse(run.out);
  EXPECT_EQ(j["exact"], flight.commands);
  EXPECT_EQ(j["selections"], 1);
  // Fixing the method ignores the selection: the potential-field part diverges.
  const CliRun fixed = run_cli({"nav", "replay", path, "--config", kConfigA, "--source", "nav_a",
                                "--method", "nd", "--format", "json"});
  EXPECT_EQ(fixed.status, 1) << fixed.err;
  const json f = json::parse(fixed.out);
  EXPECT_GE(f["first_divergence"]["scan"].get<std::size_t>(), 300u);
  std::remove(path.c_str());
}

// Scans the navigator navigated without writing a command (telemetry-only) are
// fed: their telemetry proves it, and leaving them out would change the history
// (rate limit reference, ND hysteresis) the next commands come from. The
// sequence numbers show no gap.
TEST(NavReplayTelemetry, TelemetryOnlyScansAreFed) {
  rt::FlightPlan plan;
  plan.telemetry_only_every = 50;
  rt::Flight flight;
  const std::string path = scratch("telemetry.mcap");
  ASSERT_TRUE(rt::write_flight(path, plan, &flight));
  ASSERT_GT(flight.telemetry_only, 10u);
  const CliRun run = run_cli(
      {"nav", "replay", path, "--config", kConfigA, "--source", "nav_a", "--format", "json"});
  EXPECT_EQ(run.status, 0) << run.err << run.out;
  const json j = json::parse(run.out);
  EXPECT_EQ(j["fed"], flight.consumed.size());
  EXPECT_EQ(j["fed_without_command"], flight.telemetry_only);
  EXPECT_EQ(j["paired"], flight.commands);
  EXPECT_EQ(j["exact"], flight.commands);
  EXPECT_EQ(j["sequence_gaps"], 0);
  std::printf("telemetry-only: %zu scans fed without a command, %zu/%zu commands bit-identical\n",
              flight.telemetry_only, j["exact"].get<std::size_t>(), flight.commands);
  std::remove(path.c_str());
}

// nav offline over the recording's /scan equals nav offline over exp1.dat itself,
// row for row, bit for bit; over /scan_filtered (navigator stage only) too, the
// filter being the same. exp1.dat has four stamps on an exact half millisecond
// (scans 185, 202, 415, 483): they once rounded one way from the log's seconds and
// the other from the ROS stamp (core::seconds_to_ms now splits as a ROS stamp does).
TEST_F(NavReplay, NavOfflineOnTheRecordingEqualsTheSourceLog) {
  const auto rows_of = [](const std::string& csv) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) f.push_back(cell);
      rows.push_back(f);
    }
    return rows;
  };
  const CliRun log = run_cli({"nav", "offline", rt::kExp1, "--format", "csv"});
  const CliRun rec = run_cli({"nav", "offline", path_, "--format", "csv"});
  const CliRun filtered =
      run_cli({"nav", "offline", path_, "--format", "csv", "--scan-topic", "/scan_filtered"});
  ASSERT_EQ(log.status, 0) << log.err;
  ASSERT_EQ(rec.status, 0) << rec.err;
  ASSERT_EQ(filtered.status, 0) << filtered.err;
  const auto expected = rows_of(log.out);
  ASSERT_EQ(expected.size(), 756u);
  const auto same_rows = [&](const std::vector<std::vector<std::string>>& got, const char* what) {
    ASSERT_EQ(got.size(), expected.size()) << what;
    std::size_t differ = 0, ties = 0;
    for (std::size_t k = 0; k < got.size(); ++k) {
      const std::vector<std::string>& g = got[k];
      const std::vector<std::string>& e = expected[k];
      ASSERT_GE(g.size(), 4u);
      ASSERT_GE(e.size(), 4u);
      ties += std::llround(std::stod(e[1]) * 1e6) % 1000 == 500;
      const bool differs = g[2] != e[2] || g[3] != e[3];  // yaw_rad (all bits), situation
      EXPECT_FALSE(differs) << what << ": row " << k << " differs (" << g[2] << " vs the log's "
                            << e[2] << ")";
      differ += differs;
    }
    EXPECT_EQ(ties, 4u);
    std::printf("nav offline %s: %zu of %zu rows identical to the log's\n", what,
                got.size() - differ, got.size());
  };
  same_rows(rows_of(rec.out), "/scan");
  same_rows(rows_of(filtered.out), "/scan_filtered");
  EXPECT_NE(rec.err.find("mcap /scan"), std::string::npos) << rec.err;
  EXPECT_NE(filtered.err.find("median filter skipped"), std::string::npos) << filtered.err;
}

TEST(NavReplayBadInput, OneLineNamingTheFileOrOption) {
  rt::FlightPlan plan;
  plan.with_scans = false;
  rt::Flight flight;
  const std::string no_scans = scratch("no_scans.mcap");
  const std::string good = scratch("good.mcap");
  ASSERT_TRUE(rt::write_flight(no_scans, plan, &flight));
  ASSERT_TRUE(rt::write_flight(good, rt::FlightPlan(), &flight));
  kit::expect_refused({
      {{kCli, "nav", "offline", no_scans}, no_scans + ": no /scan messages"},
      {{kCli, "nav", "replay", no_scans}, no_scans + ": no /scan_filtered messages"},
      {{kCli, "nav", "replay", good}, good + ": /yaw_cmd has several sources (nav_a, nav_b)"},
      {{kCli, "nav", "replay", good, "--source", "nav_c"},
       "--source nav_c: " + good + " has no /yaw_cmd from it (sources: nav_a, nav_b)"},
      {{kCli, "nav", "replay", good, "--method", "spiral"}, "--method"},
      {{kCli, "nav", "replay", good, "--source", "nav_a", "--config", "/nonexistent/nav.yaml"},
       "/nonexistent/nav.yaml"},
      {{kCli, "nav", "replay", rt::kExp1}, rt::kExp1 + ": not an MCAP recording"},
      {{kCli, "nav", "replay", "/nonexistent/flight.mcap"}, "/nonexistent/flight.mcap"},
      {{kCli, "nav", "replay", good, "--tolerance", "-1"}, "--tolerance"},
      {{kCli, "nav", "replay", good, "--source", "nav_a", "--svg", "/nonexistent/yaw.svg"},
       "--svg: cannot write /nonexistent/yaw.svg"},
  });
  std::remove(no_scans.c_str());
  std::remove(good.c_str());
}

}  // namespace
