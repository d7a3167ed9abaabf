// libFuzzer target: any bytes as one component's YAML configuration file, read by
// that component's loader (built once per reader, PASILLO_FUZZ_CONFIG names it:
// laser, filter, navigator (also the viewer's), gateway, firmware). The loader
// must return a configuration that passes its table check, or throw ConfigError
// with one line naming the file; any other exception, crash or sanitizer report
// is a finding.
#include <stddef.h>
#include <stdint.h>

#include <exception>
#include <string>

#include "components/common/config/config.hpp"
#include "components/common/yaml_section.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#if PASILLO_FUZZ_CONFIG_GATEWAY
#include "gateway/gateway_config.hpp"
#elif PASILLO_FUZZ_CONFIG_FIRMWARE
#include "firmware/port/host/firmware_config_loader.hpp"
#endif

namespace {

void load(const std::string& path) {
#if PASILLO_FUZZ_CONFIG_LASER
  const pasillo::config::LaserSettings s = pasillo::config::load_laser_config(path);
  PASILLO_FUZZ_CHECK(s.session.validate().is_ok());
  PASILLO_FUZZ_CHECK(!s.frame_id.empty());
#elif PASILLO_FUZZ_CONFIG_FILTER
  const pasillo::core::MedianFilterConfig c = pasillo::config::load_filter_config(path);
  PASILLO_FUZZ_CHECK(c.validate().is_ok());
#elif PASILLO_FUZZ_CONFIG_NAVIGATOR
  const pasillo::core::NavigatorConfig c = pasillo::config::load_navigator_config(path);
  PASILLO_FUZZ_CHECK(c.validate().is_ok());
#elif PASILLO_FUZZ_CONFIG_GATEWAY
  pasillo::gateway::GatewayConfig c;
  c.device = "/dev/ttyUSB0";  // the gateway's --device default is given on the command line
  pasillo::gateway::load_gateway_config(path, &c);
  PASILLO_FUZZ_CHECK(c.validate().is_ok());
#elif PASILLO_FUZZ_CONFIG_FIRMWARE
  const pasillo::firmware::FirmwareConfig c = pasillo::firmware::host::load_firmware_config(path);
  PASILLO_FUZZ_CHECK(c.validate().is_ok());
#else
#error "PASILLO_FUZZ_CONFIG_<READER> names the loader"
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = pasillo::fuzz::write_input(data, size, "config.yaml");
  try {
    load(path);
  } catch (const pasillo::config::ConfigError& e) {
    pasillo::fuzz::check_one_line_error(e.what(), path);
  }
  return 0;
}
