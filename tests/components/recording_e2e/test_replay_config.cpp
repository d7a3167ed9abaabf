// Which recorded navigator configuration `pasillo nav replay` picks without
// --config: files written with McapWriter's attachments as `pasillo record
// --attach` writes them (name, application/yaml).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "components/cli/offline/replay_config.hpp"
#include "components/common/mcap/writer.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace cli {
namespace {

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A recording with these attachments (name, text) and no message.
std::string recording_with(const std::vector<std::pair<std::string, std::string>>& files) {
  static int n = 0;
  const std::string path = ::testing::TempDir() + "replay-config-" + std::to_string(getpid()) +
                           "-" + std::to_string(n++) + ".mcap";
  mcap::McapWriter writer;
  EXPECT_TRUE(writer.open(path, mcap::WriterOptions())) << writer.error();
  for (const auto& [name, text] : files) {
    EXPECT_TRUE(writer.add_attachment(name, "application/yaml", 1, 1,
                                      mcap::Bytes(text.begin(), text.end())));
  }
  EXPECT_TRUE(writer.close()) << writer.error();
  return path;
}

const std::string kDeployNavigator = text_of(kit::source_path("deploy/config/navigator.yaml"));

TEST(ReplayConfig, NavigatorAttachmentNames) {
  EXPECT_TRUE(is_navigator_attachment("navigator.yaml", "nav_main"));
  EXPECT_TRUE(is_navigator_attachment("config/navigator.yaml", "nav_main"));
  EXPECT_TRUE(is_navigator_attachment("navigator-nav_b.yml", "nav_main"));
  EXPECT_TRUE(is_navigator_attachment("nav_main.yaml", "nav_main"));
  EXPECT_FALSE(is_navigator_attachment("filter.yaml", "nav_main"));
  EXPECT_FALSE(is_navigator_attachment("navigator.json", "nav_main"));
}

TEST(ReplayConfig, TheOnlyNavigatorAttachmentIsUsed) {
  const std::string file = recording_with(
      {{"filter.yaml", "median:\n  window: 5\n"}, {"navigator.yaml", kDeployNavigator}});
  Recording recording;
  ASSERT_TRUE(recording.open(file)) << recording.error();
  ReplayConfig config;
  std::string error;
  ASSERT_TRUE(choose_replay_config("", recording, "nav_main", &config, &error)) << error;
  EXPECT_EQ(config.origin, "recorded with the flight (attachment navigator.yaml)");
  std::remove(file.c_str());
}

TEST(ReplayConfig, SeveralArePickedBySourceElseAnError) {
  const std::string file = recording_with(
      {{"navigator-nav_a.yaml", kDeployNavigator}, {"navigator-nav_b.yaml", kDeployNavigator}});
  Recording recording;
  ASSERT_TRUE(recording.open(file)) << recording.error();
  std::string error;
  const auto b = recorded_navigator_yaml(recording, "nav_b", &error);
  ASSERT_TRUE(b.has_value()) << error;
  EXPECT_EQ(b->name, "navigator-nav_b.yaml");
  EXPECT_EQ(b->text, kDeployNavigator);

  ReplayConfig config;
  EXPECT_FALSE(choose_replay_config("", recording, "nav_c", &config, &error));
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_NE(error.find("navigator-nav_a.yaml, navigator-nav_b.yaml"), std::string::npos) << error;
  EXPECT_NE(error.find("--config"), std::string::npos) << error;
  std::remove(file.c_str());
}

TEST(ReplayConfig, WithoutNavigatorAttachmentTheDefaults) {
  const std::string file = recording_with({{"filter.yaml", "median:\n  window: 5\n"}});
  Recording recording;
  ASSERT_TRUE(recording.open(file)) << recording.error();
  ReplayConfig config;
  std::string error;
  ASSERT_TRUE(choose_replay_config("", recording, "nav_main", &config, &error)) << error;
  EXPECT_EQ(config.origin.rfind("built-in defaults", 0), 0u) << config.origin;
  std::remove(file.c_str());
}

TEST(ReplayConfig, ARecordedConfigurationThatDoesNotLoadIsOneLine) {
  const std::string file = recording_with({{"navigator.yaml", "method: [\n"}});
  Recording recording;
  ASSERT_TRUE(recording.open(file)) << recording.error();
  ReplayConfig config;
  std::string error;
  EXPECT_FALSE(choose_replay_config("", recording, "nav_main", &config, &error));
  EXPECT_NE(error.find("recorded navigator.yaml"), std::string::npos) << error;
  std::remove(file.c_str());
}

}  // namespace
}  // namespace cli
}  // namespace pasillo
