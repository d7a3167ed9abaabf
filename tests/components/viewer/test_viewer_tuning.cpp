// The viewer tunes a navigator in flight (issue 15): the real pasillo-navigator
// processes nav_active (strength 20, owns rt/yaw_cmd, safety_radius_m 19.8 from its
// file) and nav_standby (10) steer from scans this test publishes at 25 Hz; the real
// pasillo-viewer window under Xvfb lists nav_active's parameters; '+' (xdotool) steps
// the safety radius to 20: the event is on rt/param_events, from the viewer; a second
// '+' asks 20.2, out of the table's range (0, 20]: refused, the reason in the viewer's
// status line (logged, and drawn in red in the robot view's corner). Meanwhile every
// scan got exactly one command from nav_active through one writer, no sequence gap.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/topics.hpp"
#include "components/viewer/render.hpp"
#include "tests/components/params/steered_flight.hpp"
#include "tests/components/viewer/virtual_display.hpp"
#include "tests/components/viewer/xwd_image.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

constexpr double kTimeoutS = 30.0;

bool exists(const std::string& path) {
  return std::filesystem::exists(path);
}

class ViewerTuning : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "viewer-tuning-" + std::to_string(getpid());
    std::filesystem::create_directories(dir_);
    domain_ = std::make_unique<kit::LoopbackDomain>("viewer-tuning");
    events_ = domain_->sample<pasillo::msg::ParamEventPubSubType>(dds::ParamEventsTopic::name,
                                                                  dds::ParamEventsTopic::qos);
    flight_ = std::make_unique<test::SteeredFlight>(*domain_);
    const std::string config = dir_ + "/navigator.yaml";
    std::ofstream(config) << "safety_radius_m: 19.8  # one step below the range's end\n";
    active_ = start({PASILLO_NAVIGATOR, "--id", "nav_active", "--method", "nd", "--strength", "20",
                     "--active-strength", "1020", "--config", config});
    standby_ = start({PASILLO_NAVIGATOR, "--id", "nav_standby", "--method", "nd", "--strength",
                      "10", "--active-strength", "1010"});
  }
  void TearDown() override {
    flight_->stop();
    for (auto* p : {&viewer_, &active_, &standby_}) {
      if (*p && (*p)->running()) {
        EXPECT_EQ((*p)->terminate(), 0) << (*p)->stderr_text();
      }
    }
    domain_.reset();  // before the flight: its reader's callback uses it
    flight_.reset();
    EXPECT_TRUE(shm_.new_files().empty()) << "Fast DDS files left in /dev/shm";
  }

  std::unique_ptr<kit::ChildProcess> start(std::vector<std::string> argv,
                                           std::vector<std::string> env = {}) {
    std::vector<std::string> full = domain_->env();
    full.insert(full.end(), env.begin(), env.end());
    return std::make_unique<kit::ChildProcess>(std::move(argv), full);
  }
  bool viewer_logged(const std::string& text, double timeout_s = kTimeoutS) {
    return kit::wait_until([&] { return viewer_->stderr_text().find(text) != std::string::npos; },
                           timeout_s);
  }
  // The viewer's events on nav_active so far.
  std::vector<pasillo::msg::ParamEvent> viewer_events() {
    std::vector<pasillo::msg::ParamEvent> mine;
    for (const auto& e : events_->samples()) {
      if (e.node() == "nav_active" && e.who().rfind("pasillo-viewer-", 0) == 0) mine.push_back(e);
    }
    return mine;
  }

  kit::ShmGuard shm_;
  std::string dir_;
  std::unique_ptr<kit::LoopbackDomain> domain_;
  std::shared_ptr<kit::Sampler<pasillo::msg::ParamEventPubSubType>> events_;
  std::unique_ptr<test::SteeredFlight> flight_;
  std::unique_ptr<kit::ChildProcess> active_, standby_, viewer_;
};

// Pixels of the refusal's red text in the robot view's lower right corner (the tuning box).
int red_text_pixels(const cv::Mat& screen) {
  const viewer::RenderOptions o;
  const cv::Rect corner(o.view_px - 470, o.view_px / 2, 470, o.view_px / 2);
  int n = 0;
  const cv::Mat area = screen(corner & cv::Rect(0, 0, screen.cols, screen.rows));
  for (int y = 0; y < area.rows; ++y) {
    for (int x = 0; x < area.cols; ++x) {
      const cv::Vec3b p = area.at<cv::Vec3b>(y, x);
      if (p[2] > 180 && p[1] < 140 && p[0] < 140) ++n;
    }
  }
  return n;
}

TEST_F(ViewerTuning, KeysStepTheSafetyRadiusInFlightAndShowARefusal) {
  if (!exists("/usr/bin/Xvfb") || !exists("/usr/bin/xdotool") || !exists("/usr/bin/xwd")) {
    GTEST_SKIP() << "needs Xvfb, xdotool and xwd (scripts/setup.sh installs xvfb, xdotool, "
                    "x11-apps)";
  }
  test::VirtualDisplay display;
  ASSERT_TRUE(display.ok()) << "no free X display number for Xvfb";
  viewer_ = start({PASILLO_VIEWER}, {"DISPLAY=" + display.name()});
  ASSERT_TRUE(kit::wait_until([&] { return flight_->matched() >= 3; }, kTimeoutS))
      << "two navigators and the viewer read the scans";
  // The scans never stop (a pause longer than the 300 ms deadline hands ownership over).
  flight_->start();
  ASSERT_TRUE(flight_->wait_owner("nav_active", 10, kTimeoutS)) << active_->stderr_text();
  ASSERT_TRUE(viewer_logged("param_list node=nav_active accepted=true keys=6"))
      << viewer_->stderr_text();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const std::size_t window = flight_->published();  // judged from this scan on
  std::this_thread::sleep_for(std::chrono::seconds(1));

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
  // '+' on the selected key (the first: safety_radius_m, step 0.2 m from its range).
  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "key", "plus"}, display.name()), 0);
  ASSERT_TRUE(viewer_logged("param_reply node=nav_active key=safety_radius_m accepted=true"))
      << viewer_->stderr_text();
  ASSERT_TRUE(kit::wait_until([&] { return !viewer_events().empty(); }, kTimeoutS));
  const pasillo::msg::ParamEvent event = viewer_events().front();
  ASSERT_EQ(event.changes().size(), 1u);
  EXPECT_EQ(event.changes()[0].key(), "safety_radius_m");
  EXPECT_EQ(event.changes()[0].old_value(), "19.8");
  EXPECT_EQ(event.changes()[0].new_value(), "20");
  ASSERT_TRUE(viewer_logged("text=\"safety_radius_m 19.8 -> 20 accepted\""))
      << viewer_->stderr_text();

  // '+' again: 20.2 is out of (0, 20] m; the node's reason is on the viewer's screen.
  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "key", "plus"}, display.name()), 0);
  ASSERT_TRUE(viewer_logged("param_reply node=nav_active key=safety_radius_m accepted=false"))
      << viewer_->stderr_text();
  EXPECT_TRUE(viewer_logged(
      "refused=true text=\"refused: safety_radius_m: must be in (0, 20] m, got '20.2'\""))
      << viewer_->stderr_text();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // a frame or two drawn
  const std::string shot = dir_ + "/screen.xwd";
  ASSERT_EQ(test::run_tool({"/usr/bin/xwd", "-root", "-silent", "-out", shot}, display.name()), 0);
  const cv::Mat screen = test::read_xwd(shot);
  ASSERT_FALSE(screen.empty());
  cv::imwrite(dir_ + "/screen.png", screen);  // for a look when it fails
  EXPECT_GT(red_text_pixels(screen), 40) << "the refusal is drawn (red) in the tuning box";

  std::this_thread::sleep_for(std::chrono::seconds(1));
  flight_->stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the last commands arrive
  const std::size_t scans = flight_->published() - window;
  const std::size_t judged = flight_->expect_one_command_per_scan(window, "nav_active");
  EXPECT_EQ(viewer_events().size(), 1u) << "the refused step published nothing";
  const std::string log = active_->stderr_text();
  EXPECT_EQ(log.find("strength_applied"), std::string::npos) << log;
  EXPECT_EQ(log.find("selected"), std::string::npos) << log;
  EXPECT_NE(log.find("config_applied"), std::string::npos) << log;
  EXPECT_EQ(viewer_->stderr_text().find("error"), std::string::npos) << viewer_->stderr_text();

  ASSERT_EQ(test::run_tool({"/usr/bin/xdotool", "key", "q"}, display.name()), 0);
  const std::optional<int> status = viewer_->wait_exit(kTimeoutS);
  ASSERT_TRUE(status.has_value()) << "q did not end the viewer";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << viewer_->stderr_text();
  std::printf("[ figures  ] scans %zu, commands from nav_active %zu, viewer events %zu\n", scans,
              judged, viewer_events().size());
}

}  // namespace
}  // namespace pasillo
