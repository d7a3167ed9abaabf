// FirmwareConfig::validate: each section in turn, then the cross-checks.
#include "firmware/app/firmware_config.hpp"

namespace pasillo {
namespace firmware {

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
  if (!check.is_ok()) return check;
  check = median.validate();
  if (!check.is_ok()) return core::ConfigCheck::fail("median.half_window", check.reason);
  // Every method flies on-chip (the thesis ran ND and the potential field on the F28335).
  return nav.validate();
}

}  // namespace firmware
}  // namespace pasillo
