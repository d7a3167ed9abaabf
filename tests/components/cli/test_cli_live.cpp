// The live `pasillo` commands as real processes over loopback DDS, on a fresh domain per
// test, against this test's own participant: echo/pub round trips of every topic type
// (with the documented NaN/inf handling), topic list, topic hz, laser commands, navigator
// selection, bad input (exit 2, one line) and SIGINT (exit 0). Timeouts are generous and
// rate checks loose, so that a loaded 2-core machine passes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/node.hpp"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/NavigatorSelectPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/kit/child_process.hpp"

namespace pasillo {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;
const std::string kCli = PASILLO_CLI;
const std::string kProfiles = std::string(PASILLO_SOURCE_DIR) + "/deploy/profiles";
constexpr double kProcessTimeoutS = 60.0;  // a CLI run that should end [s]
constexpr const char* kWaitS = "30";       // what the CLI may wait for a match [s]

bool wait_until(const std::function<bool()>& pred, double timeout_s) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (!pred()) {
    if (Clock::now() >= end) return pred();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The value of key=VALUE in a line, NaN when absent.
double field(const std::string& line, const std::string& key) {
  const std::string tag = " " + key + "=";
  const std::size_t at = (" " + line).find(tag);
  if (at == std::string::npos) return std::nan("");
  return std::stod(line.substr(at + tag.size() - 1));
}

struct CliRun {
  int status = -1;  // exit code, -1 when killed or still running at the timeout
  std::string out;
  std::string err;
};

class CliLive : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = kit::fresh_domain_id();
    env_ = kit::component_env(domain_, kProfiles);
  }

  void TearDown() override {
    node_.reset();
    for (auto& child : children_) {
      if (child->running()) {
        ADD_FAILURE() << "still running: pid " << child->pid();
        child->terminate();
      }
    }
    children_.clear();
    EXPECT_TRUE(shm_.new_files().empty()) << "Fast DDS files left in /dev/shm";
  }

  // This test's participant on the test's domain, named `name` when made (the CLI's laser
  // and nav select wait for a reader of the component's participant: pasillo-laser...).
  dds::Node& node(const std::string& name = "cli-live-test") {
    if (!node_) {
      dds::NodeOptions options;
      options.name = name;
      options.profiles_dir = kProfiles;
      options.domain_id = domain_;
      node_ = std::make_unique<dds::Node>(options);
    }
    return *node_;
  }

  // Starts `pasillo args...` in the background.
  kit::ChildProcess& start(const std::vector<std::string>& args) {
    std::vector<std::string> argv{kCli};
    argv.insert(argv.end(), args.begin(), args.end());
    children_.push_back(std::make_unique<kit::ChildProcess>(argv, env_));
    return *children_.back();
  }

  // Waits for a started process to end.
  static CliRun finish(kit::ChildProcess& child, double timeout_s = kProcessTimeoutS) {
    CliRun result;
    const std::optional<int> status = child.wait_exit(timeout_s);
    if (status && WIFEXITED(*status)) result.status = WEXITSTATUS(*status);
    if (!status) {
      ADD_FAILURE() << "pasillo did not end within " << timeout_s << " s";
      child.terminate();
    }
    result.out = child.stdout_text();
    result.err = child.stderr_text();
    return result;
  }

  // Runs `pasillo args...` to its end.
  CliRun run(const std::vector<std::string>& args) { return finish(start(args)); }

  kit::ShmGuard shm_;
  int domain_ = 0;
  std::vector<std::string> env_;
  std::vector<std::unique_ptr<kit::ChildProcess>> children_;
  std::unique_ptr<dds::Node> node_;
};

// ---- (1) echo and pub round-trip every topic type -------------------------------------

struct RoundTrip {
  const char* topic;
  const char* message;  // complete: every field, so that echo prints exactly this
  bool best_effort;     // a single sample may be lost: publish until echo has one
};

const RoundTrip kRoundTrips[] = {
    {"rt/scan",
     R"({"header":{"stamp":{"sec":1700000000,"nanosec":250000000},"frame_id":"laser"},
         "angle_min":-2.0862,"angle_max":2.0923,"angle_increment":0.0061359,
         "time_increment":0.0001,"scan_time":0.1,"range_min":0.02,"range_max":5.6,
         "ranges":[0.5,1.25,3.75],"intensities":[10.0,20.5,30.0]})",
     true},
    {"rt/scan_filtered",
     R"({"header":{"stamp":{"sec":-3,"nanosec":999999999},"frame_id":"base"},
         "angle_min":-0.5,"angle_max":0.5,"angle_increment":0.5,"time_increment":0.0,
         "scan_time":0.1,"range_min":0.02,"range_max":5.6,"ranges":[1.0,2.0,3.0],
         "intensities":[]})",
     true},
    {"rt/yaw_cmd",
     R"({"stamp":{"sec":12,"nanosec":345},"yaw_rad":-0.125,"yaw_rate_limit_rad_s":0.5,
         "method":2,"situation":1,"source":"nav-a","sequence_number":42})",
     false},
    {"rt/nav_telemetry",
     R"({"stamp":{"sec":7,"nanosec":8},"source":"nav-b","method":1,"situation":2,
         "axis_valid":true,"axis_angle_rad":0.3,"axis_confidence":0.9,"nearest_m":0.75,
         "gaps":[{"end_lo":{"x_m":1.0,"y_m":-0.5},"end_hi":{"x_m":1.5,"y_m":0.5},
                  "width_m":1.1,"direction_rad":0.2,"candidate":true},
                 {"end_lo":{"x_m":2.0,"y_m":1.0},"end_hi":{"x_m":2.5,"y_m":1.5},
                  "width_m":0.4,"direction_rad":-0.7,"candidate":false}],
         "chosen_gap":0,"chosen_point":{"x_m":1.25,"y_m":0.0},"target_yaw_rad":0.2,
         "yaw_rad":0.15,"compute_us":321,
         "grid":{"rows":2,"cols":2,"x_min_m":-1.0,"y_min_m":-1.0,"cell_m":0.5,
                 "values":[0.0,0.25,0.5,1.0]},
         "sequence_number":4294967295,"obstacles":[{"x_m":0.5,"y_m":-0.25}]})",
     true},
    {"rt/nav_select", R"({"target":"nav-a","method":1,"active":true,"strength":-1})", false},
    {"rt/laser_cmd", R"({"stamp":{"sec":3,"nanosec":4},"command":3})", false},
    {"rt/laser_state",
     R"({"stamp":{"sec":5,"nanosec":6},"state":2,"frames_good":100,"frames_bad":2,
         "open_failures":3,"device":"/dev/ttyACM0","error":"checksum ü"})",
     false},
    {"rt/firmware_telemetry",
     R"({"stamp":{"sec":1700000000,"nanosec":5},"mode":1,"laser_state":2,"flags":3,
         "failsafe":true,"pulse_us":1616,"setpoint_age_ms":65535,"watchdog_trips":7,
         "frames_good":123456,"frames_bad":9,"uptime_ms":4000000000,"link_sequence":65535,
         "received":44,"sequence_gaps":2})",
     true},
    {"rt/link_status",
     R"({"stamp":{"sec":3,"nanosec":4},"transport":"xbee","device":"/dev/ttyUSB0",
         "connected":true,"reconnects":1,"frames_sent":100,"frames_good":90,"frames_bad":21,
         "frames_rejected_checksum":1,"frames_rejected_length":2,
         "frames_rejected_interrupted":3,"frames_rejected_timeout":4,
         "frames_rejected_bad_escape":5,"frames_rejected_garbage":6,"frames_ignored":7,
         "messages_good":80,"messages_bad":21,"messages_rejected_too_short":1,
         "messages_rejected_version":2,"messages_rejected_crc":3,"messages_rejected_type":4,
         "messages_rejected_length":5,"messages_rejected_value":6,
         "messages_rejected_unsigned":7,"messages_rejected_unknown_link":8,
         "messages_rejected_bad_tag":9,"messages_rejected_replay":10,"setpoints_sent":60,
         "neutral_sent":10,"heartbeats_sent":30,"laser_commands_sent":2,
         "commands_received":50,"commands_rejected":3,"commands_stale":4,"laser_commands_rejected":1,
         "retries":12,"tx_failures":1,"tx_status_timeouts":2,"tx_delivered":88,
         "rtt_last_ms":12.5,"rtt_mean_ms":13.25,"rtt_samples":9,
         "yaw_owner_source":"nav-a","yaw_owner_strength":-1,"deadline_alarm":true,
         "deadline_alarms":4,"deadline_missed_dds":5,"last_command_age_ms":250.5})",
     true},
    {"rt/diagnostics",
     R"({"header":{"stamp":{"sec":9,"nanosec":10},"frame_id":""},
         "status":[{"level":1,"name":"laser: scan rate","message":"8.1 Hz, expected 10 Hz",
                    "hardware_id":"H1234567",
                    "values":[{"key":"rate_hz","value":"8.1"},{"key":"expected_hz","value":"10"}]},
                   {"level":3,"name":"filter: alive","message":"","hardware_id":"",
                    "values":[]}]})",
     false},
    {"rt/param_request",
     R"({"request_id":18446744073709551615,"client":"pasillo-param-42","node":"nav_a","op":4,
         "keys":["nd.margin_m","method"],"values":["0.2","nd"],"save":true})",
     false},
    {"rt/param_reply",
     R"({"request_id":7,"client":"pasillo-param-42","node":"nav_a","accepted":false,
         "reason":"nd.margin_m: must be in [0, 2] m, got '9'",
         "params":[{"key":"nd.margin_m","type":"float","unit":"m","range":"[0, 2]",
                    "default_value":"0.1","value":"0.1","doc":"ND margin","read_only":false}]})",
     false},
    {"rt/param_events",
     R"({"stamp":{"sec":1700000000,"nanosec":1},"node":"filter","who":"pasillo-param-42",
         "request_id":3,"changes":[{"key":"median.half_window","old_value":"2",
                                    "new_value":"3"}]})",
     false},
    {"rt/tf_static",
     R"({"transforms":[{"header":{"stamp":{"sec":9,"nanosec":10},"frame_id":"base_link"},
         "child_frame_id":"laser","transform":{"translation":{"x":0.12,"y":-0.03,"z":0.08},
         "rotation":{"x":0.0,"y":0.0,"z":0.247403959254523,"w":0.968912421710645}}}]})",
     false},
};

// gtest prints a parameter by its topic.
void PrintTo(const RoundTrip& round_trip, std::ostream* os) {
  *os << round_trip.topic;
}

class CliRoundTrip : public CliLive, public ::testing::WithParamInterface<RoundTrip> {};

TEST_P(CliRoundTrip, EchoPrintsWhatPubPublished) {
  const RoundTrip& param = GetParam();
  const json published = json::parse(param.message);
  kit::ChildProcess& echo =
      start({"topic", "echo", param.topic, "--count", "1", "--timeout-s", "90"});
  if (param.best_effort) {
    kit::ChildProcess& pub = start({"topic", "pub", param.topic, published.dump(), "--count", "0",
                                    "--rate-hz", "5", "--timeout-s", kWaitS});
    const CliRun echoed = finish(echo, 120.0);
    EXPECT_EQ(pub.terminate(10.0), 0) << pub.stderr_text();
    ASSERT_EQ(echoed.status, 0) << echoed.err;
    const std::vector<std::string> out = lines(echoed.out);
    ASSERT_EQ(out.size(), 1u) << echoed.out;
    EXPECT_EQ(json::parse(out[0]), published) << out[0];
  } else {
    // Reliable: one sample, written once echo's reader matched, acknowledged.
    const CliRun pub = run({"topic", "pub", param.topic, published.dump(), "--timeout-s", kWaitS});
    EXPECT_EQ(pub.status, 0) << pub.err;
    EXPECT_NE(pub.out.find("published 1 sample on " + std::string(param.topic) + " (1 reader"),
              std::string::npos)
        << pub.out;
    const CliRun echoed = finish(echo);
    ASSERT_EQ(echoed.status, 0) << echoed.err;
    const std::vector<std::string> out = lines(echoed.out);
    ASSERT_EQ(out.size(), 1u) << echoed.out;
    EXPECT_EQ(json::parse(out[0]), published) << out[0];
  }
}

INSTANTIATE_TEST_SUITE_P(EveryTopic, CliRoundTrip, ::testing::ValuesIn(kRoundTrips),
                         [](const ::testing::TestParamInfo<RoundTrip>& param_info) {
                           std::string name = param_info.param.topic + 3;  // without "rt/"
                           for (char& c : name) c = (c == '/') ? '_' : c;
                           return name;
                         });

// NaN and infinity: echo prints null by default, "nan"/"inf"/"-inf" with
// --nonfinite-strings; pub reads both forms, and what arrives is NaN / +inf / -inf.
TEST_F(CliLive, LaserScanNonFiniteRangesAsNullOrStrings) {
  std::mutex mutex;
  std::vector<float> received;
  node().make_reader<sensor_msgs::msg::LaserScanPubSubType>(
      "rt/scan", "sensor_data",
      [&](const sensor_msgs::msg::LaserScan& m, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex);
        if (received.empty()) received = m.ranges();
      });
  kit::ChildProcess& echo_null =
      start({"topic", "echo", "rt/scan", "--count", "1", "--timeout-s", "90"});
  kit::ChildProcess& echo_strings = start(
      {"topic", "echo", "rt/scan", "--count", "1", "--timeout-s", "90", "--nonfinite-strings"});
  const json published =
      json::parse(R"({"ranges":[1.5,"inf",null,"nan","-inf",0.1],"range_max":"inf"})");
  kit::ChildProcess& pub = start({"topic", "pub", "rt/scan", published.dump(), "--count", "0",
                                  "--rate-hz", "5", "--timeout-s", kWaitS});
  const CliRun as_null = finish(echo_null, 120.0);
  const CliRun as_strings = finish(echo_strings, 120.0);
  ASSERT_TRUE(wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return !received.empty();
      },
      60.0));
  EXPECT_EQ(pub.terminate(10.0), 0) << pub.stderr_text();

  ASSERT_EQ(as_null.status, 0) << as_null.err;
  const json null_form = json::parse(lines(as_null.out).at(0));
  EXPECT_EQ(null_form["ranges"], json::parse("[1.5,null,null,null,null,0.1]")) << as_null.out;
  EXPECT_TRUE(null_form["range_max"].is_null());
  // Missing fields keep their defaults.
  EXPECT_EQ(null_form["header"], json::parse(R"({"stamp":{"sec":0,"nanosec":0},"frame_id":""})"));
  EXPECT_EQ(null_form["intensities"], json::array());

  ASSERT_EQ(as_strings.status, 0) << as_strings.err;
  const json string_form = json::parse(lines(as_strings.out).at(0));
  EXPECT_EQ(string_form["ranges"], json::parse(R"([1.5,"inf","nan","nan","-inf",0.1])"));
  EXPECT_EQ(string_form["range_max"], "inf");

  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(received.size(), 6u);
  EXPECT_EQ(received[0], 1.5f);
  EXPECT_TRUE(std::isinf(received[1]) && received[1] > 0);
  EXPECT_TRUE(std::isnan(received[2]));
  EXPECT_TRUE(std::isnan(received[3]));
  EXPECT_TRUE(std::isinf(received[4]) && received[4] < 0);
  EXPECT_EQ(received[5], 0.1f);
}

// ---- (2) topic list -------------------------------------------------------------------

TEST_F(CliLive, TopicListShowsTheTestsTopicsWithTheirTypes) {
  node().make_writer<sensor_msgs::msg::LaserScanPubSubType>("rt/scan", "sensor_data");
  node().make_reader<pasillo::msg::LaserCommandPubSubType>(
      "rt/laser_cmd", "command",
      [](const pasillo::msg::LaserCommand&, const eprosima::fastdds::dds::SampleInfo&) {});
  const CliRun list = run({"topic", "list", "--wait-s", "4"});
  ASSERT_EQ(list.status, 0) << list.err;
  bool scan = false;
  bool laser_cmd = false;
  for (const std::string& line : lines(list.out)) {
    scan = scan || line == "rt/scan sensor_msgs::msg::dds_::LaserScan_ publishers=1 subscribers=0";
    laser_cmd = laser_cmd ||
                line == "rt/laser_cmd pasillo::msg::dds_::LaserCommand_ publishers=0 subscribers=1";
  }
  EXPECT_TRUE(scan) << list.out;
  EXPECT_TRUE(laser_cmd) << list.out;
}

// ---- (3) topic hz ---------------------------------------------------------------------

TEST_F(CliLive, TopicHzMeasuresA20HzPublisher) {
  auto* writer =
      node().make_writer<sensor_msgs::msg::LaserScanPubSubType>("rt/scan", "sensor_data");
  std::atomic<bool> stop{false};
  std::thread publisher([&] {
    sensor_msgs::msg::LaserScan scan;
    scan.ranges().assign(682, 1.0f);
    auto next = Clock::now();
    while (!stop) {
      writer->write(scan);
      next += std::chrono::milliseconds(50);
      std::this_thread::sleep_until(next);
    }
  });
  const CliRun hz = run({"topic", "hz", "rt/scan", "--duration-s", "6", "--window", "40"});
  stop = true;
  publisher.join();
  ASSERT_EQ(hz.status, 0) << hz.err;
  const std::vector<std::string> out = lines(hz.out);
  ASSERT_GE(out.size(), 2u) << hz.out;
  const std::string& summary = out.back();
  ASSERT_EQ(summary.rfind("summary ", 0), 0u) << hz.out;
  const double rate = field(summary, "rate_hz");
  EXPECT_GT(rate, 8.0) << summary;  // loose: 20 Hz on an idle machine
  EXPECT_LT(rate, 40.0) << summary;
  EXPECT_GE(field(summary, "samples"), 10.0) << summary;
  EXPECT_LE(field(summary, "min_s"), field(summary, "max_s")) << summary;
  bool per_second = false;
  for (const std::string& line : out) {
    per_second = per_second || line.find(" rate_hz=") != std::string::npos;
  }
  EXPECT_TRUE(per_second) << hz.out;
}

// ---- (4) laser and nav select ---------------------------------------------------------

TEST_F(CliLive, LaserStartReachesTheLaserReader) {
  std::mutex mutex;
  std::vector<int> commands;
  node("pasillo-laser")
      .make_reader<pasillo::msg::LaserCommandPubSubType>(
          "rt/laser_cmd", "command",
          [&](const pasillo::msg::LaserCommand& m, const eprosima::fastdds::dds::SampleInfo&) {
            std::lock_guard<std::mutex> lock(mutex);
            commands.push_back(m.command());
          });
  const CliRun start_run = run({"laser", "start", "--timeout-s", kWaitS});
  EXPECT_EQ(start_run.status, 0) << start_run.err;
  EXPECT_NE(start_run.out.find("sent START on rt/laser_cmd"), std::string::npos) << start_run.out;
  ASSERT_TRUE(wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return !commands.empty();
      },
      10.0));
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0], 2);  // LaserCommand_Constants::START
}

TEST_F(CliLive, NavSelectNamedAndBroadcast) {
  std::mutex mutex;
  std::vector<pasillo::msg::NavigatorSelect> got;
  node("pasillo-navigator")
      .make_reader<pasillo::msg::NavigatorSelectPubSubType>(
          "rt/nav_select", "select",
          [&](const pasillo::msg::NavigatorSelect& m, const eprosima::fastdds::dds::SampleInfo&) {
            std::lock_guard<std::mutex> lock(mutex);
            got.push_back(m);
          });
  auto received = [&](std::size_t n) {
    return wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(mutex);
          return got.size() >= n;
        },
        10.0);
  };

  const CliRun named =
      run({"nav", "select", "b", "--method", "axis", "--timeout-s", kWaitS, "--linger-s", "0"});
  EXPECT_EQ(named.status, 0) << named.err;
  ASSERT_TRUE(received(1));
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_EQ(got[0].target(), "b");
    EXPECT_EQ(got[0].method(), 0);  // METHOD_AXIS
    EXPECT_TRUE(got[0].active());
    EXPECT_EQ(got[0].strength(), -1);
  }

  const CliRun broadcast = run({"nav", "select", "potential", "--timeout-s", kWaitS});
  EXPECT_EQ(broadcast.status, 0) << broadcast.err;
  ASSERT_TRUE(received(2));
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_EQ(got[1].target(), "");
    EXPECT_EQ(got[1].method(), 1);  // METHOD_POTENTIAL
  }

  const CliRun standby =
      run({"nav", "select", "c", "--inactive", "--strength", "7", "--timeout-s", kWaitS});
  EXPECT_EQ(standby.status, 0) << standby.err;
  ASSERT_TRUE(received(3));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(got[2].target(), "c");
  EXPECT_EQ(got[2].method(), 255);  // no --method: the navigator keeps its method
  EXPECT_FALSE(got[2].active());
  EXPECT_EQ(got[2].strength(), 7);
}

// A recorder on the domain matches rt/laser_cmd as soon as `pasillo laser` appears; its
// acknowledgment is not the laser's: the command waits for the laser's reader (here one
// that joins 3 s later) and reaches it.
TEST_F(CliLive, LaserStartWithARecorderWaitsForTheLaser) {
  const std::string out = ::testing::TempDir() + "cli_live_recorder_" + std::to_string(domain_);
  kit::ChildProcess& recorder =
      start({"record", "--all", "-o", out + ".mcap", "--min-free-mb", "0", "--duration-s", "60"});
  std::this_thread::sleep_for(std::chrono::seconds(1));
  kit::ChildProcess& laser = start({"laser", "start", "--timeout-s", kWaitS});
  std::this_thread::sleep_for(std::chrono::seconds(3));
  // The recorder had time to match and acknowledge: the command still waits for the laser.
  EXPECT_TRUE(laser.running()) << laser.stdout_text() << laser.stderr_text();

  std::mutex mutex;
  std::vector<int> commands;
  node("pasillo-laser")
      .make_reader<pasillo::msg::LaserCommandPubSubType>(
          "rt/laser_cmd", "command",
          [&](const pasillo::msg::LaserCommand& m, const eprosima::fastdds::dds::SampleInfo&) {
            std::lock_guard<std::mutex> lock(mutex);
            commands.push_back(m.command());
          });
  const CliRun r = finish(laser);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("pasillo-laser"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pasillo-record"), std::string::npos) << r.out;
  EXPECT_TRUE(wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return !commands.empty();
      },
      10.0));
  recorder.signal(SIGINT);
  const CliRun rec = finish(recorder);
  EXPECT_EQ(rec.status, 0) << rec.err;
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0], 2);  // LaserCommand_Constants::START
  std::remove((out + ".mcap").c_str());
}

// Only a recorder reads rt/laser_cmd: not delivered, and the message says who matched.
TEST_F(CliLive, LaserStartWithOnlyARecorderIsNotDelivered) {
  const std::string out =
      ::testing::TempDir() + "cli_live_recorder_only_" + std::to_string(domain_);
  kit::ChildProcess& recorder =
      start({"record", "--all", "-o", out + ".mcap", "--min-free-mb", "0", "--duration-s", "60"});
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const CliRun r = run({"laser", "start", "--timeout-s", "4"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("not delivered"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("readers matched: pasillo-record"), std::string::npos) << r.err;
  recorder.signal(SIGINT);
  EXPECT_EQ(finish(recorder).status, 0);
  std::remove((out + ".mcap").c_str());
}

// ---- (5) bad input: exit 2, one line on stderr ----------------------------------------

TEST_F(CliLive, BadInputGivesOneLineAndExit2) {
  struct Case {
    std::vector<std::string> args;
    std::string mentions;  // the error line names this
  };
  const std::vector<Case> cases = {
      {{"topic", "echo", "rt/nope", "--count", "1"}, "rt/laser_state"},
      {{"topic", "hz", "scan"}, "unknown topic 'scan'"},
      {{"topic", "pub", "rt/nope", "{}"}, "unknown topic 'rt/nope'"},
      {{"topic", "pub", "rt/laser_cmd", R"({"command":2,"bogus":1})"}, "bogus"},
      {{"topic", "pub", "rt/scan", R"({"header":{"stamp":{"secs":1}}})"}, "header.stamp.secs"},
      {{"topic", "pub", "rt/laser_cmd", R"({"command":"start"})"}, "'command'"},
      {{"topic", "pub", "rt/nav_select", R"({"method":300})"}, "'method'"},
      {{"topic", "pub", "rt/scan", R"({"ranges":[1.0,"far"]})"}, "ranges[1]"},
      {{"topic", "pub", "rt/nav_select", R"({"active":1})"}, "'active'"},
      {{"topic", "pub", "rt/nav_select", "{\"target\":"}, "invalid JSON"},
      {{"topic", "pub", "rt/nav_select", "[1,2]"}, "JSON object"},
      // Found by fuzz_topic_json: a number beyond a double ended pasillo with an uncaught
      // nlohmann::json out_of_range; a field name with a line break made two lines.
      {{"topic", "pub", "rt/yaw_cmd", R"({"yaw_rad":1e400})"}, "invalid JSON for rt/yaw_cmd"},
      {{"topic", "pub", "rt/laser_cmd", R"({"com\nmand":2})"}, "unknown field 'com\\nmand'"},
      {{"nav", "select", "b", "--method", "fast"}, "--method"},
      {{"nav", "select", "axis", "--method", "nd"}, "navigator id"},
      {{"laser", "restart"}, "COMMAND"},
      {{"topic", "list", "--domain", "300"}, "--domain"},
      {{"topic", "echo", "rt/scan", "--profile", "nosuch"}, "nosuch"},
  };
  for (const Case& c : cases) {
    std::string shown;
    for (const std::string& a : c.args) shown += a + " ";
    const CliRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << shown << "\n" << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << shown << "\n" << r.err;
    EXPECT_NE(r.err.find(c.mentions), std::string::npos) << shown << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << shown << "\n" << r.out;
  }
}

TEST_F(CliLive, NoReaderMeansNotDelivered) {
  const CliRun r = run({"laser", "stop", "--timeout-s", "1"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("not delivered"), std::string::npos) << r.err;
}

// ---- SIGINT ends echo and hz cleanly ----------------------------------------------------

TEST_F(CliLive, SigintEndsEchoAndHzWithExit0) {
  auto* writer =
      node().make_writer<sensor_msgs::msg::LaserScanPubSubType>("rt/scan", "sensor_data");
  kit::ChildProcess& echo = start({"topic", "echo", "rt/scan"});
  kit::ChildProcess& hz = start({"topic", "hz", "rt/scan"});
  // Both readers matched: both processes have their SIGINT handler installed.
  ASSERT_TRUE(wait_until([&] { return writer->matched() >= 2; }, 60.0));
  sensor_msgs::msg::LaserScan scan;
  scan.ranges().assign(3, 2.0f);
  for (int i = 0; i < 3; ++i) {
    writer->write(scan);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  echo.signal(SIGINT);
  hz.signal(SIGINT);
  const CliRun echoed = finish(echo, 30.0);
  const CliRun measured = finish(hz, 30.0);
  EXPECT_EQ(echoed.status, 0) << echoed.err;
  EXPECT_EQ(measured.status, 0) << measured.err;
  EXPECT_NE(measured.out.find("summary samples="), std::string::npos) << measured.out;
  for (const std::string& line : lines(echoed.out)) {
    EXPECT_EQ(json::parse(line)["ranges"], json::parse("[2.0,2.0,2.0]"));
  }
}

}  // namespace
}  // namespace pasillo
