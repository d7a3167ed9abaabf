// deploy/config/*.yaml against the tables: each file lists exactly the described
// keys (text keys such as signing.key_file may stay commented out), and
// firmware.yaml's nav: section is navigator.yaml, key for key and value for value.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <iterator>
#include <set>
#include <string>

#include "components/common/config/config.hpp"
#include "components/viewer/viewer_params.hpp"
#include "core/common/params.hpp"
#include "firmware/app/firmware_config.hpp"
#include "firmware/port/host/firmware_config_loader.hpp"
#include "gateway/gateway_config.hpp"

namespace pasillo {
namespace {

const std::string kDir = std::string(PASILLO_SOURCE_DIR) + "/deploy/config/";

void yaml_keys(const YAML::Node& node, const std::string& prefix, std::set<std::string>* out) {
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.Scalar();
    if (kv.second.IsMap()) {
      yaml_keys(kv.second, key + ".", out);
    } else {
      out->insert(key);
    }
  }
}

struct Keys {
  std::set<std::string> all;
  std::set<std::string> text;
};

Keys table_keys(const core::ParamTable& table) {
  Keys k;
  core::params_visit(
      table,
      [](const char* path, const core::ParamEntry& e, size_t, void* context) {
        Keys& keys = *static_cast<Keys*>(context);
        keys.all.insert(path);
        if (e.type == core::ParamType::kText) keys.text.insert(path);
      },
      &k);
  return k;
}

void expect_file_lists_the_table(const std::string& name, const core::ParamTable& table) {
  SCOPED_TRACE(name);
  std::set<std::string> in_file;
  yaml_keys(YAML::LoadFile(kDir + name), "", &in_file);
  const Keys described = table_keys(table);
  for (const std::string& key : in_file) EXPECT_EQ(described.all.count(key), 1u) << key;
  for (const std::string& key : described.all) {
    if (described.text.count(key) == 0) {
      EXPECT_EQ(in_file.count(key), 1u) << "missing " << key;
    }
  }
}

TEST(DeployedFiles, ListExactlyTheDescribedKeys) {
  expect_file_lists_the_table("navigator.yaml", config::kNavigatorFileParams);
  expect_file_lists_the_table("filter.yaml", config::kFilterFileParams);
  expect_file_lists_the_table("laser.yaml", config::kLaserSettingsParams);
  expect_file_lists_the_table("gateway.yaml", gateway::kGatewayParams);
  expect_file_lists_the_table("firmware.yaml", firmware::kFirmwareParams);
  expect_file_lists_the_table("viewer.yaml", viewer::kViewerParams);
}

TEST(DeployedFiles, ViewerFileHoldsTheDefaultsAndTheDeployedNavigator) {
  viewer::ViewerSettings file;
  viewer::load_viewer_config(kDir + "viewer.yaml", &file);
  const viewer::ViewerSettings defaults;
  const void* objects[2] = {&defaults, &file};
  core::params_visit(
      viewer::kViewerParams,
      [](const char* path, const core::ParamEntry& e, size_t offset, void* context) {
        if (e.type == core::ParamType::kText) return;
        const void* const* all = static_cast<const void* const*>(context);
        core::ParamValue want, got;
        core::param_load(e, static_cast<const uint8_t*>(all[0]) + offset, &want);
        core::param_load(e, static_cast<const uint8_t*>(all[1]) + offset, &got);
        EXPECT_EQ(got.integer, want.integer) << path;
        EXPECT_EQ(got.real, want.real) << path;
      },
      objects);
  EXPECT_EQ(file.navigator_config, kDir + "navigator.yaml");
  EXPECT_EQ(file.navigator.safety_radius_m,
            config::load_navigator_config(kDir + "navigator.yaml").safety_radius_m);
  EXPECT_TRUE(file.snapshot_path.empty());
  EXPECT_TRUE(file.validate().is_ok());
}

TEST(DeployedFiles, FirmwareNavIsTheNavigatorFileAndBothHoldTheDefaults) {
  std::set<std::string> nav_keys, firmware_nav_keys;
  yaml_keys(YAML::LoadFile(kDir + "navigator.yaml"), "", &nav_keys);
  // ... but the host's rt/diagnostics thresholds (docs/DIAGNOSTICS.md).
  for (auto it = nav_keys.begin(); it != nav_keys.end();) {
    it = it->rfind("diagnostics.", 0) == 0 ? nav_keys.erase(it) : std::next(it);
  }
  yaml_keys(YAML::LoadFile(kDir + "firmware.yaml")["nav"], "", &firmware_nav_keys);
  EXPECT_EQ(nav_keys, firmware_nav_keys);

  // Value for value: defaults (what the F28335 build flies, it has no file), navigator.yaml
  // (the host) and firmware.yaml's nav (pasillo-firmware-host).
  const core::NavigatorConfig defaults;
  const core::NavigatorConfig host = config::load_navigator_config(kDir + "navigator.yaml");
  const firmware::FirmwareConfig fw = firmware::host::load_firmware_config(kDir + "firmware.yaml");
  const void* objects[3] = {&defaults, &host, &fw.nav};
  core::params_visit(
      core::kNavigatorParams,
      [](const char* path, const core::ParamEntry& e, size_t offset, void* context) {
        const void* const* all = static_cast<const void* const*>(context);
        core::ParamValue want;
        core::param_load(e, static_cast<const uint8_t*>(all[0]) + offset, &want);
        for (int i = 1; i < 3; ++i) {
          core::ParamValue got;
          core::param_load(e, static_cast<const uint8_t*>(all[i]) + offset, &got);
          EXPECT_EQ(got.integer, want.integer) << path << (i == 1 ? " navigator" : " firmware");
          EXPECT_EQ(got.real, want.real) << path << (i == 1 ? " navigator" : " firmware");
        }
      },
      objects);
}

}  // namespace
}  // namespace pasillo
