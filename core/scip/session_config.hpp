// The one configuration of a SCIP 2.0 session (core::scip::Session), shared by
// the laser process and the firmware: scan command, baud rates, reply and
// scan timeouts, attempts and the rejected-frame limit. Plain fields only.
#ifndef PASILLO_CORE_SCIP_SESSION_CONFIG_HPP
#define PASILLO_CORE_SCIP_SESSION_CONFIG_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/params.hpp"
#include "core/common/status.hpp"

namespace pasillo {
namespace core {
namespace scip {

/// Entries of kUrgRateChoices.
constexpr size_t kUrgRateCount = 8u;

/// The one list of serial rates: the URG family's, in increasing order, as named choices
/// (a session's `baud`, the probe sequence after baud and power_on_baud, the serial layer's
/// termios rates, the gateway's and firmware's link `baud`) [bit/s].
extern const ParamChoice kUrgRateChoices[kUrgRateCount];

/// True when `baud` is one of kUrgRateChoices.
bool is_urg_rate(uint32_t baud);

/// How a session talks to the sensor.
struct SessionConfig {
  uint16_t start_step = 44u;         ///< first step of MS/MD [step], 0..768
  uint16_t end_step = 725u;          ///< last step of MS/MD [step], start_step..768
  uint8_t cluster = 0u;              ///< steps merged per reading, 0..99 (0 = 1) [steps]
  bool three_char = false;           ///< MD (3-character, to 5.6 m) instead of MS (to 4.095 m)
  uint32_t baud = 115200u;           ///< operating rate, probed first, set with SS [bit/s]
  uint32_t power_on_baud = 19200u;   ///< the sensor's rate after power-on, probed second (0 = none)
  bool probe_all_rates = true;       ///< then every other URG rate (kUrgRateChoices, increasing)
  uint32_t reply_timeout_ms = 400u;  ///< wait for a command reply [ms], 10..10000
  uint8_t attempts = 3u;             ///< sends of a command (probe: rounds of rates), 1..10
  uint32_t scan_timeout_ms = 1000u;  ///< no scan this long while sending: lost [ms], 100..60000
  uint16_t max_consecutive_errors = 5u;  ///< rejected frames in a row while sending: lost, 1..1000
  bool autostart = false;  ///< the owner sends init and start at boot (no ground command)

  /// Ok, or the offending field ("end_step", ...) and why.
  ConfigCheck validate() const;
  /// Readings of one scan: ceil((end - start + 1) / max(cluster, 1)) [readings].
  size_t readings() const;
};

/// The description of SessionConfig (every key, unit, range and doc), used by the laser
/// process's laser.yaml (`session:`) and the firmware's `laser:` section alike.
extern const ParamTable kSessionParams;

}  // namespace scip
}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_SCIP_SESSION_CONFIG_HPP
