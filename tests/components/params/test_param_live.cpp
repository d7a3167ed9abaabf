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
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

using Clock = std::chrono::steady_clock;

// A corridor 3 m wide with a post 1.2 m ahead: ND avoids it, so the safety distance counts.
sensor_msgs::msg::LaserScan corridor_scan(uint64_t stamp_ns) {
  constexpr int kBeams = 681;
  sensor_msgs::msg::LaserScan scan;
  scan.header().stamp().sec(static_cast<int32_t>(stamp_ns / 1000000000u));
  scan.header().stamp().nanosec(static_cast<uint32_t>(stamp_ns % 1000000000u));
  scan.header().frame_id("laser");
  const float min = -2.0943951f;
  const float inc = 4.1887902f / static_cast<float>(kBeams - 1);
  scan.angle_min(min);
  scan.angle_increment(inc);
  scan.angle_max(min + inc * static_cast<float>(kBeams - 1));
  scan.range_min(0.02f);
  scan.range_max(5.6f);
  std::vector<float> ranges(kBeams);
  for (int i = 0; i < kBeams; ++i) {
    const float a = min + inc * static_cast<float>(i);
    const float s = std::fabs(std::sin(a));
    ranges[static_cast<std::size_t>(i)] = s > 0.3f ? std::fmin(1.5f / s, 5.5f) : 5.5f;
    if (a > -0.05f && a < 0.12f) ranges[static_cast<std::size_t>(i)] = 1.2f;
  }
  scan.ranges(ranges);
  return scan;
}

struct Command {
  uint64_t stamp_ns;
  uint32_t sequence;
  std::string source;
  eprosima::fastrtps::rtps::InstanceHandle_t writer;
};

uint64_t ns_of(const builtin_interfaces::msg::Time& t) {
  return uint64_t(uint32_t(t.sec())) * 1000000000u + t.nanosec();
}

class ParamLive : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = std::make_unique<kit::LoopbackDomain>("test-param-live");
    events_ = domain_->sample<pasillo::msg::ParamEventPubSubType>(dds::ParamEventsTopic::name,
                                                                  dds::ParamEventsTopic::qos);
    domain_->node().make_reader<dds::YawCmdTopic>(
        [this](const pasillo::msg::YawCommand& m, const eprosima::fastdds::dds::SampleInfo& info) {
          std::lock_guard<std::mutex> lock(mutex_);
          commands_.push_back(
              Command{ns_of(m.stamp()), m.sequence_number(), m.source(), info.publication_handle});
        });
    scans_ = domain_->node().make_writer<dds::ScanFilteredTopic>();
    active_ = start({PASILLO_NAVIGATOR, "--id", "nav_active", "--method", "nd", "--strength", "20",
                     "--active-strength", "1020"});
    standby_ = start({PASILLO_NAVIGATOR, "--id", "nav_standby", "--method", "nd", "--strength",
                      "10", "--active-strength", "1010"});
    ASSERT_TRUE(kit::wait_until([&] { return scans_->matched() >= 2; }, 20.0))
        << active_->stderr_text() << standby_->stderr_text();
  }
  void TearDown() override {
    stop_scans();
    for (auto* p : {&active_, &standby_}) {
      if (*p && (*p)->running()) {
        EXPECT_EQ((*p)->terminate(), 0) << (*p)->stderr_text();
      }
    }
    domain_.reset();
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

  // Publishes a scan every 40 ms until stop_scans(); their stamps are kept.
  void start_scans() {
    running_ = true;
    publisher_ = std::thread([this] {
      uint64_t stamp = uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                    std::chrono::system_clock::now().time_since_epoch())
                                    .count());
      auto next = Clock::now();
      while (running_) {
        stamp += 40000000u;
        const sensor_msgs::msg::LaserScan scan = corridor_scan(stamp);
        if (scans_->write(scan)) {
          std::lock_guard<std::mutex> lock(mutex_);
          published_.push_back(stamp);
        }
        next += std::chrono::milliseconds(40);
        std::this_thread::sleep_until(next);
      }
    });
  }
  void stop_scans() {
    running_ = false;
    if (publisher_.joinable()) publisher_.join();
  }
  std::size_t published() {
    std::lock_guard<std::mutex> lock(mutex_);
    return published_.size();
  }

  kit::ShmGuard shm_;
  std::unique_ptr<kit::LoopbackDomain> domain_;
  std::shared_ptr<kit::Sampler<pasillo::msg::ParamEventPubSubType>> events_;
  dds::Writer<sensor_msgs::msg::LaserScanPubSubType>* scans_ = nullptr;
  std::unique_ptr<kit::ChildProcess> active_, standby_;
  std::mutex mutex_;
  std::vector<Command> commands_;
  std::vector<uint64_t> published_;
  std::atomic<bool> running_{false};
  std::thread publisher_;
};

TEST_F(ParamLive, SafetyDistanceChangesInFlightWithoutALostCommandOrAnOwnerChange) {
  // Warm up until nav_active owns rt/yaw_cmd at the test's reader; the scans never stop
  // (a pause longer than the 300 ms deadline hands ownership to whoever writes first).
  start_scans();
  ASSERT_TRUE(kit::wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(mutex_);
        return commands_.size() >= 10 && commands_.back().source == "nav_active";
      },
      20.0))
      << active_->stderr_text();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const std::size_t window = published();  // judged from this scan on
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const std::size_t before = published() - window;

  const Run set = param({"set", "nav_active", "nd.security_distance_m=0.5", "nd.margin_m=0.15"});
  EXPECT_EQ(set.status, 0) << set.out << set.err;
  EXPECT_NE(set.out.find("nav_active: accepted"), std::string::npos) << set.out;
  EXPECT_NE(set.out.find("nd.security_distance_m: 0.5"), std::string::npos) << set.out;
  const std::size_t at_change = published() - window;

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
  stop_scans();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the last commands arrive

  std::lock_guard<std::mutex> lock(mutex_);
  // Every scan of the window got exactly one command, from nav_active, through one writer.
  const std::set<uint64_t> scans(published_.begin() + static_cast<std::ptrdiff_t>(window),
                                 published_.end());
  std::vector<Command> judged;
  for (const Command& c : commands_) {
    if (c.stamp_ns >= *scans.begin()) judged.push_back(c);
  }
  ASSERT_FALSE(judged.empty());
  std::set<uint64_t> commanded;
  for (const Command& c : judged) {
    EXPECT_EQ(c.source, "nav_active");
    EXPECT_EQ(c.writer, judged.front().writer) << "the rt/yaw_cmd writer changed";
    EXPECT_TRUE(commanded.insert(c.stamp_ns).second) << "two commands for one scan";
  }
  EXPECT_EQ(commanded, scans) << "a scan without its command (or a command without a scan)";
  for (std::size_t i = 1; i < judged.size(); ++i) {
    EXPECT_EQ(judged[i].sequence, judged[i - 1].sequence + 1) << "sequence gap at " << i;
  }
  // No role or strength change in the navigators' own logs.
  EXPECT_EQ(active_->stderr_text().find("strength_applied"), std::string::npos);
  EXPECT_EQ(active_->stderr_text().find("selected"), std::string::npos);
  EXPECT_NE(active_->stderr_text().find("config_applied"), std::string::npos);
  std::printf(
      "[ figures  ] scans %zu (%zu before the set, %zu when it returned), commands from "
      "nav_active %zu, event changes %zu\n",
      scans.size(), before, at_change, judged.size(), event.changes().size());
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
