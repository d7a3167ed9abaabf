// The real pasillo-viewer process over loopback DDS: this test publishes a
// synthetic scan with the core navigator's telemetry and a yaw command at
// 10 Hz; the viewer runs headless and writes --snapshot and --video (checked:
// the files exist, the video has frames, the snapshot shows the published
// scan), stops by itself after --frames / --duration-s, writes a snapshot on
// SIGUSR1 and ends cleanly on SIGTERM; bad options exit 2. Then the real
// window under Xvfb: a screenshot (xwd) shows the scan, and keys pressed in
// the window (xdotool) arrive on rt/nav_select and rt/laser_cmd.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "components/viewer/render.hpp"
#include "pasillo/msg/FirmwareTelemetryPubSubTypes.h"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/NavigatorSelectPubSubTypes.h"
#include "pasillo/msg/SimStatePubSubTypes.h"
#include "pasillo/msg/SimWorldPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/components/viewer/frame_checks.hpp"
#include "tests/components/viewer/synthetic.hpp"
#include "tests/components/viewer/virtual_display.hpp"
#include "tests/components/viewer/xwd_image.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

constexpr double kTimeoutS = 30.0;

bool exists(const std::string& path) {
  return std::filesystem::exists(path);
}

class ViewerProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "viewer-" + std::to_string(getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(dir_);
    domain_ = std::make_unique<kit::LoopbackDomain>("viewer-test");
    scan_writer_ =
        domain_->writer<sensor_msgs::msg::LaserScanPubSubType>("rt/scan_filtered", "sensor_data");
    telemetry_writer_ =
        domain_->writer<pasillo::msg::NavTelemetryPubSubType>("rt/nav_telemetry", "telemetry");
    yaw_writer_ = domain_->writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
    scan_ = test::laser_scan(test::obstacle_corridor());
    telemetry_ = test::navigate(scan_, core::Method::kNd);
    yaw_.source(telemetry_.source());
    yaw_.yaw_rad(telemetry_.yaw_rad());
    yaw_.method(telemetry_.method());
  }

  void TearDown() override {
    stop_publishing();
    for (auto& c : children_) {
      if (c->running()) c->terminate();
    }
    children_.clear();
    domain_.reset();
    EXPECT_TRUE(shm_.new_files().empty()) << "Fast DDS files left in /dev/shm";
  }

  kit::ChildProcess& start(std::vector<std::string> args, std::vector<std::string> env = {}) {
    args.insert(args.begin(), PASILLO_VIEWER);
    std::vector<std::string> full_env = domain_->env();
    full_env.insert(full_env.end(), env.begin(), env.end());
    children_.push_back(std::make_unique<kit::ChildProcess>(args, full_env));
    return *children_.back();
  }

  // Publishes the scan, telemetry and yaw command at 10 Hz until stop_publishing().
  void publish() {
    ASSERT_TRUE(kit::LoopbackDomain::wait_matched(scan_writer_, 1, kTimeoutS))
        << "the viewer's scan reader did not match";
    ASSERT_TRUE(kit::LoopbackDomain::wait_matched(telemetry_writer_, 1, kTimeoutS));
    publishing_ = true;
    publisher_ = std::thread([this] {
      uint32_t seq = 0;
      while (publishing_) {
        scan_.header().stamp(dds::now_time());
        telemetry_.sequence_number(seq);
        yaw_.sequence_number(seq++);
        scan_writer_->write(scan_);
        telemetry_writer_->write(telemetry_);
        yaw_writer_->write(yaw_);
        published_++;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  }
  void stop_publishing() {
    publishing_ = false;
    if (publisher_.joinable()) publisher_.join();
  }

  static int exit_code(const std::optional<int>& status) {
    return status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
  }

  kit::ShmGuard shm_;
  std::string dir_;
  std::unique_ptr<kit::LoopbackDomain> domain_;
  dds::Writer<sensor_msgs::msg::LaserScanPubSubType>* scan_writer_ = nullptr;
  dds::Writer<pasillo::msg::NavTelemetryPubSubType>* telemetry_writer_ = nullptr;
  dds::Writer<pasillo::msg::YawCommandPubSubType>* yaw_writer_ = nullptr;
  sensor_msgs::msg::LaserScan scan_;
  pasillo::msg::NavTelemetry telemetry_;
  pasillo::msg::YawCommand yaw_;
  std::atomic<bool> publishing_{false};
  std::atomic<int> published_{0};
  std::thread publisher_;
  std::vector<std::unique_ptr<kit::ChildProcess>> children_;
};

TEST_F(ViewerProcess, HeadlessSnapshotAndVideoShowThePublishedScan) {
  const std::string snapshot = dir_ + "/snapshot.png";
  const std::string video = dir_ + "/video.avi";
  kit::ChildProcess& viewer = start({"--headless", "--snapshot", snapshot, "--video", video});
  publish();
  ASSERT_TRUE(kit::wait_until([&] { return published_ >= 25; }, kTimeoutS));
  // SIGUSR1: a snapshot now, the viewer goes on.
  viewer.signal(SIGUSR1);
  ASSERT_TRUE(kit::wait_until(
      [&] { return viewer.stderr_text().find("why=signal") != std::string::npos; }, kTimeoutS))
      << viewer.stderr_text();
  EXPECT_TRUE(viewer.running());
  ASSERT_TRUE(kit::wait_until([&] { return published_ >= 35; }, kTimeoutS));
  EXPECT_EQ(viewer.terminate(10.0), 0) << viewer.stderr_text();
  const std::string log = viewer.stderr_text();
  EXPECT_NE(log.find("why=exit"), std::string::npos) << log;
  EXPECT_EQ(log.find("error"), std::string::npos) << log;

  ASSERT_TRUE(exists(snapshot));
  const cv::Mat frame = cv::imread(snapshot);
  ASSERT_FALSE(frame.empty());
  EXPECT_EQ(frame.size(), viewer::frame_size(viewer::RenderOptions{}));
  EXPECT_GE(test::scan_coverage(frame, scan_), 0.95) << "the snapshot shows the published scan";

  ASSERT_TRUE(exists(video));
  cv::VideoCapture capture(video);
  ASSERT_TRUE(capture.isOpened());
  int frames = 0;
  cv::Mat f;
  cv::Mat last;
  while (capture.read(f)) {
    ++frames;
    last = f.clone();
  }
  EXPECT_GE(frames, 20) << "about one frame per scan for 3.5 s";
  ASSERT_FALSE(last.empty());
  EXPECT_EQ(last.size(), frame.size());
  // MJPG is lossy: the scan shows as near-white pixels where the readings are.
  cv::Mat near_white;
  cv::inRange(last, cv::Scalar(200, 200, 200), cv::Scalar(255, 255, 255), near_white);
  EXPECT_GT(cv::countNonZero(near_white), 300);
}

TEST_F(ViewerProcess, ShowsTheNavigatorGridWhenSentElseItsOwn) {
  const std::string video = dir_ + "/grid.avi";
  kit::ChildProcess& viewer = start({"--headless", "--video", video});
  publish();  // ND telemetry: no grid, the viewer evaluates the field
  ASSERT_TRUE(kit::wait_until(
      [&] { return viewer.stderr_text().find("grid origin=viewer") != std::string::npos; },
      kTimeoutS))
      << viewer.stderr_text();
  stop_publishing();
  telemetry_ = test::navigate(scan_, core::Method::kPotential, true);
  ASSERT_GT(telemetry_.grid().rows(), 0);
  publish();
  ASSERT_TRUE(kit::wait_until(
      [&] { return viewer.stderr_text().find("grid origin=navigator") != std::string::npos; },
      kTimeoutS))
      << viewer.stderr_text();
  // SIGINT ends it as cleanly as SIGTERM, the video finalised.
  viewer.signal(SIGINT);
  const std::optional<int> status = viewer.wait_exit(kTimeoutS);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(exit_code(status), 0) << viewer.stderr_text();
  EXPECT_NE(viewer.stderr_text().find("signal=2"), std::string::npos) << viewer.stderr_text();
  cv::VideoCapture capture(video);
  cv::Mat frame;
  EXPECT_TRUE(capture.read(frame)) << "the video was finalised";
}

TEST_F(ViewerProcess, StopsByItselfAfterFramesWithTheSnapshotAfterN) {
  const std::string snapshot = dir_ + "/after.png";
  kit::ChildProcess& viewer =
      start({"--headless", "--frames", "12", "--snapshot-after", "4", "--snapshot", snapshot});
  const std::optional<int> status = viewer.wait_exit(kTimeoutS);
  ASSERT_TRUE(status.has_value()) << "the viewer did not stop after --frames";
  EXPECT_EQ(exit_code(status), 0) << viewer.stderr_text();
  const std::string log = viewer.stderr_text();
  EXPECT_NE(log.find("frame=4 why=after"), std::string::npos) << log;
  EXPECT_NE(log.find("frame=12 why=exit"), std::string::npos) << log;
  EXPECT_NE(log.find("summary frames=12"), std::string::npos) << log;
  EXPECT_TRUE(exists(snapshot));
}

TEST_F(ViewerProcess, StopsByItselfAfterDuration) {
  const auto t0 = std::chrono::steady_clock::now();
  kit::ChildProcess& viewer = start({"--headless", "--duration-s", "1.5"});
  const std::optional<int> status = viewer.wait_exit(kTimeoutS);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(exit_code(status), 0) << viewer.stderr_text();
  EXPECT_GE(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.5);
}

TEST_F(ViewerProcess, BadOptionsExitTwoWithOneLine) {
  const std::vector<std::vector<std::string>> cases = {
      {"--video", "/nonexistent-folder/v.avi"},
      {"--snapshot", "/nonexistent-folder/s.png"},
      {"--navigator-config", "/nonexistent-folder/navigator.yaml"},
      {"--world", "sometimes"},
      {"--frames", "many"},
      {"--video-fps", "0.1"},  // the table's range [0.5, 120] Hz
      {"--max-fps", "500"},
  };
  for (const auto& args : cases) {
    std::vector<std::string> with = args;
    with.insert(with.begin(), "--headless");
    kit::ChildProcess& viewer = start(with);
    const std::optional<int> status = viewer.wait_exit(kTimeoutS);
    ASSERT_TRUE(status.has_value()) << args[0];
    EXPECT_EQ(exit_code(status), 2) << args[0] << ": " << viewer.stderr_text();
    const std::string err = viewer.stderr_text();
    EXPECT_NE(err.find("pasillo-viewer: "), std::string::npos) << err;
    EXPECT_NE(err.find(args[0] == "--navigator-config" ? "navigator.yaml" : args[0]),
              std::string::npos)
        << err;
  }
}

// The settings file (kViewerParams): its values are flown, paths are relative to it, the
// options win, and a bad key or value is one line naming file, line and key.
TEST_F(ViewerProcess, ConfigFileIsReadThroughTheTableAndOptionsWin) {
  const std::string config = dir_ + "/viewer.yaml";
  std::ofstream(config) << "window: false\nsnapshot: from_file.png\nsnapshot_after: 3\n"
                           "max_frames: 9\nmax_fps: 20\nrender:\n  view_radius_m: 6\n"
                           "  rings: false\n";
  kit::ChildProcess& viewer = start({"--config", config, "--frames", "5"});
  const std::optional<int> status = viewer.wait_exit(kTimeoutS);
  ASSERT_TRUE(status.has_value()) << "the viewer did not stop after --frames";
  EXPECT_EQ(exit_code(status), 0) << viewer.stderr_text();
  const std::string log = viewer.stderr_text();
  EXPECT_NE(log.find("frame=3 why=after"), std::string::npos) << log;
  EXPECT_NE(log.find("summary frames=5"), std::string::npos) << log;  // --frames won
  EXPECT_TRUE(exists(dir_ + "/from_file.png"));

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"max_fps: 20\nrender:\n  colour: red\n", ":3: key 'render.colour': unknown key"},
      {"video_fps: 500\n", ":1: key 'video_fps': must be in [0.5, 120] Hz, got '500'"},
      {"min_fps: 10\nmax_fps: 5\n", ":1: key 'min_fps': must be <= max_fps"},
      {"world: sometimes\n", ":1: key 'world': must be one of auto, on, off, got 'sometimes'"},
  };
  for (const auto& b : bad) {
    std::ofstream(config) << b.first;
    kit::ChildProcess& p = start({"--config", config});
    const std::optional<int> st = p.wait_exit(kTimeoutS);
    ASSERT_TRUE(st.has_value()) << b.first;
    EXPECT_EQ(exit_code(st), 2) << b.first;
    const std::string err = p.stderr_text();
    EXPECT_NE(err.find("pasillo-viewer: " + config + b.second), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
}

// The count after "key=" in the viewer's "stopped" line, -1 when absent.
long stopped_count(const std::string& log, const std::string& key) {
  const size_t line = log.rfind("stopped ");
  if (line == std::string::npos) return -1;
  const size_t at = log.find(" " + key + "=", line);
  return at == std::string::npos ? -1 : std::atol(log.c_str() + at + key.size() + 2);
}

TEST_F(ViewerProcess, GatewayAndSimulationTopicsReachTheViewerAndAddTheWorldPanel) {
  auto* firmware = domain_->writer<pasillo::msg::FirmwareTelemetryPubSubType>(
      "rt/firmware_telemetry", "telemetry");
  auto* link = domain_->writer<pasillo::msg::LinkStatusPubSubType>("rt/link_status", "telemetry");
  auto* sim = domain_->writer<pasillo::msg::SimStatePubSubType>("rt/sim_state", "telemetry");
  auto* world = domain_->writer<pasillo::msg::SimWorldPubSubType>("rt/sim_world", "state");
  // The world is transient local: written before the viewer starts, it still gets it.
  pasillo::msg::SimWorld w;
  w.scenario("gallery");
  for (float y : {-1.5f, 1.5f}) {
    pasillo::msg::SimSegment wall;
    wall.a().x_m(0.0f);
    wall.a().y_m(y);
    wall.b().x_m(12.0f);
    wall.b().y_m(y);
    w.walls().push_back(wall);
  }
  w.footprint_radius_m(0.35f);
  ASSERT_TRUE(world->write(w));
  const std::string snapshot = dir_ + "/sim.png";
  kit::ChildProcess& viewer = start({"--headless", "--snapshot", snapshot});
  publish();
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(sim, 1, kTimeoutS));
  pasillo::msg::FirmwareTelemetry f;
  f.pulse_us(1520);
  pasillo::msg::LinkStatus l;
  l.transport("uart");
  l.connected(true);
  l.yaw_owner_source(telemetry_.source());
  for (int i = 0; i < 40; ++i) {
    pasillo::msg::SimState s;
    s.scenario("gallery");
    s.x_m(0.25 * i);
    s.y_m(0.4 * std::sin(0.3 * i));
    s.sim_time_s(0.1 * i);
    sim->write(s);
    firmware->write(f);
    link->write(l);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(viewer.terminate(10.0), 0) << viewer.stderr_text();
  const std::string log = viewer.stderr_text();
  EXPECT_GT(stopped_count(log, "firmware"), 0) << log;
  EXPECT_GT(stopped_count(log, "link"), 0) << log;
  EXPECT_GT(stopped_count(log, "sim_state"), 0) << log;
  EXPECT_EQ(stopped_count(log, "sim_world"), 1) << log;
  const cv::Mat frame = cv::imread(snapshot);
  ASSERT_FALSE(frame.empty());
  viewer::RenderOptions with_world;
  with_world.world_panel = true;
  ASSERT_EQ(frame.size(), viewer::frame_size(with_world)) << "the world panel was added";
  const cv::Mat panel =
      frame(cv::Rect(with_world.view_px + with_world.panel_px, 0, with_world.world_px, frame.rows));
  cv::Mat trajectory;  // yellow, anti-aliased
  cv::inRange(panel, cv::Scalar(0, 200, 200), cv::Scalar(60, 255, 255), trajectory);
  EXPECT_GT(cv::countNonZero(trajectory), 100) << "the trajectory is drawn";
  EXPECT_GE(test::scan_coverage(frame, scan_), 0.95);
}

TEST_F(ViewerProcess, WindowUnderXvfbShowsTheScanAndTakesKeys) {
  if (!exists("/usr/bin/Xvfb")) {
    GTEST_SKIP() << "/usr/bin/Xvfb is not installed (scripts/setup.sh installs xvfb): the window "
                 << "test needs a virtual display";
  }
  for (const char* tool : {"/usr/bin/xwd", "/usr/bin/xdotool"}) {
    ASSERT_TRUE(exists(tool)) << tool << " is missing: scripts/setup.sh installs x11-apps, xdotool";
  }
  test::VirtualDisplay display;
  ASSERT_TRUE(display.ok()) << "no free X display number for Xvfb";
  auto selects =
      domain_->sample<pasillo::msg::NavigatorSelectPubSubType>("rt/nav_select", "select");
  auto laser = domain_->sample<pasillo::msg::LaserCommandPubSubType>("rt/laser_cmd", "command");
  const std::string snapshot = dir_ + "/key.png";
  kit::ChildProcess& viewer = start({"--snapshot", snapshot}, {"DISPLAY=" + display.name()});
  publish();
  ASSERT_TRUE(kit::wait_until([&] { return published_ >= 15; }, kTimeoutS));
  ASSERT_NE(viewer.stderr_text().find("window=true"), std::string::npos) << viewer.stderr_text();

  // The screen: with no window manager the window sits at (0, 0).
  const std::string shot = dir_ + "/screen.xwd";
  ASSERT_EQ(test::run_tool({"/usr/bin/xwd", "-root", "-silent", "-out", shot}, display.name()), 0);
  const cv::Mat screen = test::read_xwd(shot);
  ASSERT_FALSE(screen.empty()) << "not a 32-bit XWD file";
  cv::imwrite(dir_ + "/screen.png", screen);
  std::set<uint32_t> colours;
  for (int y = 0; y < screen.rows; y += 3) {
    for (int x = 0; x < screen.cols; x += 3) {
      const cv::Vec3b p = screen.at<cv::Vec3b>(y, x);
      colours.insert(static_cast<uint32_t>(p[0]) << 16 | static_cast<uint32_t>(p[1]) << 8 | p[2]);
    }
  }
  EXPECT_GT(colours.size(), 50u) << "the screen is blank";
  EXPECT_GE(test::scan_coverage(screen, scan_), 0.9) << "the window shows the published scan";

  // Keys: the pointer over the window gives it the keyboard (no window manager).
  std::string id;
  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "search", "--name", "pasillo-viewer"},
                           display.name(), &id),
            0);
  id = id.substr(0, id.find('\n'));
  ASSERT_FALSE(id.empty());
  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "mousemove", "--window", id, "300", "300"},
                           display.name()),
            0);
  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "key", "2"}, display.name()), 0);
  ASSERT_TRUE(selects->wait_for(1, kTimeoutS)) << viewer.stderr_text();
  EXPECT_EQ(selects->last()->target(), "");
  EXPECT_EQ(selects->last()->method(), pasillo::msg::YawCommand_Constants::METHOD_POTENTIAL);
  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "key", "n"}, display.name()), 0);
  ASSERT_TRUE(selects->wait_for(2, kTimeoutS)) << viewer.stderr_text();
  EXPECT_EQ(selects->last()->target(), telemetry_.source());
  EXPECT_TRUE(selects->last()->active());
  // One key at a time, as a person types (the window keeps the last key of a frame).
  size_t sent = 0;
  for (const char* key : {"i", "s", "x"}) {
    ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "key", key}, display.name()), 0);
    ASSERT_TRUE(laser->wait_for(++sent, kTimeoutS)) << key << ": " << viewer.stderr_text();
  }
  namespace l = pasillo::msg::LaserCommand_Constants;
  const auto commands = laser->samples();
  EXPECT_EQ(commands[0].command(), l::INIT);
  EXPECT_EQ(commands[1].command(), l::START);
  EXPECT_EQ(commands[2].command(), l::STOP);
  // 'p' writes the snapshot now.
  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "key", "p"}, display.name()), 0);
  ASSERT_TRUE(kit::wait_until(
      [&] { return viewer.stderr_text().find("why=key") != std::string::npos; }, kTimeoutS))
      << viewer.stderr_text();
  EXPECT_TRUE(exists(snapshot));
  // 'q' ends the viewer cleanly.
  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "key", "q"}, display.name()), 0);
  const std::optional<int> status = viewer.wait_exit(kTimeoutS);
  ASSERT_TRUE(status.has_value()) << "q did not end the viewer";
  EXPECT_EQ(exit_code(status), 0) << viewer.stderr_text();
}

}  // namespace
}  // namespace pasillo
