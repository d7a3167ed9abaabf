// The vehicle end of the security tests, as real processes: pasillo-firmware-host
// on one pty, pasillo-gateway on the secure profile (identity "gateway") on the
// other, joined by a LineTap (tests/gateway/line_tap.hpp); the firmware's yaw PWM
// log tells what the gateway made it do. Optionally the URG-04LX emulator and
// pasillo-laser (identity "laser"), so that rt/scan flows too.
#ifndef PASILLO_TESTS_SECURITY_GATEWAY_RIG_HPP
#define PASILLO_TESTS_SECURITY_GATEWAY_RIG_HPP

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "firmware/app/yaw_pwm.hpp"
#include "tests/gateway/line_tap.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/security/test_participant.hpp"

namespace pasillo {
namespace sectest {

/// The pulse the firmware gives for a yaw command [us].
inline long pulse_for(float yaw_rad) {
  return static_cast<long>(firmware::yaw_to_pulse_us(firmware::PwmConfig{}, yaw_rad));
}

/// Gateway + firmware on a pty pair (+ laser), on `domain_id` with the secure material.
class GatewayRig {
 public:
  GatewayRig(int domain_id, const std::string& security_dir, const std::string& name)
      : domain_id_(domain_id), security_dir_(security_dir) {
    const std::string base =
        ::testing::TempDir() + "sec-" + std::to_string(::getpid()) + "-" + name;
    gw_link_ = base + "-gw";
    fw_link_ = base + "-fw";
    urg_link_ = base + "-urg";
    pwm_log_ = base + "-pwm.csv";
    tap_ = std::make_unique<test::LineTap>(gw_link_, fw_link_);
  }
  ~GatewayRig() {
    for (auto* p : {&laser_, &urg_, &gateway_, &firmware_}) {
      if (*p && (*p)->running()) (*p)->terminate();
    }
    tap_.reset();
    std::remove(pwm_log_.c_str());
  }
  GatewayRig(const GatewayRig&) = delete;
  GatewayRig& operator=(const GatewayRig&) = delete;

  /// Starts the firmware and the gateway; false (with why()) when either fails.
  bool start(bool with_laser) {
    if (!tap_->ok()) return fail("line tap: " + tap_->error());
    firmware_ = std::make_unique<kit::ChildProcess>(std::vector<std::string>{
        PASILLO_FIRMWARE_HOST, "--link", fw_link_, "--mode", "companion", "--pwm-log", pwm_log_});
    if (!kit::wait_until([&] { return ::access(pwm_log_.c_str(), F_OK) == 0; }, 10.0)) {
      return fail("the firmware made no PWM log");
    }
    gateway_ = std::make_unique<kit::ChildProcess>(
        std::vector<std::string>{PASILLO_GATEWAY, "--port", gw_link_, "--transport", "uart"},
        secure_env(domain_id_, security_dir_));
    if (!with_laser) return true;
    urg_ = std::make_unique<kit::ChildProcess>(std::vector<std::string>{
        PASILLO_URG_EMULATOR, "--log",
        std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat", "--pty-link",
        urg_link_});
    if (!kit::wait_until([&] { return ::access(urg_link_.c_str(), F_OK) == 0; }, 10.0)) {
      return fail("the URG emulator made no pty");
    }
    laser_ = std::make_unique<kit::ChildProcess>(
        std::vector<std::string>{PASILLO_LASER, "--port", urg_link_},
        secure_env(domain_id_, security_dir_));
    return true;
  }

  /// Every pulse of the PWM log written at or after `after_s` (wall clock) [us].
  std::set<long> pulses_since(double after_s) const {
    std::set<long> pulses;
    std::ifstream in(pwm_log_);
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || !std::isdigit(static_cast<unsigned char>(line[0]))) continue;
      const size_t comma = line.find(',');
      if (comma == std::string::npos) continue;
      if (std::stod(line.substr(0, comma)) >= after_s)
        pulses.insert(std::stol(line.substr(comma + 1)));
    }
    return pulses;
  }
  /// Waits for `pulse` in the PWM log at or after `after_s` [us, s].
  bool wait_pulse(long pulse, double after_s, double timeout_s) const {
    return kit::wait_until([&] { return pulses_since(after_s).count(pulse) > 0; }, timeout_s);
  }
  /// The processes' logs, for failure messages.
  std::string logs() const {
    std::string s = why_;
    const std::pair<const char*, const std::unique_ptr<kit::ChildProcess>*> all[] = {
        {"gateway", &gateway_}, {"firmware", &firmware_}, {"laser", &laser_}, {"urg", &urg_}};
    for (const auto& p : all) {
      if (*p.second) s += std::string("\n--- ") + p.first + "\n" + (*p.second)->stderr_text();
    }
    return s;
  }
  /// True while every started process runs.
  bool all_running() {
    for (auto* p : {&laser_, &urg_, &gateway_, &firmware_}) {
      if (*p && !(*p)->running()) return false;
    }
    return true;
  }
  /// Stops the processes by SIGTERM; true when each exited with 0.
  bool stop() {
    bool clean = true;
    for (auto* p : {&laser_, &urg_, &gateway_, &firmware_}) {
      if (*p && (*p)->running()) clean = (*p)->terminate(10.0) == std::optional<int>(0) && clean;
    }
    return clean;
  }

 private:
  bool fail(const std::string& why) {
    why_ = why;
    return false;
  }

  int domain_id_;
  std::string security_dir_;
  std::string gw_link_, fw_link_, urg_link_, pwm_log_;
  std::string why_;
  std::unique_ptr<test::LineTap> tap_;
  std::unique_ptr<kit::ChildProcess> firmware_, gateway_, urg_, laser_;
};

}  // namespace sectest
}  // namespace pasillo

#endif  // PASILLO_TESTS_SECURITY_GATEWAY_RIG_HPP
