// FirmwareConfig::validate: each section in turn, then the cross-checks.
#include "firmware/app/firmware_config.hpp"

#include "firmware/app/servers.hpp"

namespace pasillo {
namespace firmware {

namespace {

// "laser." + a SessionConfig field, as a static text for ConfigCheck.
const char* laser_field(const char* field) {
  static const char* const kFields[] = {"laser.start_step",
                                        "laser.end_step",
                                        "laser.cluster",
                                        "laser.three_char",
                                        "laser.baud",
                                        "laser.power_on_baud",
                                        "laser.probe_all_rates",
                                        "laser.reply_timeout_ms",
                                        "laser.attempts",
                                        "laser.scan_timeout_ms",
                                        "laser.max_consecutive_errors",
                                        "laser.autostart"};
  for (const char* full : kFields) {
    const char* a = full + 6;  // after "laser."
    const char* b = field;
    while (*a != '\0' && *a == *b) {
      ++a;
      ++b;
    }
    if (*a == '\0' && *b == '\0') return full;
  }
  return "laser";
}

}  // namespace

core::ConfigCheck FirmwareConfig::validate() const {
  if (mode != core::link::FirmwareMode::kCompanion &&
      mode != core::link::FirmwareMode::kStandalone) {
    return core::ConfigCheck::fail("mode", "must be companion or standalone");
  }
  core::ConfigCheck check = pwm.validate();
  if (!check.is_ok()) return check;
  check = failsafe.validate();
  if (!check.is_ok()) return check;
  check = link.validate();
  if (!check.is_ok()) return check;
  check = signing.validate();
  if (!check.is_ok()) return check;
  check = laser.validate();
  if (!check.is_ok()) return core::ConfigCheck::fail(laser_field(check.field), check.reason);
  if (laser.readings() > kMaxReadings) {
    return core::ConfigCheck::fail("laser.end_step", "more readings than the firmware holds (682)");
  }
  check = median.validate();
  if (!check.is_ok()) return core::ConfigCheck::fail("median.half_window", check.reason);
  check = nav.validate();
  if (!check.is_ok()) return check;
  if (nav.method != core::Method::kNd) {
    return core::ConfigCheck::fail("nav.method", "must be nd on the F28335 (thesis 4.2.2)");
  }
  return core::ConfigCheck::ok();
}

}  // namespace firmware
}  // namespace pasillo
