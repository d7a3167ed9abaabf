// Status codes and configuration-check results shared by every core algorithm.
#ifndef PASILLO_CORE_COMMON_STATUS_HPP
#define PASILLO_CORE_COMMON_STATUS_HPP

#include <stddef.h>
#include <stdint.h>

namespace pasillo {
namespace core {

/// Outcome of a core call; core never throws.
enum class Status : uint8_t {
  kOk = 0,
  kInvalidArgument,  ///< a parameter is out of its documented range
  kBufferTooSmall,   ///< a caller-provided buffer cannot hold the result
  kNoValidData,      ///< the input holds too few usable readings
  kMalformed,        ///< input bytes do not follow the protocol
  kChecksum,         ///< a checksum did not match
  kIncomplete,       ///< more input is needed
  kNoWorkspace,      ///< the call needs caller storage that was not given
};

/// Stable lower-case name of a status, for logs.
const char* status_name(Status status);

/// Longest key path a ConfigCheck names ("nav.potential.goal_tolerance_m") [chars].
constexpr size_t kConfigFieldCapacity = 48;
/// Longest reason a ConfigCheck carries [chars].
constexpr size_t kConfigReasonCapacity = 96;

/// Result of a config struct's validate(): ok, or the offending key path and why
/// (copied into the result, so generated texts need no static storage).
struct ConfigCheck {
  char field[kConfigFieldCapacity];    ///< full key path of the offending field, "" when valid
  char reason[kConfigReasonCapacity];  ///< human-readable reason, "" when valid

  /// The valid result.
  static ConfigCheck ok();
  /// field and reason copied (truncated to the capacities).
  static ConfigCheck fail(const char* f, const char* r);
  /// True when no field was named.
  bool is_ok() const { return field[0] == '\0'; }
  /// Puts prefix ("nav.") before a failing field; ok stays ok.
  ConfigCheck& prefixed(const char* prefix);
};

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_COMMON_STATUS_HPP
