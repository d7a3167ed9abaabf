// The app in standalone mode over a fake HAL: the in-process URG-04LX
// (core::scip::Responder) answers the SCIP 2.0 session on the fake laser SCI
// and streams scans of a recorded log (exp1.dat) as SCIP bytes; the app's ND pulses and NavSummary
// messages must equal core::Navigator (method nd) run on the same median-filtered scans.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "components/urg_emulator/log_scan_source.hpp"
#include "core/filter/median_filter.hpp"
#include "core/nav/navigator.hpp"
#include "core/nav/obstacle_sectors.hpp"
#include "core/scip/angle_model.hpp"
#include "core/scip/ranges.hpp"
#include "core/scip/responder.hpp"
#include "fake_hal.hpp"
#include "firmware/app/app.hpp"
#include "link_frames.hpp"

namespace pasillo {
namespace firmware {
namespace {

namespace link = core::link;
namespace scip = core::scip;

// The URG-04LX on the fake laser SCI: core::scip::Responder, heard only at its own rate (at
// another rate the sensor sees garbage), a scan of the recorded log every 100 ms while MS runs.
class FakeUrg : public scip::ResponderPort, public scip::ResponderScanSource {
 public:
  FakeUrg(test::FakeSci& sci, test::FakeClock& clock, const std::string& log,
          uint32_t power_on_baud = 115200u)
      : sci_(sci), clock_(clock), responder_(config(power_on_baud), *this, *this) {
    std::string error;
    source_ = urg::LogScanSource::open(log, &error);
    EXPECT_TRUE(source_ != nullptr) << error;
  }
  void step() {
    const std::vector<uint8_t> bytes = sci_.take_tx();
    if (sci_.baud == responder_.baud()) {
      for (uint8_t b : bytes) {
        if (b != '\n') {
          line_.push_back(static_cast<char>(b));
        } else {
          commands.push_back(line_);
          line_.clear();
        }
      }
      responder_.receive(bytes.data(), bytes.size(), clock_.now_ms());
    }
    responder_.poll(clock_.now_ms());
  }
  size_t bad_commands() const { return responder_.stats().bad_commands; }

  std::vector<std::string> commands;         // command lines heard, in order
  std::vector<std::vector<uint32_t>> sent_;  // the scans streamed, as encoded
  std::vector<uint32_t> stamps_;             // and their timestamps [ms]

 private:
  static scip::ResponderConfig config(uint32_t power_on_baud) {
    scip::ResponderConfig c;
    c.power_on_baud = power_on_baud;
    return c;
  }
  void write(const uint8_t* reply, size_t n, const scip::ReplyInfo& info) override {
    sci_.inject(std::vector<uint8_t>(reply, reply + n));
    if (info.scan) stamps_.push_back(info.sensor_ms);
  }
  void set_baud(uint32_t) override {}  // responder_.baud() is the rate it hears at
  bool next_scan(uint32_t* raw, size_t count) override {
    std::vector<uint32_t> scan;
    std::string error;
    EXPECT_TRUE(source_->next_scan(&scan, &error)) << error;
    if (scan.size() != count) return false;
    for (auto& v : scan) {
      if (v > 4095u) v = 0u;  // beyond the 2-character encoding: no return (as the responder)
    }
    std::copy(scan.begin(), scan.end(), raw);
    sent_.push_back(scan);
    return true;
  }

  test::FakeSci& sci_;
  test::FakeClock& clock_;
  scip::Responder responder_;
  std::unique_ptr<urg::LogScanSource> source_;
  std::string line_;
};

const std::string kLog = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";

class StandaloneApp : public ::testing::Test {
 protected:
  void SetUp() override {
    config_.mode = link::FirmwareMode::kStandalone;
    app_.reset(new App(config_, board_.hal()));
    urg_.reset(new FakeUrg(board_.laser, board_.clock, kLog));
    ASSERT_TRUE(app_->start().is_ok());
  }
  void run_ms(uint64_t ms) {
    for (uint64_t t = 0; t < ms; t += 5) {
      board_.clock.advance_ms(5);
      urg_->step();
      app_->step();
    }
  }
  void command(link::LaserAction a) {
    board_.link.inject(test::frame_message(test::make_laser_command(a)));
  }

  test::FakeBoard board_;
  FirmwareConfig config_;
  std::unique_ptr<App> app_;
  std::unique_ptr<FakeUrg> urg_;
};

TEST_F(StandaloneApp, SessionScansAndNdPulsesEqualTheReferenceNavigator) {
  EXPECT_EQ(app_->status().laser_state, link::LaserStateCode::kUninitialised);
  command(link::LaserAction::kInit);
  command(link::LaserAction::kStart);  // queued until the init has finished
  run_ms(100);
  ASSERT_GE(urg_->commands.size(), 5u);
  EXPECT_EQ(urg_->commands[0], "QT");
  EXPECT_EQ(urg_->commands[1], "SCIP2.0");
  EXPECT_EQ(urg_->commands[2], "VV");
  EXPECT_EQ(urg_->commands[3], "PP");
  EXPECT_EQ(urg_->commands[4], "MS0044072500000");  // thesis annex A
  EXPECT_EQ(app_->status().laser_state, link::LaserStateCode::kSending);
  const std::vector<uint8_t> before = board_.link.take_tx();
  (void)before;
  run_ms(3000);
  const AppStatus s = app_->status();
  ASSERT_GE(urg_->sent_.size(), 29u);
  EXPECT_GE(s.scans_navigated + 1, urg_->sent_.size());

  // Reference: raw -> metres -> median (K=2) -> core::Navigator (nd), dt from the stamps.
  scip::ScanGeometry g;
  ASSERT_EQ(scip::scan_geometry(scip::kUrg04lxModel, 44, 725, 0, 2, &g), core::Status::kOk);
  std::unique_ptr<core::NavigatorWorkspace> ws(new core::NavigatorWorkspace());
  core::Navigator reference(core::NavigatorConfig(), *ws);
  std::unique_ptr<core::NavResult> result(new core::NavResult());
  std::vector<float> expected_yaw;
  std::vector<std::vector<core::Point2>> expected_obstacles;
  for (size_t k = 0; k < urg_->sent_.size(); ++k) {
    std::vector<float> m(682), f(682);
    for (size_t i = 0; i < 682; ++i) m[i] = scip::raw_to_metres(urg_->sent_[k][i]);
    core::ScanView v{m.data(),      682,          g.angle_min_rad, g.angle_increment_rad,
                     g.range_min_m, g.range_max_m};
    ASSERT_EQ(core::median_filter(v, core::MedianFilterConfig(), f.data(), 682), core::Status::kOk);
    v.range_m = f.data();
    core::Point2 pts[link::kMaxObstaclePoints];
    const size_t n =
        core::nearest_per_sector(v, core::NavigatorConfig().safety_radius_m,
                                 link::kMaxObstaclePoints, pts, link::kMaxObstaclePoints);
    expected_obstacles.push_back(std::vector<core::Point2>(pts, pts + n));
    const float dt = k == 0 ? g.scan_time_s : 0.1f;
    ASSERT_EQ(reference.step(v, dt, result.get()), core::Status::kOk);
    expected_yaw.push_back(result->yaw_rad);
  }

  // What the firmware sent: one NavSummary per navigated scan, in order.
  // Each NavSummary right after the NavObstacles of the same scan (the thesis's ground
  // station showed the obstacles being detected).
  std::vector<link::NavSummary> summaries;
  std::vector<link::NavObstacles> obstacles;
  link::MessageType previous = link::MessageType::kHeartbeat;
  for (const auto& f : test::parse_sent(board_.link.take_tx())) {
    ASSERT_TRUE(f.decoded);
    if (f.message.type == link::MessageType::kNavSummary) {
      EXPECT_EQ(previous, link::MessageType::kNavObstacles);
      summaries.push_back(f.message.nav_summary);
    }
    if (f.message.type == link::MessageType::kNavObstacles) {
      obstacles.push_back(f.message.nav_obstacles);
    }
    previous = f.message.type;
  }
  ASSERT_EQ(obstacles.size(), summaries.size());
  size_t with_points = 0;
  for (size_t k = 0; k < obstacles.size() && k < expected_obstacles.size(); ++k) {
    ASSERT_EQ(obstacles[k].count, expected_obstacles[k].size()) << "scan " << k;
    for (size_t i = 0; i < obstacles[k].count; ++i) {
      EXPECT_NEAR(0.01f * obstacles[k].point[i].x_cm, expected_obstacles[k][i].x, 0.0051f);
      EXPECT_NEAR(0.01f * obstacles[k].point[i].y_cm, expected_obstacles[k][i].y, 0.0051f);
    }
    if (obstacles[k].count > 0) ++with_points;
  }
  EXPECT_GT(with_points, 0u);  // the log has walls inside R
  ASSERT_GE(summaries.size(), urg_->sent_.size() - 1);
  int turning = 0;
  for (size_t k = 0; k < summaries.size(); ++k) {
    EXPECT_FLOAT_EQ(summaries[k].yaw_rad, expected_yaw[k]) << "scan " << k;
    if (yaw_to_pulse_us(config_.pwm, expected_yaw[k]) != 1500u) ++turning;
  }
  EXPECT_GT(turning, 0);  // the log makes ND turn

  // PWM: every change is the pulse of one of the expected set-points (or neutral at boot).
  std::vector<uint16_t> expected_cmpa = {pulse_to_cmpa(app_->pwm_timing(), 1500.0f)};
  for (size_t k = 0; k < summaries.size(); ++k) {
    const uint16_t c = pulse_to_cmpa(
        app_->pwm_timing(), static_cast<float>(yaw_to_pulse_us(config_.pwm, expected_yaw[k])));
    if (c != expected_cmpa.back()) expected_cmpa.push_back(c);
  }
  EXPECT_EQ(board_.pwm.cmpa, expected_cmpa);
  EXPECT_EQ(s.flags, 0u);
  EXPECT_EQ(app_->laser_stats().frames_rejected, 0u);
  EXPECT_EQ(urg_->bad_commands(), 0u);
  EXPECT_EQ(urg_->stamps_.size(), urg_->sent_.size());
  std::printf(
      "standalone: %zu scans sent, %u navigated, %zu NavSummary, %d turning, %zu pulse changes\n",
      urg_->sent_.size(), s.scans_navigated, summaries.size(), turning, board_.pwm.cmpa.size());

  // Stop: QT, state stopped, neutral with the bad-state flag.
  command(link::LaserAction::kStop);
  run_ms(50);
  EXPECT_EQ(urg_->commands.back(), "QT");
  const AppStatus stopped = app_->status();
  EXPECT_EQ(stopped.laser_state, link::LaserStateCode::kStopped);
  EXPECT_EQ(stopped.pulse_us, 1500u);
  EXPECT_EQ(stopped.flags & link::kTelemetryBadState, link::kTelemetryBadState);
}

TEST_F(StandaloneApp, StartBeforeInitIsRejectedAndSetpointsAreIgnored) {
  command(link::LaserAction::kStart);
  board_.link.inject(test::frame_message(test::make_setpoint(0.5f)));
  run_ms(50);
  const AppStatus s = app_->status();
  EXPECT_EQ(s.commands_rejected, 1u);
  EXPECT_EQ(s.setpoints_ignored, 1u);
  EXPECT_EQ(s.pulse_us, 1500u);
  EXPECT_TRUE(urg_->commands.empty());
}

TEST_F(StandaloneApp, SilentLaserTimesOutAfterTheRetries) {
  // Nobody answers: QT at every URG rate (115200, the power-on 19200, the others),
  // three rounds, 400 ms each, then the session gives up.
  urg_.reset();
  command(link::LaserAction::kInit);
  for (int i = 0; i < 2000; ++i) {
    board_.clock.advance_ms(5);
    app_->step();
  }
  std::string sent(board_.laser.tx.begin(), board_.laser.tx.end());
  std::string qt24;
  for (int i = 0; i < 24; ++i) qt24 += "QT\n";
  EXPECT_EQ(sent, qt24);
  const std::vector<uint32_t> round = {115200u, 19200u,  38400u,  57600u,
                                       230400u, 250000u, 500000u, 750000u};
  std::vector<uint32_t> rounds;
  for (int r = 0; r < 3; ++r) rounds.insert(rounds.end(), round.begin(), round.end());
  EXPECT_EQ(board_.laser.bauds, rounds);
  EXPECT_EQ(app_->laser_stats().timeouts, 1u);
  EXPECT_EQ(app_->status().laser_state, link::LaserStateCode::kUninitialised);
}

TEST(StandaloneProbe, OnlyTheConfiguredRates) {
  // probe_all_rates off: 115200 and the power-on 19200, three rounds.
  test::FakeBoard board;
  FirmwareConfig c;
  c.mode = link::FirmwareMode::kStandalone;
  c.laser.probe_all_rates = false;
  App app(c, board.hal());
  ASSERT_TRUE(app.start().is_ok());
  board.link.inject(test::frame_message(test::make_laser_command(link::LaserAction::kInit)));
  for (int i = 0; i < 600; ++i) {
    board.clock.advance_ms(5);
    app.step();
  }
  EXPECT_EQ(std::string(board.laser.tx.begin(), board.laser.tx.end()), "QT\nQT\nQT\nQT\nQT\nQT\n");
  EXPECT_EQ(board.laser.bauds,
            (std::vector<uint32_t>{115200u, 19200u, 115200u, 19200u, 115200u, 19200u}));
  EXPECT_EQ(app.laser_stats().timeouts, 1u);
  EXPECT_EQ(app.status().laser_state, link::LaserStateCode::kUninitialised);
}

TEST_F(StandaloneApp, SensorAtPowerOnRateIsSwitchedWithSs) {
  urg_.reset(new FakeUrg(board_.laser, board_.clock, kLog, 19200u));  // fresh from power-on
  command(link::LaserAction::kInit);
  command(link::LaserAction::kStart);
  run_ms(3000);
  // QT unheard at 115200, QT at 19200, SCIP2.0, SS115200, then the session at 115200
  ASSERT_GE(urg_->commands.size(), 6u);
  EXPECT_EQ(urg_->commands[0], "QT");
  EXPECT_EQ(urg_->commands[1], "SCIP2.0");
  EXPECT_EQ(urg_->commands[2], "SS115200");
  EXPECT_EQ(urg_->commands[3], "VV");
  EXPECT_EQ(urg_->commands[4], "PP");
  EXPECT_EQ(urg_->commands[5], "MS0044072500000");
  EXPECT_EQ(board_.laser.bauds, (std::vector<uint32_t>{115200u, 19200u, 115200u}));
  EXPECT_EQ(app_->laser_stats().baud_switches, 1u);
  EXPECT_EQ(app_->status().laser_state, link::LaserStateCode::kSending);
  EXPECT_GE(app_->status().scans_navigated, 10u);
}

TEST(StandaloneAutostart, InitsAndStartsWithoutACommand) {
  test::FakeBoard board;
  FirmwareConfig c;
  c.mode = link::FirmwareMode::kStandalone;
  c.laser.autostart = true;
  App app(c, board.hal());
  FakeUrg urg(board.laser, board.clock, kLog);
  ASSERT_TRUE(app.start().is_ok());
  for (int i = 0; i < 200; ++i) {
    board.clock.advance_ms(5);
    urg.step();
    app.step();
  }
  EXPECT_EQ(app.status().laser_state, link::LaserStateCode::kSending);
  EXPECT_GE(app.status().scans_navigated, 5u);
}

}  // namespace
}  // namespace firmware
}  // namespace pasillo
