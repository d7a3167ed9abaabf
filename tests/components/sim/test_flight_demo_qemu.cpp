// Issue 16, processor in the loop: deploy/launch/flight_demo_qemu.yaml under
// the real `pasillo launch` on a short gallery, the Cortex-M4 image in qemu
// as the firmware (the gateway on its link UART, pasillo-sim flying the
// pulses it reports). (1) the flight reaches the goal; (2) the gateway killed
// in flight (kill -9): the image goes neutral within 300 ms of its last
// set-point on its own clock, the launch restarts the gateway and the image
// drives again.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "sim_test_files.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

// The pid of the launch's process `name` ("started NAME (pid N)"), or -1.
pid_t started_pid(const std::string& out, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(out, m, std::regex("started " + name + " \\(pid ([0-9]+)\\)"))) return -1;
  return static_cast<pid_t>(std::stol(m[1]));
}

struct PulseLine {
  long pulse_us, failsafe, age_ms, trips;
};

long field(const std::string& line, const std::string& key) {
  const size_t at = line.find(" " + key + "=");
  return at == std::string::npos ? -1 : std::stol(line.substr(at + key.size() + 2));
}

std::vector<PulseLine> pulse_lines(const std::string& debug_log) {
  std::vector<PulseLine> out;
  std::ifstream in(debug_log);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("pwm ", 0) != 0) continue;
    out.push_back({field(line, "pulse_us"), field(line, "failsafe"), field(line, "age_ms"),
                   field(line, "trips")});
  }
  return out;
}

class FlightDemoQemu : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(dir_.path().empty());
    out_ = dir_.path() + "/demo-out";
    kit::ChildProcess image({simtest::source_path("scripts/firmware_m4.sh"),
                             simtest::source_path(""), PASILLO_FIRMWARE_M4_DIR});
    const auto built = image.wait_exit(600.0);
    ASSERT_TRUE(built.has_value() && *built == 0) << image.stderr_text();
  }
  std::unique_ptr<kit::ChildProcess> start_launch() {
    return std::make_unique<kit::ChildProcess>(
        std::vector<std::string>{
            PASILLO_CLI, "launch", simtest::source_path("deploy/launch/flight_demo_qemu.yaml"),
            "--arg", "scenario=" + std::string(PASILLO_TEST_DIR) + "/short_gallery.yaml", "--arg",
            "out=" + out_, "--arg", "time_limit_s=40", "--arg",
            std::string("images=") + PASILLO_FIRMWARE_M4_DIR},
        kit::component_env(domain_, simtest::source_path("deploy/profiles")));
  }
  std::string summary(const std::string& log) {
    std::smatch m;
    return std::regex_search(log, m, std::regex("summary outcome=[^\n]*")) ? m.str() : "";
  }

  kit::ShmGuard shm_;
  int domain_ = kit::fresh_domain_id();
  simtest::TempDir dir_;
  std::string out_;
};

TEST_F(FlightDemoQemu, TheImageInQemuFliesTheGallery) {
  auto launch = start_launch();
  const auto status = launch->wait_exit(120.0);
  const std::string log = launch->stdout_text() + launch->stderr_text();
  ASSERT_TRUE(status.has_value()) << "the launch did not end with the flight\n" << log;
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << log;
  const std::string s = summary(log);
  EXPECT_NE(s.find("outcome=goal success=true"), std::string::npos) << log;
  EXPECT_NE(s.find("collisions=0"), std::string::npos) << log;
  const std::vector<PulseLine> pulses = pulse_lines(out_ + "/firmware_debug.log");
  EXPECT_GT(pulses.size(), 10u) << "the image reported no steering";
  std::printf("[ figures  ] qemu image, short_gallery: %s; %zu pulse reports\n", s.c_str(),
              pulses.size());
  EXPECT_TRUE(shm_.new_files().empty());
}

TEST_F(FlightDemoQemu, GatewayKilledInFlightTheImageGoesNeutralAndDrivesAgain) {
  auto launch = start_launch();
  ASSERT_TRUE(kit::wait_until(
      [&] { return launch->stdout_text().find("the flight starts") != std::string::npos; }, 60.0))
      << launch->stdout_text();
  std::this_thread::sleep_for(std::chrono::seconds(4));
  const pid_t gateway = started_pid(launch->stdout_text(), "gateway");
  ASSERT_GT(gateway, 0) << launch->stdout_text();
  ASSERT_EQ(::kill(gateway, SIGKILL), 0);
  const auto status = launch->wait_exit(120.0);
  const std::string log = launch->stdout_text() + launch->stderr_text();
  ASSERT_TRUE(status.has_value()) << log;
  // The failsafe entry (trips 0 -> 1) and the set-point age at it, on the image's clock.
  const std::vector<PulseLine> pulses = pulse_lines(out_ + "/firmware_debug.log");
  size_t trip = pulses.size();
  for (size_t i = 0; i < pulses.size(); ++i) {
    if (pulses[i].trips >= 1 && pulses[i].failsafe == 1) {
      trip = i;
      break;
    }
  }
  ASSERT_LT(trip, pulses.size()) << "no failsafe entry in the debug log\n" << log;
  EXPECT_EQ(pulses[trip].pulse_us, 1500);
  EXPECT_LT(pulses[trip].age_ms, 300);
  bool drives_again = false;
  for (size_t i = trip + 1; i < pulses.size(); ++i) drives_again |= pulses[i].failsafe == 0;
  EXPECT_TRUE(drives_again) << "no set-point after the gateway's restart\n" << log;
  std::printf(
      "[ figures  ] qemu image in flight, gateway kill -9: neutral at set-point age %ld ms "
      "(image clock), control again after the restart: %s; %s\n",
      pulses[trip].age_ms, drives_again ? "yes" : "no", summary(log).c_str());
  EXPECT_TRUE(shm_.new_files().empty());
}

}  // namespace
}  // namespace pasillo
