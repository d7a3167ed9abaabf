// The firmware's whole configuration: mode, yaw PWM, failsafe, link, laser
// session, median filter and navigator (standalone), with one validate().
#ifndef PASILLO_FIRMWARE_APP_FIRMWARE_CONFIG_HPP
#define PASILLO_FIRMWARE_APP_FIRMWARE_CONFIG_HPP

#include "core/common/params.hpp"
#include "core/common/status.hpp"
#include "core/filter/median_filter.hpp"
#include "core/link/message_signing.hpp"
#include "core/link/messages.hpp"
#include "core/nav/navigator.hpp"
#include "core/scip/session_config.hpp"
#include "firmware/app/failsafe.hpp"
#include "firmware/app/link_endpoint.hpp"
#include "firmware/app/yaw_pwm.hpp"

namespace pasillo {
namespace firmware {

/// Signing defaults of the firmware's end: it signs as link id 1 and accepts only the
/// gateway's link id 0 (core::link::SigningConfig's own defaults are the gateway's).
inline core::link::SigningConfig firmware_signing_defaults() {
  core::link::SigningConfig c;
  c.link_id = 1u;
  c.peer_link_id = 0u;
  return c;
}

/// Everything the app needs; defaults are the thesis's set-up.
struct FirmwareConfig {
  /// companion: yaw set-points from the link; standalone: laser + ND on-chip.
  core::link::FirmwareMode mode = core::link::FirmwareMode::kCompanion;
  /// Companion mode boots in state sending (the laser is not ours); false: stopped until a
  /// LaserCommand start.
  bool companion_start_sending = true;
  PwmConfig pwm;            ///< yaw channel
  FailsafeConfig failsafe;  ///< set-point timeout
  LinkConfig link;          ///< XBee link
  /// Link signing: off by default; the key comes from the port (host: a key file).
  core::link::SigningConfig signing = firmware_signing_defaults();
  core::scip::SessionConfig laser;  ///< standalone: URG-04LX session
  core::MedianFilterConfig median;  ///< standalone: filter (thesis K = 2)
  core::NavigatorConfig nav;        ///< standalone: navigator (every method, full config)

  /// The first bad field ("pwm.neutral_us", "nav.method", ...) and why, or ok:
  /// kFirmwareParams' check.
  core::ConfigCheck validate() const;
};

/// The description of FirmwareConfig (firmware_config.cpp); deploy/config/firmware.yaml.
extern const core::ParamTable kFirmwareParams;

}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_APP_FIRMWARE_CONFIG_HPP
