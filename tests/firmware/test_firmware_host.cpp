// pasillo-firmware-host as a process on a pty: YawSetpoint frames give their
// pulse rows in the PWM log, silence gives neutral after 300 ms (measured),
// corrupted bytes are counted and never give a wrong pulse, heartbeats and
// telemetry come back, bad options exit 2 with one line; standalone mode
// against pasillo-urg-emulator gives ND pulses and NavSummary frames.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "firmware/app/yaw_pwm.hpp"
#include "host_peer.hpp"
#include "tests/kit/child_process.hpp"

namespace pasillo {
namespace firmware {
namespace {

namespace link = core::link;
using test::frame_message;
using test::make_setpoint;

const std::string kConfig = std::string(PASILLO_SOURCE_DIR) + "/deploy/config/firmware.yaml";
const std::string kLog = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";

std::string temp_path(const std::string& name) {
  static int counter = 0;
  return ::testing::TempDir() + "fw-" + std::to_string(getpid()) + "-" + std::to_string(counter++) +
         "-" + name;
}

void sleep_ms(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

// Waits for a row with `pulse` after index `from`; its index or -1.
long wait_for_pulse(const std::string& log, long pulse, std::size_t from, double timeout_s) {
  long found = -1;
  kit::wait_until(
      [&] {
        const auto rows = test::read_pwm_log(log);
        for (std::size_t i = from; i < rows.size(); ++i) {
          if (rows[i].pulse_us == pulse) {
            found = static_cast<long>(i);
            return true;
          }
        }
        return false;
      },
      timeout_s);
  return found;
}

class FirmwareHost : public ::testing::Test {
 protected:
  void start(std::vector<std::string> extra = {}) {
    std::string error;
    ASSERT_TRUE(ground_.open(&error)) << error;
    pwm_log_ = temp_path("pwm.csv");
    std::vector<std::string> argv = {PASILLO_FIRMWARE_HOST,
                                     "--link",
                                     ground_.device(),
                                     "--pwm-log",
                                     pwm_log_,
                                     "--config",
                                     kConfig};
    argv.insert(argv.end(), extra.begin(), extra.end());
    process_.reset(new kit::ChildProcess(argv));
    ASSERT_GE(wait_for_pulse(pwm_log_, 1500, 0, 20.0), 0) << process_->stderr_text();
  }
  void TearDown() override {
    if (process_) {
      const auto code = process_->terminate(10.0);
      EXPECT_TRUE(code.has_value() && *code == 0) << process_->stderr_text();
    }
    if (!pwm_log_.empty()) std::remove(pwm_log_.c_str());
  }
  // Sends `yaw` at 20 Hz for `ms`; returns the Unix time of the last write.
  double stream(float yaw, int ms) {
    double last = 0.0;
    for (int t = 0; t < ms; t += 50) {
      ground_.write(frame_message(make_setpoint(yaw)));
      last = test::unix_now_s();
      sleep_ms(50);
    }
    return last;
  }

  test::GroundPeer ground_;
  std::string pwm_log_;
  std::unique_ptr<kit::ChildProcess> process_;
};

TEST_F(FirmwareHost, SetpointsGivePulseRowsAndSilenceNeutralAfterTheTripAge) {
  start();
  const PwmConfig pwm;
  const long p1 = yaw_to_pulse_us(pwm, 0.5f);   // 1745
  const long p2 = yaw_to_pulse_us(pwm, -0.5f);  // 1255
  stream(0.5f, 500);
  const long i1 = wait_for_pulse(pwm_log_, p1, 0, 10.0);
  ASSERT_GE(i1, 0);
  const double last_write = stream(-0.5f, 500);
  const long i2 = wait_for_pulse(pwm_log_, p2, static_cast<std::size_t>(i1), 10.0);
  ASSERT_GE(i2, 0);
  // Silence: neutral after the failsafe's trip age (266 ms: on the F28335 the pin is then
  // neutral by the 300 ms timeout, firmware/app/task_set.hpp).
  const long i3 = wait_for_pulse(pwm_log_, 1500, static_cast<std::size_t>(i2), 10.0);
  ASSERT_GE(i3, 0);
  const auto rows = test::read_pwm_log(pwm_log_);
  const double delay_ms = (rows[static_cast<std::size_t>(i3)].t_s - last_write) * 1000.0;
  std::printf("failsafe: neutral %.1f ms after the last set-point was written (timeout 300 ms)\n",
              delay_ms);
  EXPECT_GE(delay_ms, 265.0);
  EXPECT_LT(delay_ms, 300.0 + 1500.0);  // generous slack for a busy machine
  // exactly the expected rows: neutral, p1, p2, neutral
  std::vector<long> pulses;
  for (const auto& r : rows) pulses.push_back(r.pulse_us);
  EXPECT_EQ(pulses, (std::vector<long>{1500, p1, p2, 1500}));
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_GE(rows[i].t_s, rows[i - 1].t_s);
}

TEST_F(FirmwareHost, HeartbeatsAreEchoedAndTelemetryCountsCorruption) {
  start();
  std::mt19937 rng(77);
  const PwmConfig pwm;
  const float yaws[] = {0.2f, -0.4f};
  std::set<long> allowed = {1500};
  for (float y : yaws) allowed.insert(yaw_to_pulse_us(pwm, y));
  int corrupted = 0;
  for (int i = 0; i < 60; ++i) {
    std::vector<uint8_t> f = frame_message(make_setpoint(yaws[(i / 10) % 2]));
    if (i % 2 == 1) {
      f[1 + rng() % (f.size() - 1)] ^= static_cast<uint8_t>(1u << (rng() % 8));
      ++corrupted;
    }
    ground_.write(f);
    if (i % 10 == 0) ground_.write(frame_message(test::make_heartbeat(1000u + i)));
    sleep_ms(30);
  }
  // the next good frame is accepted
  ground_.write(frame_message(make_setpoint(-0.4f)));
  ASSERT_GE(wait_for_pulse(pwm_log_, yaw_to_pulse_us(pwm, -0.4f), 1, 5.0), 0);
  sleep_ms(400);
  std::vector<link::Message> got = ground_.read_messages();
  std::set<uint32_t> echoes;
  link::FirmwareTelemetry last{};
  int telemetry = 0;
  for (const auto& m : got) {
    if (m.type == link::MessageType::kHeartbeat) echoes.insert(m.heartbeat.echo_ms);
    if (m.type == link::MessageType::kFirmwareTelemetry) {
      last = m.firmware_telemetry;
      ++telemetry;
    }
  }
  EXPECT_EQ(echoes, (std::set<uint32_t>{1000, 1010, 1020, 1030, 1040, 1050}));
  EXPECT_GE(telemetry, 5);  // 5 Hz over ~2.2 s
  EXPECT_EQ(ground_.frame_rejects(), 0u);
  EXPECT_EQ(ground_.undecodable, 0);
  EXPECT_GE(last.frames_bad, static_cast<uint32_t>(corrupted) / 2);
  EXPECT_GE(last.frames_good, 31u + 6u);
  EXPECT_EQ(last.mode, link::FirmwareMode::kCompanion);
  for (const auto& r : test::read_pwm_log(pwm_log_))
    EXPECT_EQ(allowed.count(r.pulse_us), 1u) << r.pulse_us;
  std::printf(
      "corruption: %d of 60 frames flipped; telemetry says good %u bad %u, %d telemetry "
      "messages\n",
      corrupted, last.frames_good, last.frames_bad, telemetry);
}

// Runs the host with argv and returns (exit code, stderr).
std::pair<int, std::string> run_host(std::vector<std::string> args) {
  args.insert(args.begin(), PASILLO_FIRMWARE_HOST);
  kit::ChildProcess p(args);
  const auto status = p.wait_exit(10.0);
  if (!status.has_value() || !WIFEXITED(*status)) return {-1, p.stderr_text()};
  return {WEXITSTATUS(*status), p.stderr_text()};
}

TEST(FirmwareHostOptions, BadOptionsAndDevicesExit2WithOneLine) {
  const std::string log = temp_path("pwm.csv");
  const std::string bad_yaml = temp_path("bad.yaml");
  { std::ofstream(bad_yaml) << "failsafe:\n  timeout_ms: 300\n  timeuot_ms: 5\n"; }
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--link", "/dev/pasillo-no-such-device", "--pwm-log", log}, "/dev/pasillo-no-such-device"},
      {{"--pwm-log", log}, "--link"},
      {{"--link", "/dev/null"}, "--pwm-log"},
      {{"--link", "/dev/null", "--pwm-log", log, "--mode", "hover"}, "--mode"},
      {{"--link", "/dev/null", "--pwm-log", log, "--baud", "12345"}, "--baud"},
      {{"--link", "/dev/null", "--pwm-log", log, "--frobnicate"}, "--frobnicate"},
      {{"--link", "/dev/null", "--pwm-log", log, "--mode", "standalone"}, "--laser"},
      {{"--link", "/dev/null", "--pwm-log", log, "--config", bad_yaml}, "failsafe.timeuot_ms"},
      {{"--link", "/dev/null", "--pwm-log", log, "--config", "/nonexistent.yaml"},
       "/nonexistent.yaml"},
      {{"--link", "/dev/null", "--pwm-log", log, "--link-key", "/nonexistent/link.key"},
       "option --link-key: /nonexistent/link.key: cannot read the link key"},
  };
  for (const auto& c : cases) {
    const auto r = run_host(c.first);
    EXPECT_EQ(r.first, 2) << c.second << ": " << r.second;
    EXPECT_NE(r.second.find(c.second), std::string::npos) << r.second;
    EXPECT_EQ(std::count(r.second.begin(), r.second.end(), '\n'), 1) << r.second;
  }
  std::remove(bad_yaml.c_str());
  std::remove(log.c_str());
}

TEST_F(FirmwareHost, StandaloneAgainstTheUrgEmulatorGivesNdPulsesAndNavSummaries) {
  const std::string urg = temp_path("urg");
  kit::ChildProcess emulator({PASILLO_URG_EMULATOR, "--log", kLog, "--pty-link", urg});
  ASSERT_TRUE(kit::wait_until([&] { return ::access(urg.c_str(), F_OK) == 0; }, 10.0))
      << emulator.stderr_text();
  start({"--mode", "standalone", "--laser", urg});
  ground_.write(frame_message(test::make_laser_command(link::LaserAction::kInit)));
  ground_.write(frame_message(test::make_laser_command(link::LaserAction::kStart)));
  std::vector<link::NavSummary> summaries;
  link::FirmwareTelemetry telemetry{};
  const auto t0 = std::chrono::steady_clock::now();
  kit::wait_until(
      [&] {
        for (const auto& m : ground_.read_messages()) {
          if (m.type == link::MessageType::kNavSummary) summaries.push_back(m.nav_summary);
          if (m.type == link::MessageType::kFirmwareTelemetry) telemetry = m.firmware_telemetry;
        }
        return summaries.size() >= 20;
      },
      30.0);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_GE(summaries.size(), 20u) << process_->stderr_text();
  EXPECT_EQ(telemetry.mode, link::FirmwareMode::kStandalone);
  EXPECT_EQ(telemetry.laser_state, link::LaserStateCode::kSending);
  const PwmConfig pwm;
  std::set<long> expected;
  uint32_t max_compute_us = 0;
  for (const auto& s : summaries) {
    expected.insert(yaw_to_pulse_us(pwm, s.yaw_rad));
    EXPECT_LE(s.situation, 5u);
    EXPECT_GE(s.confidence, 0.0f);
    EXPECT_LE(s.confidence, 1.0f);
    if (s.compute_us > max_compute_us) max_compute_us = s.compute_us;
  }
  // the PWM rows are the pulses of the NavSummary yaws (and the boot neutral)
  sleep_ms(200);
  for (const auto& m : ground_.read_messages()) {
    if (m.type == link::MessageType::kNavSummary)
      expected.insert(yaw_to_pulse_us(pwm, m.nav_summary.yaw_rad));
  }
  const auto rows = test::read_pwm_log(pwm_log_);
  int non_neutral = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(expected.count(rows[i].pulse_us), 1u) << rows[i].pulse_us;
    if (rows[i].pulse_us != 1500) ++non_neutral;
  }
  EXPECT_GT(non_neutral, 0);
  std::printf(
      "standalone: %zu NavSummary in %.2f s, %zu PWM rows, ND compute up to %u us on this host\n",
      summaries.size(), elapsed_s, rows.size(), max_compute_us);
  EXPECT_TRUE(emulator.terminate(10.0).has_value());
}

}  // namespace
}  // namespace firmware
}  // namespace pasillo
