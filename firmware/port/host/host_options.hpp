// Command line of pasillo-firmware-host.
#ifndef PASILLO_FIRMWARE_PORT_HOST_HOST_OPTIONS_HPP
#define PASILLO_FIRMWARE_PORT_HOST_HOST_OPTIONS_HPP

#include <cstdint>
#include <string>

#include "core/link/messages.hpp"

namespace pasillo {
namespace firmware {
namespace host {

/// Parsed options.
struct HostOptions {
  std::string link_device;   ///< --link DEVICE (required)
  std::string laser_device;  ///< --laser DEVICE (standalone mode)
  bool mode_given = false;   ///< --mode was on the command line (overrides the config)
  core::link::FirmwareMode mode = core::link::FirmwareMode::kCompanion;
  std::string pwm_log;      ///< --pwm-log FILE (required)
  std::string config_file;  ///< --config FILE
  std::string link_key;     ///< --link-key FILE: sign the link with this key (overrides config)
  uint32_t baud = 115200;   ///< --baud N, both SCI ports [bit/s]
  bool help = false;        ///< --help
};

/// The usage text.
const char* host_usage();

/// Parses argv; false with a one-line *error naming the option.
bool parse_host_options(int argc, char** argv, HostOptions* options, std::string* error);

}  // namespace host
}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_HOST_HOST_OPTIONS_HPP
