// deploy/config/firmware.yaml and the YAML loader of the host port: the file
// holds the defaults; every bad key or value is one error naming file and key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "firmware/port/host/firmware_config_loader.hpp"

namespace pasillo {
namespace firmware {
namespace {

const std::string kDeployed = std::string(PASILLO_SOURCE_DIR) + "/deploy/config/firmware.yaml";

std::string write_yaml(const std::string& text) {
  static int n = 0;
  const std::string path = ::testing::TempDir() + "fwcfg-" + std::to_string(getpid()) + "-" +
                           std::to_string(n++) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& text) {
  const std::string path = write_yaml(text);
  std::string message;
  try {
    host::load_firmware_config(path);
  } catch (const host::FirmwareConfigError& e) {
    message = e.what();
  }
  std::remove(path.c_str());
  return message;
}

TEST(FirmwareConfigFile, DeployedFileHoldsTheDefaults) {
  const FirmwareConfig c = host::load_firmware_config(kDeployed);
  const FirmwareConfig d;
  EXPECT_EQ(c.mode, d.mode);
  EXPECT_EQ(c.companion_start_sending, d.companion_start_sending);
  EXPECT_EQ(c.pwm.sysclkout_hz, d.pwm.sysclkout_hz);
  EXPECT_FLOAT_EQ(c.pwm.frequency_hz, d.pwm.frequency_hz);
  EXPECT_EQ(c.pwm.neutral_us, d.pwm.neutral_us);
  EXPECT_FLOAT_EQ(c.pwm.gain_us_per_rad, d.pwm.gain_us_per_rad);
  EXPECT_FLOAT_EQ(c.pwm.dead_band_rad, d.pwm.dead_band_rad);
  EXPECT_EQ(c.failsafe.timeout_ms, d.failsafe.timeout_ms);
  EXPECT_EQ(c.link.api_mode, d.link.api_mode);
  EXPECT_EQ(c.link.ground_address64, d.link.ground_address64);
  EXPECT_EQ(c.link.telemetry_period_ms, d.link.telemetry_period_ms);
  EXPECT_EQ(c.laser.start_step, d.laser.start_step);
  EXPECT_EQ(c.laser.end_step, d.laser.end_step);
  EXPECT_EQ(c.laser.baud, d.laser.baud);
  EXPECT_EQ(c.laser.power_on_baud, d.laser.power_on_baud);
  EXPECT_EQ(c.laser.autostart, d.laser.autostart);
  EXPECT_EQ(c.median.half_window, d.median.half_window);
  EXPECT_FLOAT_EQ(c.nav.safety_radius_m, d.nav.safety_radius_m);
  EXPECT_FLOAT_EQ(c.nav.nd.vehicle_diameter_m, d.nav.nd.vehicle_diameter_m);
  // The tuned radius (docs/SIMULATION.md), as the host navigator flies it.
  EXPECT_FLOAT_EQ(c.nav.safety_radius_m, 2.5f);
}

TEST(FirmwareConfigFile, StandaloneTakesEveryNavigatorKey) {
  const std::string path = write_yaml(
      "nav:\n  method: nd\n  axis:\n    origin: centroid\n  nd:\n    security_distance_m: 0\n"
      "    hysteresis_margin_rad: 0.3\n  potential:\n    amplitude: 2\n");
  const FirmwareConfig c = host::load_firmware_config(path);
  std::remove(path.c_str());
  EXPECT_EQ(c.nav.axis.origin, core::AxisOrigin::kCentroid);
  EXPECT_FLOAT_EQ(c.nav.nd.security_distance_m, 0.0f);
  EXPECT_FLOAT_EQ(c.nav.nd.hysteresis_margin_rad, 0.3f);
  EXPECT_FLOAT_EQ(c.nav.potential.amplitude, 2.0f);
}

TEST(FirmwareConfigFile, ReadsValues) {
  const std::string path = write_yaml(
      "mode: standalone\npwm:\n  gain_us_per_rad: 300\n  dead_band_rad: 0\nfailsafe:\n"
      "  timeout_ms: 500\nlink:\n  api_mode: 1\n  ground_address64: 0x0013A20040A1B2C3\n"
      "laser:\n  autostart: true\n");
  const FirmwareConfig c = host::load_firmware_config(path);
  std::remove(path.c_str());
  EXPECT_EQ(c.mode, core::link::FirmwareMode::kStandalone);
  EXPECT_FLOAT_EQ(c.pwm.gain_us_per_rad, 300.0f);
  EXPECT_EQ(c.failsafe.timeout_ms, 500u);
  EXPECT_EQ(c.link.api_mode, core::link::ApiMode::kUnescaped);
  EXPECT_EQ(c.link.ground_address64, 0x0013A20040A1B2C3ull);
  EXPECT_TRUE(c.laser.autostart);
}

TEST(FirmwareConfigFile, ErrorsNameTheFileLineAndKey) {
  std::string e = load_error("pwm:\n  neutral_us: 1500\n  nuetral_us: 1400\n");
  EXPECT_NE(e.find(":3: key 'pwm.nuetral_us': unknown key"), std::string::npos) << e;
  e = load_error("mode: hover\n");
  EXPECT_NE(e.find("key 'mode': must be one of companion, standalone, got 'hover'"),
            std::string::npos)
      << e;
  e = load_error("failsafe:\n  timeout_ms: soon\n");
  EXPECT_NE(e.find("key 'failsafe.timeout_ms': expected an integer"), std::string::npos) << e;
  e = load_error("failsafe:\n  timeout_ms: 5\n");
  EXPECT_NE(e.find(":2: key 'failsafe.timeout_ms': must be in 20..10000 ms, got '5'"),
            std::string::npos)
      << e;
  e = load_error("link:\n  api_mode: 3\n");
  EXPECT_NE(e.find("key 'link.api_mode'"), std::string::npos) << e;
  e = load_error("link:\n  ground_address64: broadcast\n");
  EXPECT_NE(e.find("key 'link.ground_address64'"), std::string::npos) << e;
  e = load_error("pwm: 3\n");
  EXPECT_NE(e.find("key 'pwm': expected a mapping"), std::string::npos) << e;
  e = load_error("nav:\n  safety_radius_m: 0.2\n");
  EXPECT_NE(e.find(":2: key 'nav.safety_radius_m': must exceed half"), std::string::npos) << e;
  e = load_error("nav:\n  nd:\n    security_distance_m: 9\n");
  EXPECT_NE(e.find(":3: key 'nav.nd.security_distance_m': must be in [0, 5] m"), std::string::npos)
      << e;
  e = load_error("pwm:\n  frequency_hz: 40\n");
  EXPECT_NE(e.find(":2: key 'pwm.frequency_hz': must be in [50, 450] Hz"), std::string::npos) << e;
  e = load_error("pwm: [1, 2\n");
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;
  e = load_error("laser:\n  baud: 2000000\n");
  EXPECT_NE(e.find("key 'laser.baud'"), std::string::npos) << e;
  e = load_error("laser:\n  end_step: 900\n");
  EXPECT_NE(e.find("key 'laser.end_step'"), std::string::npos) << e;
  std::string missing;
  try {
    host::load_firmware_config("/nonexistent/firmware.yaml");
  } catch (const host::FirmwareConfigError& ex) {
    missing = ex.what();
  }
  EXPECT_EQ(missing, "/nonexistent/firmware.yaml: cannot read the file");
}

}  // namespace
}  // namespace firmware
}  // namespace pasillo
