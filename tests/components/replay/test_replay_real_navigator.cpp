// The real pasillo-navigator process fed from a recording, recorded, replayed:
// the filtered scans of a flight built from exp1.dat (flight_recording.hpp) are
// published on rt/scan_filtered one at a time (the next after the navigator's
// telemetry for it, or a timeout), with one rt/nav_select switching its method
// on the way; what it writes on rt/yaw_cmd is recorded with the scans and the
// selection as the recorder records (CDR as received, log time = receive time).
// `pasillo nav replay` with the navigator's configuration must reproduce every
// recorded command bit for bit, and follow the method switch.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "components/cli/offline/recording.hpp"
#include "components/common/dds/recorded_message.hpp"
#include "tests/components/replay/flight_recording.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace {

namespace kit = pasillo::kit;
namespace rt = pasillo::replay_test;
namespace dds = pasillo::dds;
namespace mcap = pasillo::mcap;
using nlohmann::json;

const std::string kConfig = std::string(PASILLO_SOURCE_DIR) + "/deploy/config/navigator.yaml";
constexpr std::size_t kSwitchAt = 300;  // the selection comes before this scan

uint64_t now_ns() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::system_clock::now().time_since_epoch())
                                   .count());
}

// The recorder's part: every sample into one McapWriter, under a lock.
class Recorder {
 public:
  bool open(const std::string& path) {
    mcap::WriterOptions options;
    options.overwrite = true;
    if (!writer_.open(path, options)) return false;
    const uint16_t scan = writer_.add_schema(dds::ScanTopic::type_name, "ros2msg",
                                             pasillo::mcap_test::laser_scan_definition());
    const uint16_t yaw =
        writer_.add_schema(dds::YawCmdTopic::type_name, "ros2msg", rt::yaw_command_definition());
    const uint16_t select = writer_.add_schema(dds::NavSelectTopic::type_name, "ros2msg",
                                               "string target\nuint8 method\nbool active\n"
                                               "int32 strength\n");
    scan_ = writer_.add_channel(scan, "/scan_filtered", "cdr");
    yaw_ = writer_.add_channel(yaw, "/yaw_cmd", "cdr");
    select_ = writer_.add_channel(select, "/nav_select", "cdr");
    return true;
  }
  void put(uint16_t channel, const mcap::Bytes& bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    const uint64_t t = now_ns();
    writer_.write(channel, sequence_++, t, t, bytes.data(), bytes.size());
  }
  bool close() {
    std::lock_guard<std::mutex> lock(mutex_);
    return writer_.close();
  }
  uint16_t scan_ = 0, yaw_ = 0, select_ = 0;

 private:
  std::mutex mutex_;
  mcap::McapWriter writer_;
  uint32_t sequence_ = 0;
};

TEST(ReplayRealNavigator, RecordedCommandsAreReproducedBitForBit) {
  kit::ShmGuard shm;
  const std::string dir = ::testing::TempDir() + "/pasillo_replay_real_" + std::to_string(getpid());
  const std::string source = dir + "_source.mcap", recorded = dir + "_recorded.mcap";
  rt::Flight flight;
  ASSERT_TRUE(rt::write_flight(source, rt::FlightPlan(), &flight));
  pasillo::cli::Recording input;
  ASSERT_TRUE(input.open(source)) << input.error();
  const auto& scans = input.messages("/scan_filtered");
  ASSERT_EQ(scans.size(), 756u);

  Recorder recorder;
  ASSERT_TRUE(recorder.open(recorded));
  std::size_t commands = 0, potential_commands = 0, telemetry = 0;
  std::mutex mutex;
  std::condition_variable cv;
  {
    kit::LoopbackDomain domain("replay-test");
    auto* yaw_reader = domain.node().make_reader<dds::YawCmdTopic>(
        [&](const pasillo::msg::YawCommand& m, const eprosima::fastdds::dds::SampleInfo&) {
          recorder.put(recorder.yaw_, rt::serialise<dds::YawCmdTopic::PubSubType>(m));
          std::lock_guard<std::mutex> lock(mutex);
          ++commands;
          potential_commands += m.method() == 1;
        });
    auto* telemetry_reader = domain.node().make_reader<dds::NavTelemetryTopic>(
        [&](const pasillo::msg::NavTelemetry&, const eprosima::fastdds::dds::SampleInfo&) {
          {
            std::lock_guard<std::mutex> lock(mutex);
            ++telemetry;
          }
          cv.notify_all();
        });
    auto* scan_writer = domain.node().make_writer<dds::ScanFilteredTopic>();
    auto* select_writer = domain.node().make_writer<dds::NavSelectTopic>();
    kit::ChildProcess navigator({PASILLO_NAVIGATOR, "--id", "nav_real", "--config", kConfig},
                                domain.env());
    ASSERT_TRUE(kit::LoopbackDomain::wait_matched(scan_writer, 1, 20.0)) << navigator.stderr_text();
    ASSERT_TRUE(kit::LoopbackDomain::wait_matched(select_writer, 1, 20.0));
    ASSERT_TRUE(kit::wait_until(
        [&] { return yaw_reader->matched() >= 1 && telemetry_reader->matched() >= 1; }, 20.0));

    std::size_t timeouts = 0;
    sensor_msgs::msg::LaserScan scan;
    for (std::size_t i = 0; i < scans.size(); ++i) {
      if (i == kSwitchAt) {  // nav_real to the potential field, as `pasillo nav select` sends it
        pasillo::msg::NavigatorSelect select;
        select.target("nav_real");
        select.method(1);
        select.active(true);
        select.strength(-1);
        recorder.put(recorder.select_, rt::serialise<dds::NavSelectTopic::PubSubType>(select));
        ASSERT_TRUE(select_writer->write(select));
        std::this_thread::sleep_for(
            std::chrono::milliseconds(500));  // applied before the next scan
      }
      ASSERT_TRUE(dds::decode_recorded<dds::ScanFilteredTopic::PubSubType>(scans[i], &scan));
      std::unique_lock<std::mutex> lock(mutex);
      const std::size_t before = telemetry;
      lock.unlock();
      recorder.put(recorder.scan_, scans[i].data);  // the bytes the navigator gets
      ASSERT_TRUE(scan_writer->write(scan));
      lock.lock();
      if (!cv.wait_for(lock, std::chrono::seconds(2), [&] { return telemetry > before; })) {
        ++timeouts;  // lost on the way (best effort): the replay must not feed it
      }
    }
    kit::wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(mutex);
          return commands >= telemetry;
        },
        5.0);
    EXPECT_EQ(navigator.terminate(), 0) << navigator.stderr_text();
    std::printf(
        "published %zu scans, navigator wrote %zu commands (%zu potential field), %zu "
        "scans without telemetry\n",
        scans.size(), commands, potential_commands, timeouts);
    EXPECT_GE(commands, scans.size() * 9 / 10);
    EXPECT_GT(potential_commands, 0u);
  }
  ASSERT_TRUE(recorder.close());
  EXPECT_TRUE(shm.new_files().empty()) << "Fast DDS files left in /dev/shm";

  kit::ChildProcess replay(
      {PASILLO_CLI, "nav", "replay", recorded, "--config", kConfig, "--format", "json"});
  const std::optional<int> status = replay.wait_exit(120.0);
  ASSERT_TRUE(status && WIFEXITED(*status)) << replay.stderr_text();
  EXPECT_EQ(WEXITSTATUS(*status), 0) << replay.stderr_text() << replay.stdout_text();
  const json j = json::parse(replay.stdout_text());
  EXPECT_EQ(j["source"], "nav_real");
  EXPECT_EQ(j["paired"], commands);
  EXPECT_EQ(j["exact"], commands);
  EXPECT_EQ(j["selections"], 1);
  EXPECT_EQ(j["unpaired_commands"], 0);
  std::printf("replay: %s\n", replay.stdout_text().c_str());
  std::remove(source.c_str());
  std::remove(recorded.c_str());
}

}  // namespace
