// rt/diagnostics from the real processes, read by a DiagnosticsMonitor on a
// loopback domain (issue 15, section 2, "done when"): pasillo-laser's scan rate
// is OK at the URG emulator's normal rate and WARN when the emulator scans
// slower; pasillo-gateway's link goes WARN/ERROR over lossy radios (and is OK
// without loss); a pasillo-filter killed with SIGKILL reads STALE within the
// monitor's timeout. Levels are judged after the windows have filled.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "components/common/diagnostics/diagnostics_monitor.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

using diagnostics::Level;
using diagnostics::StatusSnapshot;
using Clock = std::chrono::steady_clock;

const std::string kLog = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";

class DiagnosticsProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = std::make_unique<kit::LoopbackDomain>("diagnostics-test");
    monitor_ = std::make_unique<diagnostics::DiagnosticsMonitor>(domain_->node(), 3.0);
    base_ = ::testing::TempDir() + "diag-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name();
  }
  void TearDown() override {
    for (auto it = children_.rbegin(); it != children_.rend(); ++it) {
      if ((*it)->running()) (*it)->terminate();
    }
    children_.clear();
    domain_.reset();  // its reader calls the monitor: delete the node first
    monitor_.reset();
    std::remove(pwm_log_.c_str());
    EXPECT_TRUE(shm_.new_files().empty()) << "Fast DDS files left in /dev/shm";
  }

  kit::ChildProcess& start(std::vector<std::string> argv, bool dds = true) {
    children_.push_back(std::make_unique<kit::ChildProcess>(
        std::move(argv), dds ? domain_->env() : std::vector<std::string>{}));
    return *children_.back();
  }
  void wait_for_path(const std::string& path) {
    ASSERT_TRUE(kit::wait_until([&] { return ::access(path.c_str(), F_OK) == 0; }, 10.0)) << path;
  }
  std::optional<StatusSnapshot> status(const std::string& name) const {
    for (const auto& node : monitor_->snapshot()) {
      for (const auto& s : node.statuses) {
        if (s.name == name) return s;
      }
    }
    return std::nullopt;
  }
  // Waits until `name` reads `level` (and no better); returns the status.
  std::optional<StatusSnapshot> wait_level(const std::string& name, Level level, double timeout_s) {
    std::optional<StatusSnapshot> got;
    kit::wait_until(
        [&] {
          got = status(name);
          return got && got->level == level;
        },
        timeout_s);
    return got;
  }
  static std::string describe(const std::optional<StatusSnapshot>& s) {
    if (!s) return "(no status)";
    std::string text = std::string(diagnostics::level_name(s->level)) + " \"" + s->message + "\"";
    for (const auto& kv : s->values) text += " " + kv.first + "=" + kv.second;
    return text;
  }
  static std::string value(const StatusSnapshot& s, const std::string& key) {
    for (const auto& kv : s.values) {
      if (kv.first == key) return kv.second;
    }
    return "";
  }
  std::string logs() const {
    std::string text;
    for (const auto& c : children_) text += "---\n" + c->stderr_text();
    return text;
  }
  // The laser driver over the URG emulator scanning every `period_ms`.
  void start_laser(int period_ms) {
    const std::string link = base_ + "-urg";
    start({PASILLO_URG_EMULATOR, "--log", kLog, "--pty-link", link, "--scan-period-ms",
           std::to_string(period_ms)},
          false);
    wait_for_path(link);
    start({PASILLO_LASER, "--port", link});
  }

  kit::ShmGuard shm_;
  std::unique_ptr<kit::LoopbackDomain> domain_;
  std::unique_ptr<diagnostics::DiagnosticsMonitor> monitor_;
  std::vector<std::unique_ptr<kit::ChildProcess>> children_;
  std::string base_;
  std::string pwm_log_;
};

TEST_F(DiagnosticsProcess, LaserScanRateIsOkAtTheSensorRate) {
  start_laser(100);
  // The 5 s window filled: OK, and it stays OK for 3 s.
  std::optional<StatusSnapshot> s;
  ASSERT_TRUE(kit::wait_until(
      [&] {
        s = status("laser: scan rate");
        return s && s->level == Level::kOk && s->message != "measuring" &&
               std::stod(value(*s, "window_s")) >= 4.9;
      },
      25.0))
      << describe(s) << logs();
  for (int i = 0; i < 6; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    s = status("laser: scan rate");
    ASSERT_TRUE(s);
    EXPECT_EQ(s->level, Level::kOk) << describe(s);
  }
  const auto device = status("laser: device");
  ASSERT_TRUE(device) << logs();
  EXPECT_EQ(device->level, Level::kOk) << describe(device);
  EXPECT_FALSE(value(*device, "serial").empty()) << describe(device);
  EXPECT_EQ(device->hardware_id, value(*device, "serial"));
  std::printf("[ figures  ] laser at 100 ms: %s\n", describe(s).c_str());
}

TEST_F(DiagnosticsProcess, LaserScanRateWarnsWhenTheSensorIsSlow) {
  start_laser(250);  // 4 Hz against the 8.0-10.0 Hz the settings and PP give
  std::optional<StatusSnapshot> s;
  // "not streaming" WARNs while the driver connects; then the rate is judged.
  ASSERT_TRUE(kit::wait_until(
      [&] {
        s = status("laser: scan rate");
        return s && s->level == Level::kWarn && s->message.find("too low") != std::string::npos &&
               std::stod(value(*s, "window_s")) >= 4.9;
      },
      25.0))
      << describe(s) << logs();
  std::printf("[ figures  ] laser at 250 ms: %s\n", describe(s).c_str());
}

// pasillo-gateway over a pair of emulated radios with `loss`, the firmware on the
// host behind radio B, a navigator's commands at 20 Hz.
class GatewayDiagnostics : public DiagnosticsProcess {
 protected:
  void start_link(double loss) {
    const std::string a = base_ + "-gw", b = base_ + "-fw";
    pwm_log_ = base_ + "-pwm.csv";
    start({PASILLO_XBEE_EMULATOR, "--a-link", a, "--b-link", b, "--loss", std::to_string(loss),
           "--seed", "5"},
          false);
    wait_for_path(a);
    wait_for_path(b);
    start({PASILLO_FIRMWARE_HOST, "--link", b, "--mode", "companion", "--pwm-log", pwm_log_},
          false);
    wait_for_path(pwm_log_);
    start({PASILLO_GATEWAY, "--port", a, "--transport", "xbee"});
  }
};

TEST_F(GatewayDiagnostics, LinkIsOkWithoutLoss) {
  start_link(0.0);
  std::optional<StatusSnapshot> s;
  // After the 10 s window has filled (the first statuses say "no link status yet").
  std::this_thread::sleep_for(std::chrono::seconds(12));
  s = wait_level("gateway: link", Level::kOk, 10.0);
  ASSERT_TRUE(s && s->level == Level::kOk) << describe(s) << logs();
  const auto firmware = status("gateway: firmware");
  ASSERT_TRUE(firmware) << logs();
  EXPECT_FALSE(value(*firmware, "pulse_us").empty()) << describe(firmware);
  std::printf("[ figures  ] xbee, no loss: %s\n", describe(s).c_str());
}

TEST_F(GatewayDiagnostics, LinkWarnsOrErrsOverLossyRadios) {
  start_link(0.4);
  std::optional<StatusSnapshot> s;
  ASSERT_TRUE(kit::wait_until(
      [&] {
        s = status("gateway: link");
        return s && (s->level == Level::kWarn || s->level == Level::kError) &&
               s->message.find("lossy") != std::string::npos;
      },
      30.0))
      << describe(s) << logs();
  std::printf("[ figures  ] xbee, 40 %% loss: %s\n", describe(s).c_str());
}

TEST_F(DiagnosticsProcess, AKilledFilterReadsStaleWithinTheTimeout) {
  kit::ChildProcess& filter = start({PASILLO_FILTER});
  std::optional<StatusSnapshot> s;
  ASSERT_TRUE(kit::wait_until(
      [&] {
        s = status("filter: scans");
        return s && s->level != Level::kStale;
      },
      20.0))
      << logs();
  filter.signal(SIGKILL);
  const auto killed = Clock::now();
  ASSERT_TRUE(kit::wait_until(
      [&] {
        s = status("filter: scans");
        return s && s->level == Level::kStale;
      },
      10.0))
      << describe(s);
  const double after_s = std::chrono::duration<double>(Clock::now() - killed).count();
  // 3 s timeout after the last array (1 Hz), judged at the polling step.
  EXPECT_LT(after_s, 3.0 + 1.0 + 0.5) << describe(s);
  EXPECT_GT(after_s, 2.0) << describe(s);
  for (const auto& node : monitor_->snapshot()) {
    if (node.node == "filter") {
      EXPECT_EQ(node.level, Level::kStale);
    }
  }
  filter.wait_exit(5.0);
  std::printf("[ figures  ] filter killed: STALE after %.2f s (%s)\n", after_s,
              describe(s).c_str());
}

// A navigator's statuses carry its id in the node name and its file's thresholds.
TEST_F(DiagnosticsProcess, NavigatorStatusesAreNamedAfterItsIdWithTheFilesThresholds) {
  start({PASILLO_NAVIGATOR, "--id", "t1", "--config",
         kit::source_path("deploy/config/navigator.yaml")});
  std::optional<StatusSnapshot> compute, yaw;
  ASSERT_TRUE(kit::wait_until(
      [&] {
        compute = status("navigator_t1: compute time");
        yaw = status("navigator_t1: yaw_cmd");
        return compute && yaw && status("navigator_t1: scans") && status("navigator_t1: situation");
      },
      20.0))
      << logs();
  EXPECT_EQ(value(*compute, "p99_warn_us"), "20000") << describe(compute);
  EXPECT_EQ(value(*yaw, "writes_yaw"), "true") << describe(yaw);
  EXPECT_EQ(value(*yaw, "selected"), "false") << describe(yaw);  // standby until selected
  std::printf("[ figures  ] navigator t1: %s\n", describe(yaw).c_str());
}

// pasillo-sim flying the gap alone (the firmware navigates: no chain): "sim: real-time
// factor" is measured once flying. The level is printed, not judged strictly (the machine
// is shared); the factor must not be an ERROR's.
TEST_F(DiagnosticsProcess, SimPublishesItsRealTimeFactorWhileFlying) {
  start({PASILLO_SIM, "--scenario", kit::source_path("sim/scenarios/gap.yaml"), "--seed", "2",
         "--laser-link", base_ + "-urg", "--link", base_ + "-link", "--standalone",
         "--navigator-config", kit::source_path("deploy/config/navigator.yaml"), "--filter-config",
         kit::source_path("deploy/config/filter.yaml"), "--wait-for-link-s", "20"});
  std::optional<StatusSnapshot> s;
  ASSERT_TRUE(kit::wait_until(
      [&] {
        s = status("sim: real-time factor");
        return s && s->message.rfind("real-time factor", 0) == 0;
      },
      30.0))
      << describe(s) << logs();
  EXPECT_NE(s->level, Level::kError) << describe(s);
  const double factor = std::stod(value(*s, "real_time_factor"));
  EXPECT_GT(factor, 0.5) << describe(s);
  EXPECT_LT(factor, 1.5) << describe(s);
  std::printf("[ figures  ] sim standalone: %s\n", describe(s).c_str());
}

}  // namespace
}  // namespace pasillo
