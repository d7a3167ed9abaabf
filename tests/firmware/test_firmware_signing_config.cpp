// The signing section of firmware.yaml and the link key file: the deployed
// file keeps signing off; a key file is read (relative to the YAML file),
// refused when others can read it or when it is not 64 hex digits, each with
// one line naming the file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "components/common/link_key_file.hpp"
#include "firmware/port/host/firmware_config_loader.hpp"

namespace pasillo {
namespace firmware {
namespace {

const std::string kKeyHex = "8f1e2d3c4b5a69788796a5b4c3d2e1f00112233445566778899aabbccddeeff0";

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "fwsign-" + std::to_string(getpid()) + "-" + name;
}

std::string write_file(const std::string& name, const std::string& text, mode_t mode) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  chmod(path.c_str(), mode);
  return path;
}

std::string load_error(const std::string& yaml) {
  const std::string path = write_file("cfg.yaml", yaml, 0600);
  std::string message;
  try {
    host::load_firmware_config(path);
  } catch (const host::FirmwareConfigError& e) {
    message = e.what();
  }
  std::remove(path.c_str());
  return message;
}

TEST(FirmwareSigningConfig, DeployedFileKeepsSigningOff) {
  const FirmwareConfig c =
      host::load_firmware_config(std::string(PASILLO_SOURCE_DIR) + "/deploy/config/firmware.yaml");
  EXPECT_FALSE(c.signing.enabled);
  EXPECT_EQ(c.signing.link_id, 1u);
  EXPECT_EQ(c.signing.peer_link_id, 0u);
  // The built-in defaults are the firmware's end too (the gateway signs as 0).
  const FirmwareConfig d;
  EXPECT_FALSE(d.signing.enabled);
  EXPECT_EQ(d.signing.link_id, 1u);
  EXPECT_EQ(d.signing.peer_link_id, 0u);
}

TEST(FirmwareSigningConfig, ReadsTheKeyFileRelativeToTheYaml) {
  const std::string key = write_file("link.key", kKeyHex + "\n", 0600);
  const std::string base = key.substr(key.find_last_of('/') + 1);
  const std::string yaml =
      write_file("ok.yaml", "signing:\n  enabled: true\n  key_file: " + base + "\n", 0600);
  const FirmwareConfig c = host::load_firmware_config(yaml);
  EXPECT_TRUE(c.signing.enabled);
  EXPECT_EQ(c.signing.key[0], 0x8Fu);
  EXPECT_EQ(c.signing.key[31], 0xF0u);
  std::remove(yaml.c_str());
  std::remove(key.c_str());
}

TEST(FirmwareSigningConfig, BadKeyFilesAreOneLineErrors) {
  uint8_t key[32];
  std::string error;
  const std::string open_key = write_file("open.key", kKeyHex, 0644);
  EXPECT_FALSE(pasillo::load_link_key(open_key, key, &error));
  EXPECT_EQ(error,
            open_key + ": the link key is accessible by others (mode 0644); chmod 600 " + open_key);
  const std::string short_key = write_file("short.key", kKeyHex.substr(4), 0600);
  EXPECT_FALSE(pasillo::load_link_key(short_key, key, &error));
  EXPECT_NE(error.find(short_key + ": expected the link key as 64 hex digits"), std::string::npos)
      << error;
  EXPECT_FALSE(pasillo::load_link_key("/nonexistent/link.key", key, &error));
  EXPECT_EQ(error, "/nonexistent/link.key: cannot read the link key: No such file or directory");
  EXPECT_EQ(error.find('\n'), std::string::npos);

  std::string e = load_error("signing:\n  enabled: true\n");
  EXPECT_NE(e.find("key 'signing.key_file': required when signing.enabled is true"),
            std::string::npos)
      << e;
  e = load_error("signing:\n  key_file: " + open_key + "\n");
  EXPECT_NE(e.find("key 'signing.key_file': " + open_key + ": the link key is accessible"),
            std::string::npos)
      << e;
  e = load_error("signing:\n  link_id: 300\n");
  EXPECT_NE(e.find("key 'signing.link_id'"), std::string::npos) << e;
  e = load_error("signing:\n  key: 00\n");
  EXPECT_NE(e.find("key 'signing.key': unknown key"), std::string::npos) << e;
  std::remove(open_key.c_str());
  std::remove(short_key.c_str());
}

}  // namespace
}  // namespace firmware
}  // namespace pasillo
