// `--save`: values written into a component's YAML file in place, line by line: the
// comments, the order and the layout stay, missing keys and sections are added, and the
// file reads back through the component's loader with the new values. And flatten_yaml
// (`pasillo param load`).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "components/common/config/config.hpp"
#include "components/common/params/yaml_values.hpp"

namespace pasillo {
namespace params {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

const std::string kNavigatorYaml =
    std::string(PASILLO_SOURCE_DIR) + "/deploy/config/navigator.yaml";

TEST(YamlValues, RewritesValuesInPlaceKeepingEveryComment) {
  const std::string before = read_text(kNavigatorYaml);
  ASSERT_FALSE(before.empty());
  const std::string after = rewrite_yaml_values(before, {{"nd.security_distance_m", "0.5", true},
                                                         {"safety_radius_m", "3", true},
                                                         {"axis.origin", "centroid", false}});
  const std::vector<std::string> a = lines_of(before);
  const std::vector<std::string> b = lines_of(after);
  ASSERT_EQ(a.size(), b.size());
  int changed = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == b[i]) continue;
    ++changed;
    // The comment is kept, at its column.
    const std::size_t hash = a[i].find('#');
    ASSERT_NE(hash, std::string::npos) << a[i];
    EXPECT_EQ(b[i].substr(b[i].find('#')), a[i].substr(hash));
    EXPECT_EQ(b[i].find('#'), hash) << b[i];
  }
  EXPECT_EQ(changed, 3);
  EXPECT_NE(after.find("  security_distance_m: 0.5     # [m] Ds: nearer points push"),
            std::string::npos)
      << after;
  EXPECT_NE(after.find("safety_radius_m: 3      # [m] R, (0, 20]"), std::string::npos);
  EXPECT_NE(after.find("  origin: centroid      # sensor | centroid"), std::string::npos);
}

TEST(YamlValues, AddsMissingKeysAndSectionsAndReadsBackThroughTheLoader) {
  const std::string text =
      "# my navigator\n"
      "method: nd   # the method\n"
      "nd:\n"
      "  margin_m: 0.1  # [m]\n"
      "  # a comment inside nd\n"
      "safety_radius_m: 2.5\n";
  const std::string after = rewrite_yaml_values(text, {{"nd.security_distance_m", "0.4", true},
                                                       {"yaw.max_rate_rad_s", "2", true},
                                                       {"nd.width_cap_m", "0.5", false},
                                                       {"nd.margin_m", "0.15", true}});
  EXPECT_EQ(after,
            "# my navigator\n"
            "method: nd   # the method\n"
            "nd:\n"
            "  margin_m: 0.15 # [m]\n"
            "  security_distance_m: 0.4\n"
            "  # a comment inside nd\n"
            "safety_radius_m: 2.5\n"
            "yaw:\n"
            "  max_rate_rad_s: 2\n");
  const std::string path = ::testing::TempDir() + "params-yaml-" + std::to_string(::getpid());
  std::ofstream(path) << text;
  std::string error;
  ASSERT_TRUE(save_yaml_values(path,
                               {{"nd.security_distance_m", "0.4", true},
                                {"yaw.max_rate_rad_s", "2", true},
                                {"nd.margin_m", "0.15", true}},
                               &error))
      << error;
  const core::NavigatorConfig c = config::load_navigator_config(path);
  EXPECT_FLOAT_EQ(c.nd.security_distance_m, 0.4f);
  EXPECT_FLOAT_EQ(c.nd.margin_m, 0.15f);
  EXPECT_FLOAT_EQ(c.yaw.max_rate_rad_s, 2.0f);
  std::remove(path.c_str());
  EXPECT_FALSE(save_yaml_values(path + "/missing/x.yaml", {}, &error));
  EXPECT_NE(error.find("cannot read"), std::string::npos);
}

TEST(YamlValues, FlattensAFileIntoKeyPaths) {
  const auto values =
      flatten_yaml("method: nd\nnd:\n  margin_m: 0.2 # c\n  security_distance_m: 1\n");
  ASSERT_EQ(values.size(), 3u);
  EXPECT_EQ(values[0], (std::pair<std::string, std::string>{"method", "nd"}));
  EXPECT_EQ(values[1], (std::pair<std::string, std::string>{"nd.margin_m", "0.2"}));
  EXPECT_EQ(values[2], (std::pair<std::string, std::string>{"nd.security_distance_m", "1"}));
  EXPECT_TRUE(flatten_yaml("").empty());
  EXPECT_THROW(flatten_yaml("a: [1, 2]\n"), std::runtime_error);
  EXPECT_THROW(flatten_yaml("a: {b: 1\n"), std::runtime_error);
}

}  // namespace
}  // namespace params
}  // namespace pasillo
