// Option parsing of pasillo-firmware-host.
#include "firmware/port/host/host_options.hpp"

#include "components/common/serial/serial_port.hpp"
#include "firmware/port/host/firmware_config_loader.hpp"

namespace pasillo {
namespace firmware {
namespace host {

const char* host_usage() {
  return "usage: pasillo-firmware-host --link DEVICE [--laser DEVICE] "
         "[--mode companion|standalone] --pwm-log FILE [--config FILE] [--baud N] "
         "[--link-key FILE]\n";
}

bool parse_host_options(int argc, char** argv, HostOptions* options, std::string* error) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      options->help = true;
      return true;
    }
    const bool takes_value = arg == "--link" || arg == "--laser" || arg == "--mode" ||
                             arg == "--pwm-log" || arg == "--config" || arg == "--baud" ||
                             arg == "--link-key";
    if (!takes_value) {
      *error = "unknown option '" + arg + "'";
      return false;
    }
    if (i + 1 >= argc) {
      *error = "option " + arg + " needs a value";
      return false;
    }
    const std::string value = argv[++i];
    if (arg == "--link") {
      options->link_device = value;
    } else if (arg == "--laser") {
      options->laser_device = value;
    } else if (arg == "--pwm-log") {
      options->pwm_log = value;
    } else if (arg == "--config") {
      options->config_file = value;
    } else if (arg == "--link-key") {
      options->link_key = value;
    } else if (arg == "--mode") {
      if (!parse_mode(value, &options->mode)) {
        *error = "option --mode: expected companion or standalone, got '" + value + "'";
        return false;
      }
      options->mode_given = true;
    } else {
      std::size_t used = 0;
      unsigned long baud = 0;
      try {
        baud = std::stoul(value, &used, 10);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != value.size() ||
          !serial::is_supported_baud(static_cast<uint32_t>(baud))) {
        *error = "option --baud: expected one of " + serial::supported_bauds_text() + ", got '" +
                 value + "'";
        return false;
      }
      options->baud = static_cast<uint32_t>(baud);
    }
  }
  if (options->link_device.empty()) {
    *error = "option --link DEVICE is required";
    return false;
  }
  if (options->pwm_log.empty()) {
    *error = "option --pwm-log FILE is required";
    return false;
  }
  return true;
}

}  // namespace host
}  // namespace firmware
}  // namespace pasillo
