// YAML loading of the firmware configuration through its parameter table
// (components/common/config/param_reader.hpp); the host reads the key file.
#include "firmware/port/host/firmware_config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include "components/common/config/param_reader.hpp"
#include "components/common/link_key_file.hpp"

namespace pasillo {
namespace firmware {
namespace host {

bool parse_mode(const std::string& text, core::link::FirmwareMode* mode) {
  const core::ParamEntry* e = core::param_find(kFirmwareParams, "mode", nullptr);
  for (uint8_t i = 0; e != nullptr && i < e->choice_count; ++i) {
    if (text == e->choices[i].name) {
      *mode = static_cast<core::link::FirmwareMode>(e->choices[i].value);
      return true;
    }
  }
  return false;
}

FirmwareConfig load_firmware_config(const std::string& path) {
  FirmwareConfig c;
  std::string key_file;
  YAML::Node key_node;
  const YAML::Node root = config::read_params_file(
      path, kFirmwareParams, &c,
      [&](const std::string&, const std::string& text, const YAML::Node& node) {
        key_file = config::path_beside(path, text);
        key_node = node;
      });
  if (!key_file.empty()) {
    std::string error;
    if (!load_link_key(key_file, c.signing.key, &error)) {
      config::yaml_fail(path, key_node, "signing.key_file", error);
    }
  } else if (c.signing.enabled) {
    config::yaml_fail(path, config::node_at(root, "signing.enabled"), "signing.key_file",
                      "required when signing.enabled is true (or give --link-key FILE)");
  }
  config::check_params(path, root, kFirmwareParams, &c, [](const std::string& field) {
    return field == "signing.key" ? std::string("signing.key_file") : field;
  });
  return c;
}

}  // namespace host
}  // namespace firmware
}  // namespace pasillo
