// End to end (issue 4, section 5): DDS -> pasillo-gateway -> a serial line ->
// pasillo-firmware-host -> its yaw PWM log, as real processes. The line is two
// ptys joined by this test (LineTap), which can also spoil bytes on the wire.
// (1) a yaw command gives the expected pulse; (2) the gateway killed or
// stopped: the firmware goes neutral (measured), restarted: control resumes;
// (3) corrupted bytes: counted by the firmware, the next good frame accepted,
// never a wrong pulse; (4) standalone: the firmware navigates the URG
// emulator's scans (ND), and its NavSummary reaches rt/nav_telemetry;
// (5) issue 7: the link signed at both ends, over lossy radios with a rogue
// third radio injecting, and a gateway restart that keeps control.
// With PASILLO_FIRMWARE_PROGRAM set (CTest's qemu.* tests: scripts/firmware_qemu.sh,
// the Cortex-M4 image in qemu) the same tests run against the emulated board;
// (6) then also measures the failsafe in emulated time over repeated gateway kills.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/conversions.hpp"
#include "components/common/serial/serial_port.hpp"
#include "core/link/messages.hpp"
#include "core/link/xbee_api.hpp"
#include "core/link/xbee_frame.hpp"
#include "firmware/app/yaw_pwm.hpp"
#include "pasillo/msg/FirmwareTelemetryPubSubTypes.h"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "tests/gateway/gateway_topics_fixture.hpp"
#include "tests/gateway/line_tap.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

namespace link = core::link;
using WallClock = std::chrono::system_clock;

const std::string kLog = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";

double now_s() {
  return std::chrono::duration<double>(WallClock::now().time_since_epoch()).count();
}

// One row of the firmware's PWM log.
struct PwmRow {
  double t_s;
  long pulse_us;
};

std::vector<PwmRow> read_pwm_log(const std::string& path) {
  std::vector<PwmRow> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || !std::isdigit(static_cast<unsigned char>(line[0]))) continue;
    const size_t comma = line.find(',');
    if (comma == std::string::npos) continue;
    rows.push_back({std::stod(line.substr(0, comma)), std::stol(line.substr(comma + 1))});
  }
  return rows;
}

long expected_pulse(float yaw) {
  return static_cast<long>(firmware::yaw_to_pulse_us(firmware::PwmConfig{}, yaw));
}

class EndToEnd : public test::GatewayTopicsTest {
 protected:
  EndToEnd() : GatewayTopicsTest("e2e-test", "nav-e2e") {}

  void SetUp() override {
    GatewayTopicsTest::SetUp();
    const std::string base = temp_base("e2e");
    a_link_ = base + "-gw";
    b_link_ = base + "-fw";
    laser_link_ = base + "-urg";
    pwm_log_ = base + "-pwm.csv";
    tap_ = std::make_unique<test::LineTap>(a_link_, b_link_);
    ASSERT_TRUE(tap_->ok()) << tap_->error();
  }
  void TearDown() override {
    stop_publishing();
    for (auto* p : {&gateway_, &firmware_, &urg_}) {
      if (*p && (*p)->running()) {
        EXPECT_EQ((*p)->terminate(), 0) << (*p)->stderr_text();
      }
    }
    tap_.reset();
    domain_.reset();
    std::remove(pwm_log_.c_str());
    EXPECT_TRUE(shm_.new_files().empty()) << "Fast DDS files left in /dev/shm";
  }

  // pasillo-firmware-host, or the program of the same options in PASILLO_FIRMWARE_PROGRAM.
  static std::string firmware_program() {
    const char* program = std::getenv("PASILLO_FIRMWARE_PROGRAM");
    return program != nullptr && *program != '\0' ? program : PASILLO_FIRMWARE_HOST;
  }
  void start_firmware(const std::string& mode, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> argv = {firmware_program(), "--link", b_link_, "--mode", mode,
                                     "--pwm-log",        pwm_log_};
    argv.insert(argv.end(), extra.begin(), extra.end());
    if (mode == "standalone") {
      argv.push_back("--laser");
      argv.push_back(laser_link_);
    }
    firmware_ = std::make_unique<kit::ChildProcess>(argv);
    ASSERT_TRUE(kit::wait_until([&] { return ::access(pwm_log_.c_str(), F_OK) == 0; }, 10.0))
        << firmware_->stderr_text();
  }
  void start_uart_gateway() { start_gateway({"--port", a_link_, "--transport", "uart"}); }
  // The first PWM row at or after t_s with this pulse; t < 0 when none within timeout_s.
  double wait_pulse(long pulse, double after_s, double timeout_s) {
    double at = -1.0;
    kit::wait_until(
        [&] {
          for (const PwmRow& r : read_pwm_log(pwm_log_)) {
            if (r.t_s >= after_s && r.pulse_us == pulse) {
              at = r.t_s;
              return true;
            }
          }
          return false;
        },
        timeout_s);
    return at;
  }
  std::string logs() const {
    std::string s;
    if (gateway_) s += "--- gateway\n" + gateway_->stderr_text();
    if (firmware_) s += "--- firmware\n" + firmware_->stderr_text() + firmware_->stdout_text();
    return s;
  }

  std::string a_link_, b_link_, laser_link_, pwm_log_;
  std::unique_ptr<test::LineTap> tap_;
  std::unique_ptr<kit::ChildProcess> firmware_;
  std::unique_ptr<kit::ChildProcess> urg_;
};

TEST_F(EndToEnd, YawCommandGivesTheExpectedPulse) {
  start_firmware("companion");
  start_uart_gateway();
  for (float yaw : {0.3f, -0.2f}) {
    const long want = expected_pulse(yaw);
    ASSERT_NE(want, 1500) << "pick a yaw outside the dead band";
    const double t0 = now_s();
    publish_every(yaw, 50);
    const double at = wait_pulse(want, t0, 15.0);
    ASSERT_GT(at, 0.0) << "no " << want << " us pulse for yaw " << yaw << "\n" << logs();
    std::printf("[ figures  ] yaw %.2f rad -> %ld us pulse, %.1f ms after the first command\n", yaw,
                want, (at - t0) * 1e3);
  }
  ASSERT_TRUE(kit::wait_until(
      [&] {
        auto t = telemetry_->last();
        return t && t->pulse_us() == expected_pulse(-0.2f) && !t->failsafe();
      },
      10.0))
      << logs();
  ASSERT_TRUE(kit::wait_until(
      [&] {
        auto s = status_->last();
        return s && s->rtt_samples() > 3;
      },
      10.0));
  std::printf("[ figures  ] round trip gateway <-> firmware-host: mean %.1f ms\n",
              status_->last()->rtt_mean_ms());
}

TEST_F(EndToEnd, GatewayLossGoesNeutralAndRestartResumes) {
  start_firmware("companion");
  start_uart_gateway();
  const float yaw = 0.4f;
  const long want = expected_pulse(yaw);
  publish_every(yaw, 50);
  ASSERT_GT(wait_pulse(want, 0.0, 15.0), 0.0) << logs();

  // kill -9: only the firmware's own watchdog can save the day.
  const double killed = now_s();
  gateway_->signal(SIGKILL);
  ASSERT_TRUE(gateway_->wait_exit(10.0).has_value());
  const double neutral_kill = wait_pulse(1500, killed, 5.0);
  ASSERT_GT(neutral_kill, 0.0) << logs();
  std::printf("[ figures  ] gateway kill -9 -> neutral pulse after %.1f ms (failsafe 300 ms)\n",
              (neutral_kill - killed) * 1e3);
  EXPECT_LT(neutral_kill - killed, 0.3 + 0.5);

  // Restarted: control resumes.
  double t = now_s();
  start_uart_gateway();
  const double resumed = wait_pulse(want, t, 20.0);
  ASSERT_GT(resumed, 0.0) << logs();
  std::printf("[ figures  ] gateway restarted -> control resumed after %.1f ms\n",
              (resumed - t) * 1e3);

  // SIGTERM: the gateway's last neutral set-point (or the watchdog) goes neutral.
  t = now_s();
  EXPECT_EQ(gateway_->terminate(), 0) << gateway_->stderr_text();
  const double neutral_term = wait_pulse(1500, t, 5.0);
  ASSERT_GT(neutral_term, 0.0) << logs();
  std::printf("[ figures  ] gateway SIGTERM -> neutral pulse after %.1f ms\n",
              (neutral_term - t) * 1e3);
  EXPECT_LT(neutral_term - t, 0.3 + 0.5);
}

TEST_F(EndToEnd, CorruptedBytesAreCountedAndNeverGiveAWrongPulse) {
  start_firmware("companion");
  start_uart_gateway();
  const float yaw = 0.3f;
  const long want = expected_pulse(yaw);
  publish_every(yaw, 50);
  ASSERT_GT(wait_pulse(want, 0.0, 15.0), 0.0) << logs();
  ASSERT_TRUE(telemetry_->wait_for(1, 10.0));
  const uint32_t bad_before = telemetry_->last()->frames_bad();
  const double t0 = now_s();

  // Bit errors on the wire, garbage, and a well-framed set-point whose CRC-16 is wrong
  // (its XBee checksum is right): a yaw that must never reach the PWM.
  tap_->corrupt_to_b(30, 4);
  tap_->inject_to_b({0x00, 0x7E, 0x00, 0x03, 0x11, 0x22, 0xFF, 0x13, 0x7D});
  link::Message evil{};
  evil.type = link::MessageType::kYawSetpoint;
  evil.sequence = 999;
  evil.yaw_setpoint.yaw_rad = -0.9f;
  evil.yaw_setpoint.situation = 2;
  evil.yaw_setpoint.method = 2;
  uint8_t rf[link::kMaxRfPayload];
  size_t rf_n = 0;
  ASSERT_EQ(link::encode_message(evil, rf, sizeof(rf), &rf_n), core::Status::kOk);
  rf[rf_n - 2] ^= 0x10u;
  link::TransmitRequest tx{0, link::kBroadcast64, link::kUnknown16, 0, 0, rf, rf_n};
  uint8_t data[link::kMaxFrameData];
  size_t n = 0;
  ASSERT_EQ(link::encode_transmit_request(tx, data, sizeof(data), &n), core::Status::kOk);
  uint8_t framed[link::kMaxEncodedFrame];
  size_t framed_n = 0;
  ASSERT_EQ(link::encode_frame(data, n, link::ApiMode::kEscaped, framed, sizeof(framed), &framed_n),
            core::Status::kOk);
  for (int i = 0; i < 3; ++i) {
    tap_->inject_to_b(std::vector<uint8_t>(framed, framed + framed_n));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(kit::wait_until(
      [&] {
        auto t = telemetry_->last();
        return t && t->frames_bad() >= bad_before + 3;
      },
      10.0))
      << logs();
  // The next good frames are accepted: the pulse is (back) at the command's.
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const auto t = *telemetry_->last();
  EXPECT_EQ(t.pulse_us(), want);
  std::set<long> pulses;
  for (const PwmRow& r : read_pwm_log(pwm_log_)) {
    if (r.t_s >= t0) pulses.insert(r.pulse_us);
  }
  for (long p : pulses) EXPECT_TRUE(p == want || p == 1500) << "wrong pulse " << p;
  EXPECT_EQ(pulses.count(expected_pulse(-0.9f)), 0u);
  std::printf(
      "[ figures  ] corruption: %llu bytes spoiled, firmware frames_bad %u -> %u, pulse %u "
      "us (want %ld)\n",
      static_cast<unsigned long long>(tap_->corrupted()), bad_before, t.frames_bad(), t.pulse_us(),
      want);
}

TEST_F(EndToEnd, OverThePairOfXbeeRadiosWithLoss) {
  tap_.reset();  // the radios replace the wire
  kit::ChildProcess radios({PASILLO_XBEE_EMULATOR, "--a-link", a_link_, "--b-link", b_link_,
                            "--loss", "0.2", "--seed", "11"});
  ASSERT_TRUE(kit::wait_until(
      [&] { return ::access(a_link_.c_str(), F_OK) == 0 && ::access(b_link_.c_str(), F_OK) == 0; },
      10.0));
  start_firmware("companion");
  start_gateway({"--port", a_link_, "--transport", "xbee"});
  const float yaw = -0.35f;
  const double t0 = now_s();
  publish_every(yaw, 50);
  const double at = wait_pulse(expected_pulse(yaw), t0, 15.0);
  ASSERT_GT(at, 0.0) << logs();
  ASSERT_TRUE(telemetry_->wait_for(3, 10.0)) << logs();
  ASSERT_TRUE(kit::wait_until(
      [&] {
        auto s = status_->last();
        return s && s->retries() >= 2 && s->rtt_samples() >= 2;
      },
      15.0))
      << logs();
  // Under 20 % loss the pulse holds: no failsafe trip while commands flow.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const auto s = *status_->last();
  std::set<long> pulses;
  for (const PwmRow& r : read_pwm_log(pwm_log_)) {
    if (r.t_s > at) pulses.insert(r.pulse_us);
  }
  std::printf(
      "[ figures  ] xbee pair, 20 %% loss: pulse %ld us after %.1f ms; retries %u, "
      "given up %u, rtt mean %.1f ms; pulses since: %zu distinct\n",
      expected_pulse(yaw), (at - t0) * 1e3, s.retries(), s.tx_failures(), s.rtt_mean_ms(),
      pulses.size());
  for (long p : pulses) EXPECT_EQ(p, expected_pulse(yaw)) << "the pulse left the command";
  stop_publishing();
  EXPECT_EQ(gateway_->terminate(), 0);
  EXPECT_EQ(firmware_->terminate(), 0) << firmware_->stderr_text();
  EXPECT_EQ(radios.terminate(), 0);
}

TEST_F(EndToEnd, StandaloneNavigatesTheLaserAndPublishesNavSummaries) {
  std::vector<std::string> urg = {PASILLO_URG_EMULATOR, "--log",  kLog,    "--pty-link",
                                  laser_link_,          "--baud", "115200"};
  // qemu's CMSDK UART model takes one byte per pass of qemu's main loop: a few KB/s on a
  // loaded host, not the 14.6 KB/s of 10 scans a second (docs/FIRMWARE.md, "In qemu").
  if (const char* period = std::getenv("PASILLO_URG_SCAN_PERIOD_MS")) {
    urg.insert(urg.end(), {"--scan-period-ms", period});
  } else if (std::getenv("PASILLO_FIRMWARE_PROGRAM") != nullptr) {
    urg.insert(urg.end(), {"--scan-period-ms", "400"});
  }
  urg_ = std::make_unique<kit::ChildProcess>(urg);
  ASSERT_TRUE(kit::wait_until([&] { return ::access(laser_link_.c_str(), F_OK) == 0; }, 10.0));
  start_firmware("standalone");
  start_uart_gateway();
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(laser_writer_, 1, 20.0));
  for (uint8_t code :
       {pasillo::msg::LaserCommand_Constants::INIT, pasillo::msg::LaserCommand_Constants::START}) {
    pasillo::msg::LaserCommand c;
    c.stamp(dds::now_time());
    c.command(code);
    laser_writer_->write(c);
  }
  ASSERT_TRUE(nav_->wait_for(10, 30.0)) << logs();
  const auto summaries = nav_->samples();
  std::set<long> nav_pulses;
  for (const auto& m : summaries) {
    EXPECT_EQ(m.source(), "firmware");
    EXPECT_TRUE(std::isfinite(m.yaw_rad()));
    nav_pulses.insert(expected_pulse(m.yaw_rad()));
  }
  // The PWM follows the on-chip ND: its pulses are those of the summaries' yaws.
  std::set<long> log_pulses;
  for (const PwmRow& r : read_pwm_log(pwm_log_)) log_pulses.insert(r.pulse_us);
  size_t matched = 0;
  for (long p : nav_pulses) matched += log_pulses.count(p);
  std::printf(
      "[ figures  ] standalone: %zu NavSummary on rt/nav_telemetry, compute %u us, %zu "
      "distinct pulses, %zu of them in the PWM log\n",
      summaries.size(), summaries.back().compute_us(), nav_pulses.size(), matched);
  EXPECT_GE(matched, 1u) << logs();
  ASSERT_TRUE(telemetry_->wait_for(1, 10.0));
  EXPECT_EQ(telemetry_->last()->mode(), 1u);
  EXPECT_EQ(telemetry_->last()->laser_state(), 2u);
}

// One "pwm" line of the emulated board's debug UART (firmware/port/mps2_an386/debug_report.hpp).
struct DebugPulse {
  long pulse_us;
  int failsafe;
  long age_ms;  // set-point age on the board's clock (emulated time) [ms]
  long trips;
};

long debug_field(const std::string& line, const std::string& key) {
  const size_t at = line.find(" " + key + "=");
  return at == std::string::npos ? -1 : std::stol(line.substr(at + key.size() + 2));
}

std::vector<DebugPulse> read_debug_pulses(const std::string& path) {
  std::vector<DebugPulse> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("pwm ", 0) != 0) continue;
    out.push_back({debug_field(line, "pulse_us"), static_cast<int>(debug_field(line, "failsafe")),
                   debug_field(line, "age_ms"), debug_field(line, "trips")});
  }
  return out;
}

// (6) The emulated board only: the gateway killed (kill -9) N times (PASILLO_FAILSAFE_RUNS,
// default 10) and restarted; each time the set-point age at which the board went neutral, on
// its own clock (qemu's virtual time), and the wall-clock kill -> neutral delay.
TEST_F(EndToEnd, FailsafeDelayInEmulatedTimeOverRepeatedKills) {
  if (std::getenv("PASILLO_FIRMWARE_PROGRAM") == nullptr) {
    GTEST_SKIP() << "needs the emulated board's debug UART (PASILLO_FIRMWARE_PROGRAM)";
  }
  const char* runs_env = std::getenv("PASILLO_FAILSAFE_RUNS");
  const int runs = runs_env != nullptr ? std::atoi(runs_env) : 10;
  const std::string debug_log = pwm_log_ + "-debug.log";
  start_firmware("companion", {"--debug-log", debug_log});
  const long want = expected_pulse(0.4f);
  publish_every(0.4f, 50);
  std::vector<double> wall_ms;
  for (int run = 0; run < runs; ++run) {
    const double started = now_s();
    start_uart_gateway();
    ASSERT_GT(wait_pulse(want, started, 20.0), 0.0) << "run " << run << "\n" << logs();
    const double killed = now_s();
    gateway_->signal(SIGKILL);
    ASSERT_TRUE(gateway_->wait_exit(10.0).has_value());
    const double neutral = wait_pulse(1500, killed, 5.0);
    ASSERT_GT(neutral, 0.0) << "run " << run << "\n" << logs();
    wall_ms.push_back((neutral - killed) * 1e3);
  }
  std::vector<long> ages;
  ASSERT_TRUE(kit::wait_until(
      [&] {
        ages.clear();
        for (const DebugPulse& p : read_debug_pulses(debug_log)) {
          if (p.failsafe == 1 && p.pulse_us == 1500 && p.trips > 0) ages.push_back(p.age_ms);
        }
        return ages.size() >= static_cast<size_t>(runs);
      },
      5.0))
      << ages.size() << " failsafe entries in " << debug_log;
  for (long age : ages) EXPECT_LT(age, 300) << "the neutral pulse must be out by 300 ms";
  std::sort(ages.begin(), ages.end());
  std::sort(wall_ms.begin(), wall_ms.end());
  std::string all;
  for (long age : ages) all += " " + std::to_string(age);
  std::printf(
      "[ figures  ] emulated board, %d gateway kills: set-point age at the neutral pulse (board "
      "clock) min %ld median %ld max %ld ms (all:%s); wall clock kill -> neutral min %.1f "
      "median %.1f max %.1f ms\n",
      runs, ages.front(), ages[ages.size() / 2], ages.back(), all.c_str(), wall_ms.front(),
      wall_ms[wall_ms.size() / 2], wall_ms.back());
  std::remove(debug_log.c_str());
}

}  // namespace
}  // namespace pasillo

namespace pasillo {
namespace {

// Issue 7: the genuine gateway signs, the firmware verifies (and the other way round),
// over the pair of radios with loss (XBee retries are re-signed) and with a rogue third
// radio injecting; then the gateway restarts with its signing state file and keeps control.
std::string write_key_file(const std::string& path) {
  std::random_device entropy;
  std::ofstream out(path);
  char hex[3];
  for (int i = 0; i < 32; ++i) {
    std::snprintf(hex, sizeof(hex), "%02x", static_cast<unsigned>(entropy() & 0xFFu));
    out << hex;
  }
  out << "\n";
  out.close();
  ::chmod(path.c_str(), 0600);
  return path;
}

// The rogue radio's host: whole API frames out; sniffed RF payloads in.
class Rogue {
 public:
  explicit Rogue(const std::string& path) { ok_ = port_.open(path, 115200, &error_); }
  bool ok() const { return ok_; }
  const std::string& error() const { return error_; }
  void send(const std::vector<uint8_t>& rf, uint64_t destination) {
    link::TransmitRequest r{0, destination, link::kUnknown16, 0, 0, rf.data(), rf.size()};
    uint8_t data[link::kMaxFrameData];
    size_t n = 0;
    uint8_t out[link::kMaxEncodedFrame];
    size_t out_n = 0;
    if (link::encode_transmit_request(r, data, sizeof(data), &n) != core::Status::kOk ||
        link::encode_frame(data, n, link::ApiMode::kEscaped, out, sizeof(out), &out_n) !=
            core::Status::kOk ||
        !port_.write(out, out_n, 2000, &error_)) {
      ADD_FAILURE() << "rogue send: " << error_;
    }
  }
  std::vector<std::vector<uint8_t>> sniff() {
    std::vector<std::vector<uint8_t>> out;
    uint8_t buf[1024];
    for (;;) {
      const long n = port_.read(buf, sizeof(buf), 0, &error_);
      if (n <= 0) break;
      for (long i = 0; i < n; ++i) {
        const uint8_t* rf = nullptr;
        size_t rf_n = 0;
        if (parser_.feed(buf[i], 0) &&
            link::rf_payload(parser_.data(), parser_.size(), &rf, &rf_n) == core::Status::kOk) {
          out.emplace_back(rf, rf + rf_n);
        }
      }
    }
    return out;
  }

 private:
  serial::SerialPort port_;
  link::FrameParser parser_{link::ApiMode::kEscaped};
  bool ok_ = false;
  std::string error_;
};

TEST_F(EndToEnd, SignedLinkWithARogueRadioAndAGatewayRestart) {
  tap_.reset();
  const std::string key = write_key_file(a_link_ + "-link.key");
  const std::string state = a_link_ + "-signing.state";
  const std::string rogue_link = a_link_ + "-rogue";
  kit::ChildProcess radios({PASILLO_XBEE_EMULATOR, "--a-link", a_link_, "--b-link", b_link_,
                            "--rogue-link", rogue_link, "--loss", "0.1", "--seed", "7"});
  ASSERT_TRUE(kit::wait_until([&] { return ::access(rogue_link.c_str(), F_OK) == 0; }, 10.0));
  firmware_ = std::make_unique<kit::ChildProcess>(std::vector<std::string>{
      PASILLO_FIRMWARE_HOST, "--link", b_link_, "--pwm-log", pwm_log_, "--link-key", key});
  ASSERT_TRUE(kit::wait_until([&] { return ::access(pwm_log_.c_str(), F_OK) == 0; }, 10.0))
      << firmware_->stderr_text();
  const std::vector<std::string> gateway_args = {"--port",     a_link_, "--transport",     "xbee",
                                                 "--link-key", key,     "--signing-state", state};
  start_gateway(gateway_args);
  const float yaw = -0.35f;
  double t0 = now_s();
  publish_every(yaw, 50);
  const double at = wait_pulse(expected_pulse(yaw), t0, 15.0);
  ASSERT_GT(at, 0.0) << logs();
  // The firmware's signed telemetry and heartbeat echoes get through the gateway's checks.
  ASSERT_TRUE(telemetry_->wait_for(3, 10.0)) << logs();
  ASSERT_TRUE(kit::wait_until(
      [&] {
        auto s = status_->last();
        return s && s->retries() >= 1 && s->rtt_samples() >= 2;
      },
      15.0))
      << logs();

  // The rogue: sniffs, then injects forged set-points to the firmware and forged or
  // replayed frames to both ends.
  Rogue rogue(rogue_link);
  ASSERT_TRUE(rogue.ok()) << rogue.error();
  std::vector<std::vector<uint8_t>> sniffed;
  kit::wait_until(
      [&] {
        for (auto& rf : rogue.sniff()) sniffed.push_back(rf);
        return sniffed.size() >= 10;
      },
      10.0);
  ASSERT_GE(sniffed.size(), 10u);
  constexpr uint64_t kGatewayRadio = 0x0013A20040000001ull;
  constexpr uint64_t kFirmwareRadio = 0x0013A20040000002ull;
  link::Message forged{};
  forged.type = link::MessageType::kYawSetpoint;
  forged.yaw_setpoint.yaw_rad = 0.9f;
  forged.yaw_setpoint.yaw_rate_limit_rad_s = 3.0f;
  forged.yaw_setpoint.method = 2;
  uint8_t forged_rf[link::kMaxRfPayload];
  size_t forged_n = 0;
  ASSERT_EQ(link::encode_message(forged, forged_rf, sizeof(forged_rf), &forged_n),
            core::Status::kOk);
  const std::vector<uint8_t> unsigned_setpoint(forged_rf, forged_rf + forged_n);
  int to_gateway = 0;
  for (int k = 0; k < 300; ++k) {
    rogue.send(unsigned_setpoint, kFirmwareRadio);
    rogue.send(sniffed[static_cast<size_t>(k) % sniffed.size()], kFirmwareRadio);
    rogue.send(sniffed[static_cast<size_t>(k) % sniffed.size()], kGatewayRadio);
    ++to_gateway;
    if (k % 20 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(kit::wait_until(
      [&] {
        auto s = status_->last();
        auto t = telemetry_->last();
        return s && t && s->messages_bad() >= static_cast<uint32_t>(to_gateway) / 2 &&
               t->frames_bad() >= 300u;
      },
      15.0))
      << logs();
  const auto s = *status_->last();
  const uint32_t decode_rejects = s.messages_rejected_too_short() + s.messages_rejected_version() +
                                  s.messages_rejected_crc() + s.messages_rejected_type() +
                                  s.messages_rejected_length() + s.messages_rejected_value();
  const uint32_t signing_rejects = s.messages_rejected_unsigned() +
                                   s.messages_rejected_unknown_link() +
                                   s.messages_rejected_bad_tag() + s.messages_rejected_replay();
  std::printf(
      "[ figures  ] signed link, 10 %% loss, rogue: gateway messages_bad %u (signing rejections "
      "%u: replay %u, bad tag %u, unknown link %u, unsigned %u), firmware frames_bad %u, "
      "retries %u, rtt mean %.1f ms\n",
      s.messages_bad(), signing_rejects, s.messages_rejected_replay(),
      s.messages_rejected_bad_tag(), s.messages_rejected_unknown_link(),
      s.messages_rejected_unsigned(), telemetry_->last()->frames_bad(), s.retries(),
      s.rtt_mean_ms());
  EXPECT_EQ(s.messages_bad(), decode_rejects + signing_rejects) << "every rejection by reason";
  EXPECT_GT(s.messages_rejected_replay(), 0u) << "the replayed telemetry is counted as replay";

  // Gateway restart (graceful): it resumes after its reserved timestamp; control resumes.
  EXPECT_EQ(gateway_->terminate(), 0) << gateway_->stderr_text();
  EXPECT_NE(gateway_->stderr_text().find("signing on link_id=0 peer_link_id=1"), std::string::npos)
      << gateway_->stderr_text();
  start_gateway(gateway_args);
  const float yaw2 = 0.25f;
  t0 = now_s();
  publish_every(yaw2, 50);
  ASSERT_GT(wait_pulse(expected_pulse(yaw2), t0, 15.0), 0.0) << logs();
  stop_publishing();

  for (const PwmRow& r : read_pwm_log(pwm_log_)) {
    EXPECT_NE(r.pulse_us, expected_pulse(0.9f)) << "a forged set-point moved the pulse";
  }
  EXPECT_EQ(gateway_->terminate(), 0);
  EXPECT_EQ(firmware_->terminate(), 0) << firmware_->stderr_text();
  EXPECT_NE(firmware_->stderr_text().find("unsigned="), std::string::npos);
  EXPECT_EQ(radios.terminate(), 0);
  std::remove(key.c_str());
  std::remove(state.c_str());
}

}  // namespace
}  // namespace pasillo
