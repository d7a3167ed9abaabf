// The app in standalone mode over a fake HAL: an in-process URG-04LX answers
// the SCIP 2.0 session on the fake laser SCI and streams scans of a recorded
// log (exp1.dat) as SCIP bytes; the app's ND pulses and NavSummary messages
// must equal core::Navigator (method nd) run on the same median-filtered scans.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "components/urg_emulator/log_scan_source.hpp"
#include "core/filter/median_filter.hpp"
#include "core/nav/navigator.hpp"
#include "core/nav/obstacle_sectors.hpp"
#include "core/scip/angle_model.hpp"
#include "core/scip/command.hpp"
#include "core/scip/ranges.hpp"
#include "core/scip/reply_encoder.hpp"
#include "fake_hal.hpp"
#include "firmware/app/app.hpp"
#include "link_frames.hpp"

namespace pasillo {
namespace firmware {
namespace {

namespace link = core::link;
namespace scip = core::scip;

// Answers commands written to `sci.tx`, streams a scan every 100 ms while MS runs.
class FakeUrg {
 public:
  FakeUrg(test::FakeSci& sci, test::FakeClock& clock, const std::string& log)
      : sci_(sci), clock_(clock) {
    std::string error;
    source_ = urg::LogScanSource::open(log, &error);
    EXPECT_TRUE(source_ != nullptr) << error;
  }
  void step() {
    const bool heard = sci_.baud == rate;  // at another rate the sensor sees garbage
    for (uint8_t b : sci_.take_tx()) {
      if (!heard) continue;
      if (b != '\n') {
        line_.push_back(b);
        continue;
      }
      answer();
      line_.clear();
    }
    if (streaming_ && clock_.now_ms() - last_scan_ms_ >= 100u) {
      last_scan_ms_ = clock_.now_ms();
      std::vector<uint32_t> raw;
      std::string error;
      ASSERT_TRUE(source_->next_scan(&raw, &error)) << error;
      for (auto& v : raw) {
        if (v > 4095u) v = 0u;  // beyond the 2-character encoding: no return (as the emulator)
      }
      const uint32_t stamp = static_cast<uint32_t>(sent_.size() * 100u + 5000u);
      put_scan(raw, stamp);
      sent_.push_back(raw);
      stamps_.push_back(stamp);
    }
  }
  std::vector<std::string> commands;
  std::vector<std::vector<uint32_t>> sent_;
  std::vector<uint32_t> stamps_;
  bool streaming_ = false;
  uint32_t rate = 115200u;  // the sensor's bit rate [bit/s]

 private:
  void put(const uint8_t* b, size_t n) { sci_.inject(std::vector<uint8_t>(b, b + n)); }
  void put_scan(const std::vector<uint32_t>& raw, uint32_t stamp) {
    std::vector<uint8_t> out(scip::scan_reply_size(ms_, raw.size()) + 16);
    size_t n = 0;
    ASSERT_EQ(
        scip::encode_scan_reply(ms_, stamp, raw.data(), raw.size(), out.data(), out.size(), &n),
        core::Status::kOk);
    put(out.data(), n);
  }
  void answer() {
    scip::Command c;
    commands.emplace_back(line_.begin(), line_.end());
    ASSERT_EQ(scip::parse_command(line_.data(), line_.size(), &c), core::Status::kOk);
    uint8_t out[512];
    size_t n = 0;
    switch (c.id) {
      case scip::CommandId::kQt:
        streaming_ = false;
        scip::encode_status_reply(c, '0', '0', out, sizeof(out), &n);
        break;
      case scip::CommandId::kSs:
        scip::encode_status_reply(c, '0', c.baud == rate ? '3' : '0', out, sizeof(out), &n);
        put(out, n);
        rate = c.baud;  // after the reply
        return;
      case scip::CommandId::kScip20:
        scip::encode_status_reply(c, '0', 'E', out, sizeof(out), &n);
        break;
      case scip::CommandId::kVv: {
        const char* lines[] = {"VEND:Hokuyo Automatic Co.,Ltd.", "PROD:SOKUIKI Sensor URG-04LX",
                               "FIRM:3.3.00", "PROT:SCIP 2.0", "SERI:H0000000"};
        scip::encode_param_reply(c, lines, 5, out, sizeof(out), &n);
        break;
      }
      case scip::CommandId::kPp: {
        const char* lines[] = {"MODL:URG-04LX(Hokuyo Automatic Co.,Ltd.)",
                               "DMIN:20",
                               "DMAX:5600",
                               "ARES:1024",
                               "AMIN:44",
                               "AMAX:725",
                               "AFRT:384",
                               "SCAN:600"};
        scip::encode_param_reply(c, lines, 8, out, sizeof(out), &n);
        break;
      }
      case scip::CommandId::kMs:
        ms_ = c;
        scip::encode_status_reply(c, '0', '0', out, sizeof(out), &n);
        streaming_ = true;
        last_scan_ms_ = clock_.now_ms();
        break;
      default: ADD_FAILURE() << "unexpected command";
    }
    put(out, n);
  }
  test::FakeSci& sci_;
  test::FakeClock& clock_;
  std::unique_ptr<urg::LogScanSource> source_;
  std::vector<uint8_t> line_;
  scip::Command ms_{};
  uint32_t last_scan_ms_ = 0;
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
  urg_->rate = 19200u;  // fresh from power-on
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
