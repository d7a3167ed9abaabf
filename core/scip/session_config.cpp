// SessionConfig's parameter table, its validate() and the URG rate table.
#include "core/scip/session_config.hpp"

namespace pasillo {
namespace core {
namespace scip {

const ParamChoice kUrgRateChoices[kUrgRateCount] = {
    {"19200", 19200u},   {"38400", 38400u},   {"57600", 57600u},   {"115200", 115200u},
    {"230400", 230400u}, {"250000", 250000u}, {"500000", 500000u}, {"750000", 750000u}};

bool is_urg_rate(uint32_t baud) {
  for (size_t i = 0; i < kUrgRateCount; ++i) {
    if (kUrgRateChoices[i].value == baud) return true;
  }
  return false;
}

size_t SessionConfig::readings() const {
  if (end_step < start_step) return 0u;
  const size_t per = cluster == 0u ? 1u : cluster;
  return (static_cast<size_t>(end_step - start_step) + per) / per;
}

namespace {

ConfigCheck session_rules(const void* object) {
  const SessionConfig& c = *static_cast<const SessionConfig*>(object);
  if (c.start_step > c.end_step) return ConfigCheck::fail("start_step", "must be <= end_step");
  if (c.power_on_baud != 0u && !is_urg_rate(c.power_on_baud)) {
    return ConfigCheck::fail("power_on_baud", "must be 0 or a URG rate");
  }
  return ConfigCheck::ok();
}

const ParamEntry kSessionEntries[] = {
    param(PASILLO_PARAM_SLOT(SessionConfig, start_step), "step", counts(0u, 768u),
          "first step of MS/MD (URG-04LX: AMIN 44)"),
    param(PASILLO_PARAM_SLOT(SessionConfig, end_step), "step", counts(0u, 768u),
          "last step of MS/MD (AMAX 725), not below start_step"),
    param(PASILLO_PARAM_SLOT(SessionConfig, cluster), "steps", counts(0u, 99u),
          "steps merged per reading", "0 = 1"),
    param(PASILLO_PARAM_SLOT(SessionConfig, three_char), "", unranged(),
          "MD (3-character, to 5.6 m) instead of MS (to 4.095 m)"),
    param_enum(PASILLO_PARAM_SLOT(SessionConfig, baud), kUrgRateChoices, "bit/s",
               "operating rate: probed first, set with SS after detection"),
    param(PASILLO_PARAM_SLOT(SessionConfig, power_on_baud), "bit/s", counts(19200u, 750000u),
          "the sensor's rate after power-on, probed second (a URG rate)", "0 = none",
          kParamZeroOff),
    param(PASILLO_PARAM_SLOT(SessionConfig, probe_all_rates), "", unranged(),
          "then probe every other URG rate"),
    param(PASILLO_PARAM_SLOT(SessionConfig, reply_timeout_ms), "ms", counts(10u, 10000u),
          "wait for a command reply"),
    param(PASILLO_PARAM_SLOT(SessionConfig, attempts), "", counts(1u, 10u),
          "sends of a command (probing: rounds over the rates)"),
    param(PASILLO_PARAM_SLOT(SessionConfig, scan_timeout_ms), "ms", counts(100u, 60000u),
          "no scan for this long while sending: session lost"),
    param(PASILLO_PARAM_SLOT(SessionConfig, max_consecutive_errors), "frames", counts(1u, 1000u),
          "rejected frames in a row while sending: session lost"),
    param(PASILLO_PARAM_SLOT(SessionConfig, autostart), "", unranged(),
          "the owner sends init and start at boot, without a ground command"),
};

}  // namespace

const ParamTable kSessionParams = {"SessionConfig", kSessionEntries,
                                   sizeof kSessionEntries / sizeof kSessionEntries[0],
                                   session_rules};

ConfigCheck SessionConfig::validate() const {
  return params_check(kSessionParams, this);
}

}  // namespace scip
}  // namespace core
}  // namespace pasillo
