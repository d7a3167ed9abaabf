// The real pasillo-viewer on a recording (--bag, docs/RECORDING.md "The viewer on
// a recording"): an MCAP built here from the real URG-04LX log exp1.dat (each scan
// on /scan_filtered with the core navigator's telemetry and yaw command) is played
// headless. Checked: one video frame per 1/video_fps of recorded time (times the
// rate, from --bag-start), the snapshot after N frames shows the scan recorded at
// that time, two runs give byte-identical files, --loop, bad files and options exit
// 2 with one line, no DDS files; and the same messages published over loopback DDS
// to a live headless viewer give the same robot view as the recording.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/viewer/render.hpp"
#include "tests/components/viewer/bag_flight.hpp"
#include "tests/components/viewer/frame_checks.hpp"
#include "tests/components/viewer/virtual_display.hpp"
#include "tests/components/viewer/xwd_image.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

constexpr double kTimeoutS = 60.0;
constexpr int64_t kFrameNs = 100000000;  // default --video-fps 10

int exit_code(const std::optional<int>& status) {
  return status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int video_frames(const std::string& path) {
  cv::VideoCapture capture(path);
  int frames = 0;
  cv::Mat f;
  while (capture.isOpened() && capture.read(f)) ++frames;
  return frames;
}

// Frames headless playback draws: one at --bag-start, then one every step to the end.
int64_t expected_frames(int64_t duration_ns, int64_t start_ns, int64_t step_ns) {
  return (duration_ns - start_ns + step_ns - 1) / step_ns + 1;
}

class ViewerBag : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "viewer-bag-" + std::to_string(getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(dir_);
    steps_ = bag_test::real_flight(100);
    ASSERT_EQ(steps_.size(), 100u) << "exp1.dat not readable: " << bag_test::kExp1;
    bag_ = dir_ + "/flight.mcap";
    ASSERT_TRUE(bag_test::write_bag(bag_, steps_, layout_));
    duration_ns_ = bag_test::bag_duration_ns(steps_, layout_);
  }
  void TearDown() override {
    children_.clear();
    if (std::getenv("PASILLO_KEEP_TEST_FILES") == nullptr) std::filesystem::remove_all(dir_);
    EXPECT_TRUE(shm_.new_files().empty()) << "Fast DDS files left in /dev/shm";
  }

  // Runs the viewer to its end; its stderr, *status the exit code.
  std::string run(std::vector<std::string> args, int* status,
                  const std::vector<std::string>& env = {}) {
    args.insert(args.begin(), PASILLO_VIEWER);
    children_.push_back(std::make_unique<kit::ChildProcess>(args, env));
    kit::ChildProcess& viewer = *children_.back();
    *status = exit_code(viewer.wait_exit(kTimeoutS));
    return viewer.stderr_text();
  }

  // The scan recorded last at or before position_ns [ns from the first message].
  const sensor_msgs::msg::LaserScan& scan_at(int64_t position_ns) const {
    std::size_t i = 0;
    while (i + 1 < steps_.size() && steps_[i + 1].t_ns <= position_ns) ++i;
    return steps_[i].scan;
  }

  kit::ShmGuard shm_;
  std::string dir_;
  std::string bag_;
  bag_test::BagLayout layout_;
  std::vector<bag_test::FlightStep> steps_;
  int64_t duration_ns_ = 0;
  std::vector<std::unique_ptr<kit::ChildProcess>> children_;
};

TEST_F(ViewerBag, HeadlessVideoHasOneFramePerFramePeriodOfTheRecording) {
  const std::string video = dir_ + "/flight.avi";
  const std::string snapshot = dir_ + "/end.png";
  int status = -1;
  const std::string log =
      run({"--bag", bag_, "--headless", "--video", video, "--snapshot", snapshot}, &status);
  ASSERT_EQ(status, 0) << log;
  const int64_t frames = expected_frames(duration_ns_, 0, kFrameNs);
  EXPECT_NE(log.find("summary frames=" + std::to_string(frames) + " "), std::string::npos) << log;
  EXPECT_EQ(video_frames(video), frames);
  EXPECT_EQ(log.find("started domain"), std::string::npos) << "no participant in --bag mode";
  EXPECT_NE(log.find("messages_applied=300 messages=300 undecodable=0"), std::string::npos) << log;
  const cv::Mat end = cv::imread(snapshot);
  ASSERT_FALSE(end.empty());
  EXPECT_EQ(end.size(), viewer::frame_size(viewer::RenderOptions{}));
  EXPECT_GE(test::scan_coverage(end, steps_.back().scan), 0.9) << "the last scan is drawn";
}

// The whole of exp1.dat (756 scans, 75 s): the video of the flight, and how long it takes.
TEST_F(ViewerBag, TheWholeLogToAVideo) {
  const std::vector<bag_test::FlightStep> steps = bag_test::real_flight(1000);
  ASSERT_EQ(steps.size(), 756u);
  const std::string bag = dir_ + "/exp1.mcap";
  ASSERT_TRUE(bag_test::write_bag(bag, steps));
  const std::string video = dir_ + "/exp1.avi";
  const auto t0 = std::chrono::steady_clock::now();
  int status = -1;
  const std::string log = run({"--bag", bag, "--headless", "--video", video}, &status);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(status, 0) << log;
  const int64_t duration = bag_test::bag_duration_ns(steps, bag_test::BagLayout());
  const int64_t frames = expected_frames(duration, 0, kFrameNs);
  EXPECT_EQ(video_frames(video), frames);
  // A frame every 100 ms of the log shows the latest scan by then: scans 98.8 ms apart
  // on average, some closer, so a few are never on a frame.
  std::size_t shown = 0;
  std::size_t last = steps.size();
  for (int64_t k = 0; k < frames; ++k) {
    const int64_t at = std::min(k * kFrameNs, duration);
    std::size_t i = 0;
    while (i + 1 < steps.size() && steps[i + 1].t_ns <= at) ++i;
    if (i != last) ++shown;
    last = i;
  }
  EXPECT_NE(log.find("scans_rendered=" + std::to_string(shown) + " "), std::string::npos)
      << shown << " scans on the frames: " << log;
  std::printf(
      "exp1.dat: %.3f s recorded, %lld frames showing %zu of 756 scans, %.1f s to play (%.1fx "
      "real time)\n",
      static_cast<double>(duration) * 1e-9, static_cast<long long>(frames), shown, wall_s,
      static_cast<double>(duration) * 1e-9 / wall_s);
}

TEST_F(ViewerBag, RateAndStartChangeTheFramesAsRecordedTimeSays) {
  int status = -1;
  const std::string fast = dir_ + "/fast.avi";
  std::string log = run({"--bag", bag_, "--headless", "--video", fast, "--bag-rate", "2"}, &status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_EQ(video_frames(fast), expected_frames(duration_ns_, 0, 2 * kFrameNs));
  const std::string late = dir_ + "/late.avi";
  log =
      run({"--bag", bag_, "--headless", "--video", late, "--bag-start", "4.5", "--video-fps", "20"},
          &status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_EQ(video_frames(late), expected_frames(duration_ns_, 4500000000, kFrameNs / 2));
  // --duration-s counts recorded seconds: 3 s at 10 Hz from 4.5 s, 31 frames.
  log = run({"--bag", bag_, "--headless", "--bag-start", "4.5", "--duration-s", "3"}, &status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("summary frames=31 "), std::string::npos) << log;
  EXPECT_NE(log.find("position_s=7.500"), std::string::npos) << log;
}

TEST_F(ViewerBag, SnapshotAfterNFramesShowsTheScanRecordedThen) {
  // Frame 31 is drawn at 3.0 s of the recording: the scan of that time, not the last one.
  const std::string snapshot = dir_ + "/at3s.png";
  int status = -1;
  const std::string log = run({"--bag", bag_, "--headless", "--snapshot", snapshot,
                               "--snapshot-after", "31", "--frames", "31"},
                              &status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("frame=31 why=after"), std::string::npos) << log;
  const cv::Mat frame = cv::imread(snapshot);
  ASSERT_FALSE(frame.empty());
  const double then = test::scan_coverage(frame, scan_at(3 * 1000000000LL));
  const double first = test::scan_coverage(frame, steps_.front().scan);
  const double last = test::scan_coverage(frame, steps_.back().scan);
  EXPECT_GE(then, 0.9);
  EXPECT_GT(then, first + 0.1) << "not the first scan";
  EXPECT_GT(then, last + 0.1) << "not the last scan";
}

TEST_F(ViewerBag, TheSameRecordingGivesTheSameFiles) {
  std::vector<std::string> videos, snapshots;
  for (int run_index = 0; run_index < 2; ++run_index) {
    const std::string video = dir_ + "/run" + std::to_string(run_index) + ".avi";
    const std::string snapshot = dir_ + "/run" + std::to_string(run_index) + ".png";
    int status = -1;
    const std::string log = run({"--bag", bag_, "--headless", "--video", video, "--snapshot",
                                 snapshot, "--snapshot-after", "50"},
                                &status);
    ASSERT_EQ(status, 0) << log;
    videos.push_back(file_bytes(video));
    snapshots.push_back(file_bytes(snapshot));
  }
  ASSERT_GT(videos[0].size(), 10000u);
  EXPECT_TRUE(videos[0] == videos[1]) << "the video differs between two runs";
  EXPECT_TRUE(snapshots[0] == snapshots[1]) << "the snapshot differs between two runs";
}

TEST_F(ViewerBag, LoopPlaysAgainFromTheStart) {
  const int64_t once = expected_frames(duration_ns_, 0, kFrameNs);
  int status = -1;
  const std::string log =
      run({"--bag", bag_, "--headless", "--loop", "--frames", std::to_string(once + 10)}, &status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("summary frames=" + std::to_string(once + 10) + " "), std::string::npos)
      << log;
  // Ten frames into the second pass: 0.9 s, the messages of 0.9 s applied again.
  EXPECT_NE(log.find("position_s=0.900"), std::string::npos) << log;
}

TEST_F(ViewerBag, BadFilesAndOptionsExitTwoWithOneLine) {
  const std::string text = dir_ + "/notes.txt";
  std::ofstream(text) << "not a recording\n";
  const std::string raw_only = dir_ + "/raw_only.mcap";
  bag_test::BagLayout raw;
  raw.with_scans = false;
  raw.with_navigator = false;
  raw.raw_scan_too = true;
  ASSERT_TRUE(bag_test::write_bag(raw_only, steps_, raw));
  const std::string missing = dir_ + "/missing.mcap";
  const std::string v = PASILLO_VIEWER;
  kit::expect_refused({
      {{v, "--bag", missing, "--headless"}, missing + ": no such file"},
      {{v, "--bag", text, "--headless"}, text + ": offset 0: not an MCAP file"},
      {{v, "--bag", raw_only, "--headless"},
       raw_only + ": no messages of a topic the viewer draws (recorded: /scan;"},
      {{v, "--bag", bag_, "--bag-start", "60"}, "--bag-start 60: after the end of " + bag_},
      {{v, "--bag", bag_, "--bag-rate", "0"}, "--bag-rate 0: must be in [1/64, 64]"},
      {{v, "--bag", bag_, "--bag-start", "-1"}, "--bag-start -1: must be >= 0"},
      {{v, "--loop"}, "--loop needs --bag"},
  });
}

// The same messages, live over loopback DDS and from the recording: the same robot view.
TEST_F(ViewerBag, LiveAndRecordingDrawTheSameView) {
  // 30 scans, then the last step again 10 times: a still end whatever arrives when.
  const std::vector<bag_test::FlightStep> steps = bag_test::real_flight(30, 10);
  const std::string bag = dir_ + "/live.mcap";
  ASSERT_TRUE(bag_test::write_bag(bag, steps));
  const std::string bag_png = dir_ + "/bag.png";
  int status = -1;
  std::string log = run({"--bag", bag, "--headless", "--snapshot", bag_png}, &status);
  ASSERT_EQ(status, 0) << log;

  const std::string live_png = dir_ + "/live.png";
  {
    kit::LoopbackDomain domain("viewer-bag-test");
    auto* scans =
        domain.writer<sensor_msgs::msg::LaserScanPubSubType>("rt/scan_filtered", "sensor_data");
    auto* telemetry =
        domain.writer<pasillo::msg::NavTelemetryPubSubType>("rt/nav_telemetry", "telemetry");
    auto* yaw = domain.writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
    std::vector<std::string> args = {PASILLO_VIEWER, "--headless", "--snapshot", live_png};
    kit::ChildProcess live(args, domain.env());
    ASSERT_TRUE(kit::LoopbackDomain::wait_matched(scans, 1, kTimeoutS));
    ASSERT_TRUE(kit::LoopbackDomain::wait_matched(telemetry, 1, kTimeoutS));
    ASSERT_TRUE(kit::LoopbackDomain::wait_matched(yaw, 1, kTimeoutS));
    for (const bag_test::FlightStep& s : steps) {
      scans->write(s.scan);
      std::this_thread::sleep_for(std::chrono::milliseconds(3));
      telemetry->write(s.telemetry);
      yaw->write(s.yaw);
      std::this_thread::sleep_for(std::chrono::milliseconds(97));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(800));  // a few status refreshes
    EXPECT_EQ(live.terminate(10.0), 0) << live.stderr_text();
    log = live.stderr_text();
  }
  const cv::Mat from_bag = cv::imread(bag_png);
  const cv::Mat from_live = cv::imread(live_png);
  ASSERT_FALSE(from_bag.empty());
  ASSERT_FALSE(from_live.empty()) << log;
  const cv::Mat a = test::robot_view(from_bag);
  const cv::Mat b = test::robot_view(from_live);
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::Mat grey;
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(grey), 0) << "robot views differ in pixels";
  EXPECT_GE(test::scan_coverage(from_bag, steps.back().scan), 0.9);
}

// The number after "key=" in the last line of log that holds `line` ("" when absent).
std::string last_value(const std::string& log, const std::string& line, const std::string& key) {
  const std::size_t at = log.rfind(line);
  if (at == std::string::npos) return "";
  const std::size_t v = log.find(" " + key + "=", at);
  if (v == std::string::npos) return "";
  const std::size_t begin = v + key.size() + 2;
  return log.substr(begin, log.find_first_of(" \n", begin) - begin);
}

TEST_F(ViewerBag, WindowUnderXvfbTakesThePlaybackKeys) {
  for (const char* tool : {"/usr/bin/Xvfb", "/usr/bin/xwd", "/usr/bin/xdotool"}) {
    if (!std::filesystem::exists(tool)) {
      GTEST_SKIP() << tool << " is missing (scripts/setup.sh installs xvfb, x11-apps, xdotool)";
    }
  }
  test::VirtualDisplay display;
  ASSERT_TRUE(display.ok()) << "no free X display number for Xvfb";
  // A quarter of real time (an eighth after the first key): time for the keys.
  std::vector<std::string> args = {PASILLO_VIEWER, "--bag", bag_, "--bag-rate", "0.25"};
  kit::ChildProcess viewer(args, {"DISPLAY=" + display.name()});
  ASSERT_TRUE(kit::wait_until(
      [&] { return viewer.stderr_text().find("window=true") != std::string::npos; }, kTimeoutS))
      << viewer.stderr_text();
  std::string id;
  ASSERT_TRUE(kit::wait_until(
      [&] {
        return test::run_tool({"/usr/bin/xdotool", "search", "--name", "recording"}, display.name(),
                              &id) == 0;
      },
      kTimeoutS));
  id = id.substr(0, id.find('\n'));
  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "mousemove", "--window", id, "300", "300"},
                           display.name()),
            0);
  // One key at a time, each acted on before the next.
  auto press = [&](const std::string& key, const std::string& logged) {
    const std::size_t before = viewer.stderr_text().size();
    EXPECT_EQ(test::run_tool({"/usr/bin/xdotool", "key", key}, display.name()), 0);
    return kit::wait_until(
        [&] { return viewer.stderr_text().find(logged, before) != std::string::npos; }, kTimeoutS);
  };
  // The window takes keys once it is mapped and under the pointer: '-' until one is
  // heard (each halves the rate; the first heard sets the rate the checks below start at).
  bool heard = false;
  for (int attempt = 0; attempt < 20 && !heard; ++attempt) {
    test::run_tool({"/usr/bin/xdotool", "mousemove", "--window", id, "300", "300"}, display.name());
    test::run_tool({"/usr/bin/xdotool", "key", "minus"}, display.name());
    heard = kit::wait_until(
        [&] { return viewer.stderr_text().find("playback key=-") != std::string::npos; }, 2.0);
  }
  ASSERT_TRUE(heard) << "the window never took a key: " << viewer.stderr_text();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a late second '-' lands
  const double rate = std::stod(last_value(viewer.stderr_text(), "playback key=-", "rate"));
  ASSERT_TRUE(press("space", "playback key=  ")) << viewer.stderr_text();
  std::string log = viewer.stderr_text();
  EXPECT_EQ(last_value(log, "playback key=  ", "paused"), "true") << log;
  const std::string applied = last_value(log, "playback key=  ", "messages_applied");
  ASSERT_TRUE(press("period", "playback key=. ")) << viewer.stderr_text();
  log = viewer.stderr_text();
  EXPECT_EQ(last_value(log, "playback key=. ", "messages_applied"),
            std::to_string(std::stoul(applied) + 1))
      << "a step applies one message: " << log;
  const double stepped = std::stod(last_value(log, "playback key=. ", "position_s"));
  ASSERT_TRUE(press("bracketright", "playback key=] ")) << viewer.stderr_text();
  log = viewer.stderr_text();
  const double seeked = std::stod(last_value(log, "playback key=] ", "position_s"));
  EXPECT_NEAR(seeked, stepped + 5.0, 1e-3) << log;
  ASSERT_TRUE(press("equal", "playback key== ")) << viewer.stderr_text();
  EXPECT_DOUBLE_EQ(std::stod(last_value(viewer.stderr_text(), "playback key== ", "rate")),
                   2 * rate);
  ASSERT_TRUE(press("minus", "playback key=- ")) << viewer.stderr_text();
  EXPECT_DOUBLE_EQ(std::stod(last_value(viewer.stderr_text(), "playback key=- ", "rate")), rate);
  // Paused at the seeked position: the window shows the scan recorded then.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // a status refresh
  const std::string shot = dir_ + "/screen.xwd";
  ASSERT_EQ(test::run_tool({"/usr/bin/xwd", "-root", "-silent", "-out", shot}, display.name()), 0);
  const cv::Mat screen = test::read_xwd(shot);
  ASSERT_FALSE(screen.empty());
  const int64_t at = std::llround(seeked * 1e9);
  EXPECT_GE(test::scan_coverage(screen, scan_at(at)), 0.9) << "the frame of the seeked time";
  // A key that would send something live sends nothing here; q ends it.
  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "key", "2"}, display.name()), 0);
  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "key", "q"}, display.name()), 0);
  const std::optional<int> status = viewer.wait_exit(kTimeoutS);
  ASSERT_TRUE(status.has_value()) << "q did not end the viewer";
  EXPECT_EQ(exit_code(status), 0) << viewer.stderr_text();
  EXPECT_EQ(viewer.stderr_text().find("sent topic"), std::string::npos);
}

}  // namespace
}  // namespace pasillo
