// The real pasillo-laser process: rt/scan values equal the log's through DDS,
// a hang-up of the sensor followed by a new pty ends in a reconnect, the mount
// reaches a late reader of rt/tf_static, and bad options of the DDS components
// exit 2 with one line.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/node.hpp"
#include "components/common/dds/topics.hpp"
#include "pasillo/msg/LaserStatePubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/kit/child_process.hpp"

namespace pasillo {
namespace {

using Clock = std::chrono::steady_clock;
const std::string kLog = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";
const std::string kProfiles = std::string(PASILLO_SOURCE_DIR) + "/deploy/profiles";

// The log's ranges in metres as the emulator's 3-character replies carry them.
std::vector<std::vector<float>> log_metres() {
  std::vector<std::vector<float>> scans;
  std::ifstream in(kLog);
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::vector<std::string> t;
    for (std::string tok; s >> tok;) t.push_back(tok);
    std::vector<float> v;
    for (std::size_t i = 24; i < 24 + 682 && i < t.size(); ++i) {
      const long mm = std::stol(t[i]);
      v.push_back(mm == 0   ? std::numeric_limits<float>::infinity()
                  : mm < 20 ? std::numeric_limits<float>::quiet_NaN()
                            : static_cast<float>(mm) * 0.001f);
    }
    scans.push_back(v);
  }
  return scans;
}

bool same(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) != std::isnan(b[i])) return false;
    if (!std::isnan(a[i]) && a[i] != b[i]) return false;
  }
  return true;
}

class LaserProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = kit::fresh_domain_id();
    env_ = kit::component_env(domain_, kProfiles);
    link_ = ::testing::TempDir() + "laser-urg-" + std::to_string(getpid());
    dds::NodeOptions options;
    options.name = "laser-test";
    options.profiles_dir = kProfiles;
    options.domain_id = domain_;
    node_ = std::make_unique<dds::Node>(options);
    node_->make_reader<sensor_msgs::msg::LaserScanPubSubType>(
        "rt/scan", "sensor_data",
        [this](const sensor_msgs::msg::LaserScan& m, const eprosima::fastdds::dds::SampleInfo&) {
          std::lock_guard<std::mutex> lock(mutex_);
          scans_.push_back(m.ranges());
        });
    node_->make_reader<pasillo::msg::LaserStatePubSubType>(
        "rt/laser_state", "state",
        [this](const pasillo::msg::LaserState& m, const eprosima::fastdds::dds::SampleInfo&) {
          state_ = m.state();
          open_failures_ = m.open_failures();
          {
            std::lock_guard<std::mutex> lock(mutex_);
            state_device_ = m.device();
            state_error_ = m.error();
          }
          if (m.state() == 0 && !m.error().empty()) ++errors_seen_;
          if (m.state() == 2) {
            ++sending_samples_;
            sending_frames_good_ = m.frames_good();
          }
        });
  }
  void TearDown() override {
    node_.reset();
    EXPECT_TRUE(shm_.new_files().empty());
  }
  std::unique_ptr<kit::ChildProcess> emulator(std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {PASILLO_URG_EMULATOR, "--log", kLog, "--pty-link", link_};
    argv.insert(argv.end(), extra.begin(), extra.end());
    auto p = std::make_unique<kit::ChildProcess>(argv);
    EXPECT_TRUE(kit::wait_until([&] { return ::access(link_.c_str(), F_OK) == 0; }, 10.0));
    return p;
  }
  std::size_t scan_count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return scans_.size();
  }

  kit::ShmGuard shm_;
  int domain_ = 0;
  std::vector<std::string> env_;
  std::string link_;
  std::unique_ptr<dds::Node> node_;
  std::mutex mutex_;
  std::vector<std::vector<float>> scans_;
  std::atomic<int> state_{-1};
  std::atomic<int> errors_seen_{0};
  std::atomic<int> sending_samples_{0};           // rt/laser_state samples in SENDING
  std::atomic<uint32_t> sending_frames_good_{0};  // frames_good of the last of them
  std::atomic<uint32_t> open_failures_{0};        // open_failures of the last sample
  std::string state_device_;                      // device and error of the last sample
  std::string state_error_;
};

TEST_F(LaserProcess, ScansOnDdsEqualTheLog) {
  auto emu = emulator();
  kit::ChildProcess laser({PASILLO_LASER, "--port", link_, "--three-char"}, env_);
  ASSERT_TRUE(kit::wait_until([&] { return scan_count() >= 30; }, 20.0)) << laser.stderr_text();
  EXPECT_EQ(state_.load(), 2);
  const auto want = log_metres();
  std::lock_guard<std::mutex> lock(mutex_);
  // rt/scan is best effort: the first samples may precede matching, so find
  // the first one in the log, then every later sample is the next log scan.
  std::size_t base = 0;
  while (base < 60 && !same(want[base], scans_[0])) ++base;
  ASSERT_LT(base, 60u) << "first sample is not an early log scan";
  for (std::size_t k = 0; k < scans_.size() && base + k < want.size(); ++k) {
    EXPECT_TRUE(same(scans_[k], want[base + k])) << "sample " << k << " vs log scan " << base + k;
  }
  EXPECT_EQ(laser.terminate(), 0) << laser.stderr_text();
  EXPECT_EQ(emu->terminate(), 0);
}

TEST_F(LaserProcess, StatePublishedEverySecondWithTheCounters) {
  auto emu = emulator();
  kit::ChildProcess laser({PASILLO_LASER, "--port", link_}, env_);
  ASSERT_TRUE(kit::wait_until([&] { return state_.load() == 2; }, 20.0)) << laser.stderr_text();
  const int first = sending_samples_.load();
  // While streaming, no state change: still a sample per second, counting frames.
  ASSERT_TRUE(kit::wait_until([&] { return sending_samples_.load() >= first + 2; }, 10.0))
      << laser.stderr_text();
  EXPECT_GT(sending_frames_good_.load(), 0u);
  EXPECT_EQ(laser.terminate(), 0) << laser.stderr_text();
  EXPECT_EQ(emu->terminate(), 0);
}

TEST_F(LaserProcess, ReconnectsAfterAHangUpOnANewPty) {
  auto first = emulator({"--hangup-after-s", "2"});
  kit::ChildProcess laser({PASILLO_LASER, "--port", link_}, env_);
  ASSERT_TRUE(kit::wait_until([&] { return scan_count() >= 5; }, 20.0)) << laser.stderr_text();
  ASSERT_TRUE(first->wait_exit(10.0).has_value());  // the sensor hung up
  ASSERT_TRUE(kit::wait_until([&] { return errors_seen_.load() > 0; }, 10.0))
      << "rt/laser_state never reported the loss";
  const std::size_t before = scan_count();
  auto second = emulator();  // a new pty behind the same link
  ASSERT_TRUE(kit::wait_until([&] { return scan_count() >= before + 10; }, 20.0))
      << laser.stderr_text();
  EXPECT_EQ(state_.load(), 2);
  EXPECT_NE(laser.stderr_text().find("stream_lost"), std::string::npos);
  EXPECT_EQ(laser.terminate(), 0) << laser.stderr_text();
  EXPECT_EQ(second->terminate(), 0);
}

TEST_F(LaserProcess, BadFramesAreCountedAndLogged) {
  auto emu = emulator({"--corrupt-rate", "0.4", "--seed", "3"});
  kit::ChildProcess laser({PASILLO_LASER, "--port", link_}, env_);
  ASSERT_TRUE(kit::wait_until([&] { return scan_count() >= 15; }, 30.0)) << laser.stderr_text();
  EXPECT_EQ(laser.terminate(), 0);
  EXPECT_NE(laser.stderr_text().find("frame_rejected reason=checksum"), std::string::npos)
      << laser.stderr_text();
  EXPECT_NE(laser.stderr_text().find("rejected="), std::string::npos);
  EXPECT_EQ(emu->terminate(), 0);
}

// A --port that never becomes a serial port: the daemon keeps retrying (systemd would restart
// it anyway), says why once, in one line naming the device, and counts the failed opens on
// rt/laser_state; SIGTERM still ends it cleanly.
TEST_F(LaserProcess, PortThatIsNeverASerialPortIsSaidOnceAndCounted) {
  const std::string regular = ::testing::TempDir() + "laser-not-a-tty-" + std::to_string(getpid());
  std::ofstream(regular) << "not a serial port\n";
  struct Case {
    std::string port;
    std::string why;
  };
  for (const Case& c : {Case{"/dev/null", "not a tty"}, Case{regular, "not a tty (a regular file)"},
                        Case{"/nonexistent/ttyACM9", "missing"}}) {
    open_failures_ = 0;
    state_ = -1;
    kit::ChildProcess laser({PASILLO_LASER, "--port", c.port}, env_);
    // Back-off 0.2, 0.4, 0.8 s: the fourth failed open comes about 1.4 s after the first.
    ASSERT_TRUE(kit::wait_until([&] { return open_failures_.load() >= 4; }, 20.0))
        << c.port << ": " << laser.stderr_text();
    EXPECT_EQ(state_.load(), 0) << c.port;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      EXPECT_EQ(state_device_, c.port);
      EXPECT_NE(state_error_.find(c.port), std::string::npos) << state_error_;
    }
    EXPECT_EQ(laser.terminate(), 0) << c.port << ": " << laser.stderr_text();
    const std::string err = laser.stderr_text();
    std::istringstream lines(err);
    std::string line;
    std::vector<std::string> told;
    while (std::getline(lines, line)) {
      if (line.find("cannot open laser device") != std::string::npos) told.push_back(line);
    }
    ASSERT_EQ(told.size(), 1u) << err;  // once, not every retry
    EXPECT_NE(told[0].find(c.port + ": " + c.why + " ("), std::string::npos) << told[0];
    EXPECT_NE(told[0].find("open_failures"), std::string::npos) << told[0];
    EXPECT_EQ(err.find("init_failed"), std::string::npos) << err;
  }
  std::remove(regular.c_str());
}

// rt/tf_static (transient local, as ROS 2's static transform broadcaster): a reader that
// joins after the laser is streaming still gets the one transform, parent -> the scan's
// frame, with the mount of the config file and the quaternion of its yaw.
TEST_F(LaserProcess, MountReachesALateTfStaticReader) {
  const std::string config = ::testing::TempDir() + "laser-mount-" + std::to_string(getpid());
  std::ofstream(config) << "frame_id: laser_front\n"
                           "mount:\n"
                           "  parent_frame_id: base_link\n"
                           "  x_m: 0.12\n"
                           "  y_m: -0.03\n"
                           "  z_m: 0.08\n"
                           "  yaw_rad: 0.5\n";
  auto emu = emulator();
  kit::ChildProcess laser({PASILLO_LASER, "--port", link_, "--config", config}, env_);
  ASSERT_TRUE(kit::wait_until([&] { return scan_count() >= 5; }, 20.0)) << laser.stderr_text();
  std::mutex mutex;
  std::vector<tf2_msgs::msg::TFMessage> received;
  dds::NodeOptions options;  // a participant of its own that joins now
  options.name = "laser-test-late";
  options.profiles_dir = kProfiles;
  options.domain_id = domain_;
  dds::Node late(options);
  late.make_reader<dds::TfStaticTopic>(
      [&](const tf2_msgs::msg::TFMessage& m, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex);
        received.push_back(m);
      });
  ASSERT_TRUE(kit::wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return !received.empty();
      },
      10.0))
      << "no rt/tf_static sample for a late transient-local reader";
  {
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_EQ(received.size(), 1u);  // published once
    ASSERT_EQ(received[0].transforms().size(), 1u);
    const geometry_msgs::msg::TransformStamped& t = received[0].transforms()[0];
    EXPECT_EQ(t.header().frame_id(), "base_link");
    EXPECT_EQ(t.child_frame_id(), "laser_front");
    EXPECT_GT(t.header().stamp().sec(), 1600000000);  // a wall-clock stamp
    EXPECT_DOUBLE_EQ(t.transform().translation().x(), 0.12);
    EXPECT_DOUBLE_EQ(t.transform().translation().y(), -0.03);
    EXPECT_DOUBLE_EQ(t.transform().translation().z(), 0.08);
    EXPECT_NEAR(t.transform().rotation().x(), 0.0, 1e-12);
    EXPECT_NEAR(t.transform().rotation().y(), 0.0, 1e-12);
    EXPECT_NEAR(t.transform().rotation().z(), std::sin(0.25), 1e-12);
    EXPECT_NEAR(t.transform().rotation().w(), std::cos(0.25), 1e-12);
  }
  EXPECT_EQ(laser.terminate(), 0) << laser.stderr_text();
  EXPECT_EQ(emu->terminate(), 0);
  std::remove(config.c_str());
}

TEST(ComponentOptions, BadInputExitsTwoWithOneLine) {
  kit::expect_refused({
      {{PASILLO_LASER}, "--port"},
      {{PASILLO_LASER, "--port", "/dev/null", "--baud", "12345"}, "--baud 12345"},
      {{PASILLO_LASER, "--port", "/dev/null", "--config", "/nonexistent/laser.yaml"},
       "/nonexistent/laser.yaml"},
      {{PASILLO_NAVIGATOR, "--method", "banana"}, "--method"},
      {{PASILLO_NAVIGATOR, "--config", "/nonexistent.yaml"}, "/nonexistent.yaml"},
      {{PASILLO_NAVIGATOR, "--strength", "50", "--active-strength", "10"}, "--active-strength"},
      {{PASILLO_NAVIGATOR, "--profile", "nosuchprofile"}, "nosuchprofile"},
  });
}

}  // namespace
}  // namespace pasillo
