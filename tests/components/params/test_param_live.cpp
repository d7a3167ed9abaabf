// Parameters changed in flight (docs/PARAMS_LIVE.md): two real pasillo-navigator
// processes (nav_active, strength 20, owns rt/yaw_cmd; nav_standby, strength 10) steer
// from scans this test publishes on rt/scan_filtered at 25 Hz; in the middle of it the
// real `pasillo param set nav_active nd.security_distance_m=... nd.margin_m=...` is
// accepted, its ParamEvent is on the bus, every scan still got exactly one command from
// nav_active (each command carries its scan's stamp), the sequence numbers have no gap,
// and every command came from the same writer (no ownership change); an out-of-range set
// is refused with the table's reason and exit status 1, an unknown node times out (3).
#include <gtest/gtest.h>

#include <algorithm>

#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "components/common/dds/topics.hpp"
#include "tests/components/params/steered_flight.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

class ParamLive : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = std::make_unique<kit::LoopbackDomain>("test-param-live");
    events_ = domain_->sample<pasillo::msg::ParamEventPubSubType>(dds::ParamEventsTopic::name,
                                                                  dds::ParamEventsTopic::qos);
    flight_ = std::make_unique<test::SteeredFlight>(*domain_);
    active_ = start({PASILLO_NAVIGATOR, "--id", "nav_active", "--method", "nd", "--strength", "20",
                     "--active-strength", "1020"});
    standby_ = start({PASILLO_NAVIGATOR, "--id", "nav_standby", "--method", "nd", "--strength",
                      "10", "--active-strength", "1010"});
    ASSERT_TRUE(kit::wait_until([&] { return flight_->matched() >= 2; }, 20.0))
        << active_->stderr_text() << standby_->stderr_text();
  }
  void TearDown() override {
    flight_->stop();
    for (auto* p : {&active_, &standby_}) {
      if (*p && (*p)->running()) {
        EXPECT_EQ((*p)->terminate(), 0) << (*p)->stderr_text();
      }
    }
    domain_.reset();  // before the flight: its reader's callback uses it
    flight_.reset();
    EXPECT_TRUE(shm_.new_files().empty()) << "Fast DDS files left in /dev/shm";
  }

  std::unique_ptr<kit::ChildProcess> start(std::vector<std::string> argv) {
    return std::make_unique<kit::ChildProcess>(std::move(argv), domain_->env());
  }

  // `pasillo param ARGS...` to completion: exit status, stdout, stderr.
  struct Run {
    int status;
    std::string out;
    std::string err;
  };
  Run param(std::vector<std::string> args) {
    std::vector<std::string> argv = {PASILLO_CLI, "param"};
    argv.insert(argv.end(), args.begin(), args.end());
    // A node's reply waits for the CLI's discovery: generous on a busy machine (a bound on
    // failure, not a timing; the default 5 s once ran out under a parallel build).
    if (std::find(args.begin(), args.end(), "--timeout") == args.end()) {
      argv.insert(argv.end(), {"--timeout", "20"});
    }
    kit::ChildProcess cli(argv, domain_->env());
    const std::optional<int> status = cli.wait_exit(60.0);
    EXPECT_TRUE(status.has_value()) << "pasillo param did not end";
    const int code = status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
    return Run{code, cli.stdout_text(), cli.stderr_text()};
  }

  kit::ShmGuard shm_;
  std::unique_ptr<kit::LoopbackDomain> domain_;
  std::shared_ptr<kit::Sampler<pasillo::msg::ParamEventPubSubType>> events_;
  std::unique_ptr<test::SteeredFlight> flight_;
  std::unique_ptr<kit::ChildProcess> active_, standby_;
};

TEST_F(ParamLive, SafetyDistanceChangesInFlightWithoutALostCommandOrAnOwnerChange) {
  // Warm up until nav_active owns rt/yaw_cmd at the test's reader; the scans never stop
  // (a pause longer than the 300 ms deadline hands ownership to whoever writes first).
  flight_->start();
  ASSERT_TRUE(flight_->wait_owner("nav_active", 10, 20.0)) << active_->stderr_text();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const std::size_t window = flight_->published();  // judged from this scan on
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const std::size_t before = flight_->published() - window;

  const Run set = param({"set", "nav_active", "nd.security_distance_m=0.5", "nd.margin_m=0.15"});
  EXPECT_EQ(set.status, 0) << set.out << set.err;
  EXPECT_NE(set.out.find("nav_active: accepted"), std::string::npos) << set.out;
  EXPECT_NE(set.out.find("nd.security_distance_m: 0.5"), std::string::npos) << set.out;
  const std::size_t at_change = flight_->published() - window;

  // The event is on the bus: who, what, old -> new.
  ASSERT_TRUE(events_->wait_for(1, 10.0));
  const pasillo::msg::ParamEvent event = *events_->last();
  EXPECT_EQ(event.node(), "nav_active");
  EXPECT_EQ(event.who().rfind("pasillo-param-", 0), 0u) << event.who();
  ASSERT_EQ(event.changes().size(), 2u);
  EXPECT_EQ(event.changes()[0].key(), "nd.security_distance_m");
  EXPECT_EQ(event.changes()[0].old_value(), "0.8");
  EXPECT_EQ(event.changes()[0].new_value(), "0.5");
  EXPECT_EQ(event.changes()[1].key(), "nd.margin_m");
  EXPECT_EQ(event.changes()[1].new_value(), "0.15");

  // Refused: out of range, with the reason on one line, nothing changed.
  const Run bad = param({"set", "nav_active", "nd.security_distance_m=9", "--timeout", "10"});
  EXPECT_EQ(bad.status, 1) << bad.out << bad.err;
  EXPECT_EQ(bad.err,
            "pasillo: nav_active refused: nd.security_distance_m: must be in [0, 5] m, got '9'\n");
  const Run get =
      param({"get", "nav_active", "nd.security_distance_m", "nd.margin_m", "--format", "json"});
  EXPECT_EQ(get.status, 0) << get.err;
  EXPECT_EQ(get.out, "{\"nd.security_distance_m\":\"0.5\",\"nd.margin_m\":\"0.15\"}\n");
  // The standby was not touched.
  const Run standby = param({"get", "nav_standby", "nd.security_distance_m"});
  EXPECT_EQ(standby.out, "nd.security_distance_m: 0.8\n") << standby.status << " " << standby.err;

  std::this_thread::sleep_for(std::chrono::seconds(2));
  flight_->stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the last commands arrive
  // Every scan of the window got exactly one command, from nav_active, through one writer.
  const std::size_t scans = flight_->published() - window;
  const std::size_t judged = flight_->expect_one_command_per_scan(window, "nav_active");
  // No role or strength change in the navigators' own logs.
  EXPECT_EQ(active_->stderr_text().find("strength_applied"), std::string::npos);
  EXPECT_EQ(active_->stderr_text().find("selected"), std::string::npos);
  EXPECT_NE(active_->stderr_text().find("config_applied"), std::string::npos);
  std::printf(
      "[ figures  ] scans %zu (%zu before the set, %zu when it returned), commands from "
      "nav_active %zu, event changes %zu\n",
      scans, before, at_change, judged, event.changes().size());
}

TEST_F(ParamLive, UnknownNodeTimesOutNamingIt) {
  const Run run = param({"list", "nav_missing", "--timeout", "1"});
  EXPECT_EQ(run.status, 3);
  EXPECT_NE(run.err.find("no reply from node 'nav_missing' in 1 s"), std::string::npos) << run.err;
  const Run usage = param({"set", "nav_active", "nd.margin_m"});
  EXPECT_EQ(usage.status, 2);
  EXPECT_NE(usage.err.find("'nd.margin_m' is not KEY=VALUE"), std::string::npos) << usage.err;
}

// The filter's one parameter through the real CLI, saved into a copy of the deployed
// filter.yaml with its comments; out of range refused; load of a dump changes nothing.
TEST(ParamLiveFilter, HalfWindowSetSavedAndRefused) {
  kit::ShmGuard shm;
  const std::string yaml = ::testing::TempDir() + "param-filter-" + std::to_string(::getpid());
  std::string original;
  {
    std::ifstream in(kit::source_path("deploy/config/filter.yaml"));
    std::stringstream text;
    text << in.rdbuf();
    original = text.str();
    std::ofstream(yaml) << original;
  }
  const std::string k2 = "  half_window: 2  # K";
  ASSERT_NE(original.find(k2), std::string::npos) << original;
  {
    kit::LoopbackDomain domain("test-param-filter");
    kit::ChildProcess filter({PASILLO_FILTER, "--config", yaml}, domain.env());
    auto cli = [&](std::vector<std::string> args) {
      std::vector<std::string> argv = {PASILLO_CLI, "param"};
      argv.insert(argv.end(), args.begin(), args.end());
      kit::ChildProcess run(argv, domain.env());
      const std::optional<int> status = run.wait_exit(30.0);
      const int code = status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
      return std::make_pair(code, run.stdout_text() + run.stderr_text());
    };
    auto r = cli({"set", "filter", "median.half_window=3", "--save", "--timeout", "20"});
    EXPECT_EQ(r.first, 0) << r.second << filter.stderr_text();
    r = cli({"set", "filter", "median.half_window=16"});
    EXPECT_EQ(r.first, 1) << r.second;
    EXPECT_NE(r.second.find("filter refused: median.half_window: must be in 0..15"),
              std::string::npos)
        << r.second;
    r = cli({"dump", "filter"});
    // The running values in the file's layout: median first, then the thresholds.
    EXPECT_EQ(r.second.rfind("median:\n  half_window: 3\ndiagnostics:\n", 0), 0u) << r.second;
    const std::string dump = yaml + ".dump";
    std::ofstream(dump) << r.second;
    r = cli({"load", "filter", dump});
    EXPECT_EQ(r.first, 0) << r.second;
    std::remove(dump.c_str());
    EXPECT_EQ(filter.terminate(), 0) << filter.stderr_text();
  }
  std::ifstream in(yaml);
  std::stringstream text;
  text << in.rdbuf();
  // --save changed that one value in place; every other line and comment is the file's.
  std::string expected = original;
  expected.replace(expected.find(k2), k2.size(), "  half_window: 3  # K");
  EXPECT_EQ(text.str(), expected);
  std::remove(yaml.c_str());
  EXPECT_TRUE(shm.new_files().empty());
}

// The gateway (its device absent: it keeps retrying): the keys its link thread reads change
// and are saved into a copy of gateway.yaml with the comments; the link session's are read
// only, with the reason.
TEST(ParamLiveGateway, LinkThreadKeysChangeTheSessionsAreReadOnly) {
  kit::ShmGuard shm;
  const std::string yaml = ::testing::TempDir() + "param-gateway-" + std::to_string(::getpid());
  std::string deployed;
  {
    std::ifstream in(kit::source_path("deploy/config/gateway.yaml"));
    std::stringstream text;
    text << in.rdbuf();
    deployed = text.str();
    std::ofstream(yaml) << deployed;
  }
  {
    kit::LoopbackDomain domain("test-param-gateway");
    kit::ChildProcess gateway({PASILLO_GATEWAY, "--config", yaml, "--port", yaml + ".absent"},
                              domain.env());
    auto cli = [&](std::vector<std::string> args) {
      std::vector<std::string> argv = {PASILLO_CLI, "param"};
      argv.insert(argv.end(), args.begin(), args.end());
      kit::ChildProcess run(argv, domain.env());
      const std::optional<int> status = run.wait_exit(30.0);
      const int code = status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
      return std::make_pair(code, run.stdout_text() + run.stderr_text());
    };
    auto r = cli({"set", "gateway", "timing.max_command_age_ms=500",
                  "reconnect.backoff_max_ms=2000", "--save", "--timeout", "20"});
    EXPECT_EQ(r.first, 0) << r.second << gateway.stderr_text();
    r = cli({"set", "gateway", "timing.deadline_ms=400"});
    EXPECT_EQ(r.first, 1) << r.second;
    EXPECT_NE(r.second.find("gateway refused: timing.deadline_ms: read only"), std::string::npos)
        << r.second;
    EXPECT_EQ(gateway.terminate(), 0) << gateway.stderr_text();
    EXPECT_NE(gateway.stderr_text().find("config_applied max_command_age_ms=500"),
              std::string::npos)
        << gateway.stderr_text();
  }
  std::ifstream in(yaml);
  std::stringstream text;
  text << in.rdbuf();
  std::string expected = deployed;
  expected.replace(expected.find("max_command_age_ms: 300"), 23, "max_command_age_ms: 500");
  expected.replace(expected.find("backoff_max_ms: 5000 "), 21, "backoff_max_ms: 2000 ");
  EXPECT_EQ(text.str(), expected);
  std::remove(yaml.c_str());
  EXPECT_TRUE(shm.new_files().empty());
}

// The laser serves its table read only: the running values, a change refused with why.
TEST(ParamLiveLaser, ListsItsSessionAndRefusesChanges) {
  kit::ShmGuard shm;
  {
    kit::LoopbackDomain domain("test-param-laser");
    kit::ChildProcess laser({PASILLO_LASER, "--port", ::testing::TempDir() + "param-laser-absent",
                             "--wait-for-commands", "--baud", "19200"},
                            domain.env());
    auto cli = [&](std::vector<std::string> args) {
      std::vector<std::string> argv = {PASILLO_CLI, "param"};
      argv.insert(argv.end(), args.begin(), args.end());
      kit::ChildProcess run(argv, domain.env());
      const std::optional<int> status = run.wait_exit(30.0);
      const int code = status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
      return std::make_pair(code, run.stdout_text() + run.stderr_text());
    };
    auto r = cli({"get", "laser", "session.baud", "session.autostart", "--timeout", "20"});
    EXPECT_EQ(r.first, 0) << r.second << laser.stderr_text();
    EXPECT_EQ(r.second, "session.baud: 19200\nsession.autostart: false\n");
    r = cli({"set", "laser", "session.baud=115200"});
    EXPECT_EQ(r.first, 1) << r.second;
    EXPECT_NE(r.second.find("laser refused: session.baud: read only: the SCIP session is set up"),
              std::string::npos)
        << r.second;
    EXPECT_EQ(laser.terminate(), 0) << laser.stderr_text();
  }
  EXPECT_TRUE(shm.new_files().empty());
}

}  // namespace
}  // namespace pasillo
