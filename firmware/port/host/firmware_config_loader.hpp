// deploy/config/firmware.yaml into firmware::FirmwareConfig: unknown keys are
// rejected, values type- and range-checked, validate() called; every error is
// one line naming the file (and line) and the key.
#ifndef PASILLO_FIRMWARE_PORT_HOST_FIRMWARE_CONFIG_LOADER_HPP
#define PASILLO_FIRMWARE_PORT_HOST_FIRMWARE_CONFIG_LOADER_HPP

#include <stdexcept>
#include <string>

#include "firmware/app/firmware_config.hpp"

namespace pasillo {
namespace firmware {
namespace host {

/// "<file>[:<line>]: key '<key>': <reason>".
class FirmwareConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads `path` over the defaults; throws FirmwareConfigError.
FirmwareConfig load_firmware_config(const std::string& path);

/// "companion" / "standalone"; false leaves *mode unchanged.
bool parse_mode(const std::string& text, core::link::FirmwareMode* mode);

}  // namespace host
}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_HOST_FIRMWARE_CONFIG_LOADER_HPP
