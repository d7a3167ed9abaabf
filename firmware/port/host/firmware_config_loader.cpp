// YAML loading of the firmware configuration with the shared strict reader
// (components/common/yaml_section.hpp).
#include "firmware/port/host/firmware_config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <set>

#include "components/common/link_key_file.hpp"
#include "components/common/yaml_section.hpp"

namespace pasillo {
namespace firmware {
namespace host {

namespace {

using Section = config::YamlSection;
using config::yaml_fail;

}  // namespace

bool parse_mode(const std::string& text, core::link::FirmwareMode* mode) {
  if (text == "companion") {
    *mode = core::link::FirmwareMode::kCompanion;
    return true;
  }
  if (text == "standalone") {
    *mode = core::link::FirmwareMode::kStandalone;
    return true;
  }
  return false;
}

namespace {

FirmwareConfig read_firmware_config(const std::string& path) {
  const YAML::Node root = config::load_yaml_file(path);
  FirmwareConfig c;
  Section top(root, path, "");
  const std::string mode = top.read_text("mode");
  if (!mode.empty() && !parse_mode(mode, &c.mode)) {
    yaml_fail(path, top.raw("mode"), "mode",
              "expected companion or standalone, got '" + mode + "'");
  }
  top.read("companion_start_sending", &c.companion_start_sending);

  Section pwm = top.child("pwm");
  pwm.read_int("sysclkout_hz", &c.pwm.sysclkout_hz, 1, 4000000000LL);
  pwm.read("frequency_hz", &c.pwm.frequency_hz);
  pwm.read_int("pulse_min_us", &c.pwm.pulse_min_us, 0, 65535);
  pwm.read_int("pulse_max_us", &c.pwm.pulse_max_us, 0, 65535);
  pwm.read_int("neutral_us", &c.pwm.neutral_us, 0, 65535);
  pwm.read("gain_us_per_rad", &c.pwm.gain_us_per_rad);
  pwm.read("dead_band_rad", &c.pwm.dead_band_rad);
  pwm.finish();

  Section failsafe = top.child("failsafe");
  failsafe.read_int("timeout_ms", &c.failsafe.timeout_ms, 0, 4000000000LL);
  failsafe.finish();

  Section link = top.child("link");
  int api_mode = static_cast<int>(c.link.api_mode);
  link.read_int("api_mode", &api_mode, 1, 2);
  c.link.api_mode = static_cast<core::link::ApiMode>(api_mode);
  link.read_unsigned("ground_address64", &c.link.ground_address64, 0, UINT64_MAX,
                     "a 64-bit address such as 0x0013A20040A1B2C3");
  link.read_int("frame_timeout_ms", &c.link.frame_timeout_ms, 0, 4000000000LL);
  link.read_int("telemetry_period_ms", &c.link.telemetry_period_ms, 0, 4000000000LL);
  link.finish();

  Section signing = top.child("signing");
  signing.read("enabled", &c.signing.enabled);
  const std::string key_file = config::path_beside(path, signing.read_text("key_file"));
  signing.read_int("link_id", &c.signing.link_id, 0, 255);
  signing.read_int("peer_link_id", &c.signing.peer_link_id, 0, 255);
  if (!key_file.empty()) {
    std::string error;
    if (!load_link_key(key_file, c.signing.key, &error)) {
      yaml_fail(path, signing.raw("key_file"), "signing.key_file", error);
    }
  } else if (c.signing.enabled) {
    yaml_fail(path, signing.raw("enabled"), "signing.key_file",
              "required when signing.enabled is true (or give --link-key FILE)");
  }
  signing.finish();

  Section laser = top.child("laser");
  laser.read_int("start_step", &c.laser.start_step, 0, 65535);
  laser.read_int("end_step", &c.laser.end_step, 0, 65535);
  laser.read_int("reply_timeout_ms", &c.laser.reply_timeout_ms, 0, 4000000000LL);
  laser.read_int("attempts", &c.laser.attempts, 0, 255);
  laser.read_int("scan_timeout_ms", &c.laser.scan_timeout_ms, 0, 4000000000LL);
  laser.read("autostart", &c.laser.autostart);
  laser.read_int("baud", &c.laser.baud, 0, 4000000000LL);
  laser.read_int("power_on_baud", &c.laser.power_on_baud, 0, 4000000000LL);
  laser.read("probe_all_rates", &c.laser.probe_all_rates);
  laser.read_int("cluster", &c.laser.cluster, 0, 255);
  laser.read("three_char", &c.laser.three_char);
  laser.read_int("max_consecutive_errors", &c.laser.max_consecutive_errors, 0, 65535);
  laser.finish();

  Section median = top.child("median");
  median.read_int("half_window", &c.median.half_window, 0, 65535);
  median.finish();

  Section nav = top.child("nav");
  nav.read("safety_radius_m", &c.nav.safety_radius_m);
  Section nd = nav.child("nd");
  nd.read("vehicle_diameter_m", &c.nav.nd.vehicle_diameter_m);
  nd.read("margin_m", &c.nav.nd.margin_m);
  nd.finish();
  Section yaw = nav.child("yaw");
  yaw.read("max_yaw_rad", &c.nav.yaw.max_yaw_rad);
  yaw.read("max_rate_rad_s", &c.nav.yaw.max_rate_rad_s);
  yaw.finish();
  nav.finish();
  top.finish();

  const core::ConfigCheck check = c.validate();
  if (!check.is_ok()) {
    throw FirmwareConfigError(path + ": key '" + check.field + "': " + check.reason);
  }
  return c;
}

}  // namespace

FirmwareConfig load_firmware_config(const std::string& path) {
  try {
    return read_firmware_config(path);
  } catch (const config::YamlError& e) {
    throw FirmwareConfigError(e.what());
  }
}

}  // namespace host
}  // namespace firmware
}  // namespace pasillo
