// Failsafe: the newest command's age against the timeout, state check, trip counting.
#include "firmware/app/failsafe.hpp"

#include "core/link/messages.hpp"

namespace pasillo {
namespace firmware {

namespace {

const core::ParamEntry kFailsafeEntries[] = {
    core::param(PASILLO_PARAM_SLOT(FailsafeConfig, timeout_ms), "ms", core::counts(20u, 10000u),
                "no valid set-point for this long: neutral pulse"),
};

}  // namespace

const core::ParamTable kFailsafeParams = {"FailsafeConfig", kFailsafeEntries, 1u, nullptr};

core::ConfigCheck FailsafeConfig::validate() const {
  return core::params_check(kFailsafeParams, this, "failsafe.");
}

void Failsafe::on_valid_setpoint(uint32_t now_ms, uint16_t age_ms) {
  const uint32_t command_ms = now_ms - age_ms;
  if (have_setpoint_ && static_cast<int32_t>(command_ms - last_ms_) <= 0) return;
  have_setpoint_ = true;
  last_ms_ = command_ms;
}

FailsafeDecision Failsafe::evaluate(uint32_t now_ms, bool state_ok) {
  FailsafeDecision d;
  const uint32_t age = have_setpoint_ ? now_ms - last_ms_ : 0xFFFFFFFFu;
  d.age_ms = age > 0xFFFFu ? static_cast<uint16_t>(0xFFFFu) : static_cast<uint16_t>(age);
  d.flags = 0u;
  const bool fresh = have_setpoint_ && age <= config_.timeout_ms;
  if (!state_ok) d.flags = static_cast<uint8_t>(d.flags | core::link::kTelemetryBadState);
  if (!fresh) d.flags = static_cast<uint8_t>(d.flags | core::link::kTelemetryFailsafe);
  d.drive = state_ok && fresh;
  if (driving_ && !d.drive && trips_ < 0xFFFFu) ++trips_;
  driving_ = d.drive;
  return d;
}

}  // namespace firmware
}  // namespace pasillo
