// The firmware's parameter tables (link and the whole FirmwareConfig nesting the
// core ones: signing, laser session, median, navigator) and FirmwareConfig::validate: the
// table check plus the cross-field rules.
#include "firmware/app/firmware_config.hpp"

#include <stddef.h>

#include "firmware/app/servers.hpp"

namespace pasillo {
namespace firmware {

namespace {

using core::ParamChoice;
using core::ParamEntry;

const ParamChoice kApiModeChoices[] = {
    {"1", static_cast<uint32_t>(core::link::ApiMode::kUnescaped)},
    {"2", static_cast<uint32_t>(core::link::ApiMode::kEscaped)}};

const ParamChoice kModeChoices[] = {
    {"companion", static_cast<uint32_t>(core::link::FirmwareMode::kCompanion)},
    {"standalone", static_cast<uint32_t>(core::link::FirmwareMode::kStandalone)}};

const ParamEntry kLinkEntries[] = {
    core::param_enum(PASILLO_PARAM_SLOT(LinkConfig, api_mode), kApiModeChoices, "",
                     "XBee AP setting: 2 escaped, 1 unescaped"),
    core::param(PASILLO_PARAM_SLOT(LinkConfig, ground_address64), "", core::unranged(),
                "64-bit destination of every frame sent (0xFFFF: broadcast)", "", core::kParamHex),
    core::param(PASILLO_PARAM_SLOT(LinkConfig, frame_timeout_ms), "ms", core::counts(5u, 5000u),
                "inter-byte timeout of a partial frame"),
    core::param(PASILLO_PARAM_SLOT(LinkConfig, telemetry_period_ms), "ms",
                core::counts(20u, 10000u), "FirmwareTelemetry period"),
};

core::ConfigCheck firmware_rules(const void* object) {
  using core::ConfigCheck;
  const FirmwareConfig& c = *static_cast<const FirmwareConfig*>(object);
  // Every method flies on-chip (the thesis ran ND and the potential field on the F28335).
  if (c.laser.readings() > kMaxReadings) {
    return ConfigCheck::fail("laser.end_step", "more readings than the firmware holds (682)");
  }
  return c.signing.validate();
}

}  // namespace

const core::ParamTable kLinkParams = {"LinkConfig", kLinkEntries,
                                      sizeof kLinkEntries / sizeof kLinkEntries[0], nullptr};

namespace {

const ParamEntry kFirmwareEntries[] = {
    core::param_enum(PASILLO_PARAM_SLOT(FirmwareConfig, mode), kModeChoices, "",
                     "companion: yaw set-points from the link; standalone: laser + ND on-chip"),
    core::param(PASILLO_PARAM_SLOT(FirmwareConfig, companion_start_sending), "", core::unranged(),
                "companion: boot in state sending (false: stopped until a LaserCommand start)"),
    core::param_group("pwm", offsetof(FirmwareConfig, pwm), kPwmParams, "yaw PWM channel"),
    core::param_group("failsafe", offsetof(FirmwareConfig, failsafe), kFailsafeParams,
                      "set-point timeout"),
    core::param_group("link", offsetof(FirmwareConfig, link), kLinkParams, "XBee link"),
    core::param_group("signing", offsetof(FirmwareConfig, signing), core::link::kSigningParams,
                      "link signing (docs/LINK.md), the gateway's keys"),
    core::param_group("laser", offsetof(FirmwareConfig, laser), core::scip::kSessionParams,
                      "standalone: URG-04LX session (the laser process's session: keys)"),
    core::param_group("median", offsetof(FirmwareConfig, median), core::kMedianFilterParams,
                      "standalone: median filter"),
    core::param_group("nav", offsetof(FirmwareConfig, nav), core::kNavigatorParams,
                      "standalone: navigator (the host navigator's keys; every method)"),
};

}  // namespace

const core::ParamTable kFirmwareParams = {"FirmwareConfig", kFirmwareEntries,
                                          sizeof kFirmwareEntries / sizeof kFirmwareEntries[0],
                                          firmware_rules};

core::ConfigCheck FirmwareConfig::validate() const {
  return core::params_check(kFirmwareParams, this);
}

}  // namespace firmware
}  // namespace pasillo
