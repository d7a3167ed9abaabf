// SessionConfig::validate and the URG rate table.
#include "core/scip/session_config.hpp"

namespace pasillo {
namespace core {
namespace scip {

bool is_urg_rate(uint32_t baud) {
  for (size_t i = 0; i < kUrgRateCount; ++i) {
    if (kUrgRates[i] == baud) return true;
  }
  return false;
}

size_t SessionConfig::readings() const {
  if (end_step < start_step) return 0u;
  const size_t per = cluster == 0u ? 1u : cluster;
  return (static_cast<size_t>(end_step - start_step) + per) / per;
}

ConfigCheck SessionConfig::validate() const {
  if (end_step > 768u) return ConfigCheck::fail("end_step", "must be <= 768");
  if (start_step > end_step) return ConfigCheck::fail("start_step", "must be <= end_step");
  if (cluster > 99u) return ConfigCheck::fail("cluster", "must be <= 99");
  if (!is_urg_rate(baud)) {
    return ConfigCheck::fail("baud",
                             "must be a URG rate (19200, 38400, 57600, 115200, 230400, 250000, "
                             "500000, 750000)");
  }
  if (power_on_baud != 0u && !is_urg_rate(power_on_baud)) {
    return ConfigCheck::fail("power_on_baud", "must be 0 or a URG rate");
  }
  if (reply_timeout_ms < 10u || reply_timeout_ms > 10000u) {
    return ConfigCheck::fail("reply_timeout_ms", "must be in [10, 10000] ms");
  }
  if (attempts < 1u || attempts > 10u) return ConfigCheck::fail("attempts", "must be in [1, 10]");
  if (scan_timeout_ms < 100u || scan_timeout_ms > 60000u) {
    return ConfigCheck::fail("scan_timeout_ms", "must be in [100, 60000] ms");
  }
  if (max_consecutive_errors < 1u || max_consecutive_errors > 1000u) {
    return ConfigCheck::fail("max_consecutive_errors", "must be in [1, 1000]");
  }
  return ConfigCheck::ok();
}

}  // namespace scip
}  // namespace core
}  // namespace pasillo
