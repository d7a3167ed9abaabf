// deploy/config/firmware.yaml into firmware::FirmwareConfig through its table
// (kFirmwareParams, components/common/config/param_reader.hpp): unknown keys are
// rejected, values type- and range-checked, the table's rules applied; every
// error is one line naming the file (and line) and the key.
#ifndef PASILLO_FIRMWARE_PORT_HOST_FIRMWARE_CONFIG_LOADER_HPP
#define PASILLO_FIRMWARE_PORT_HOST_FIRMWARE_CONFIG_LOADER_HPP

#include <string>

#include "components/common/yaml_section.hpp"
#include "firmware/app/firmware_config.hpp"

namespace pasillo {
namespace firmware {
namespace host {

/// "<file>[:<line>]: key '<key>': <reason>" (the configuration error of every loader).
using FirmwareConfigError = config::ConfigError;

/// Reads `path` over the defaults; throws FirmwareConfigError.
FirmwareConfig load_firmware_config(const std::string& path);

/// "companion" / "standalone" (the choices of kFirmwareParams' mode); false leaves *mode
/// unchanged.
bool parse_mode(const std::string& text, core::link::FirmwareMode* mode);

}  // namespace host
}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_HOST_FIRMWARE_CONFIG_LOADER_HPP
