// Status codes and configuration-check results shared by every core algorithm.
#ifndef PASILLO_CORE_COMMON_STATUS_HPP
#define PASILLO_CORE_COMMON_STATUS_HPP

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

/// Result of a config struct's validate(): ok, or the offending field and why.
struct ConfigCheck {
  const char* field;   ///< name of the offending field, nullptr when valid
  const char* reason;  ///< human-readable reason, nullptr when valid

  static ConfigCheck ok() { return ConfigCheck{nullptr, nullptr}; }
  static ConfigCheck fail(const char* f, const char* r) { return ConfigCheck{f, r}; }
  bool is_ok() const { return field == nullptr; }
};

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_COMMON_STATUS_HPP
