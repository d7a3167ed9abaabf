// The shared strict YAML reader: typed reads with ranges, hex addresses,
// unknown keys, and one-line errors naming file, line and key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <string>

#include "components/common/yaml_section.hpp"

namespace pasillo {
namespace config {
namespace {

std::string error_of(const std::string& yaml, void (*read)(YamlSection&)) {
  try {
    YamlSection top(YAML::Load(yaml), "f.yaml");
    read(top);
    top.finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlSection, ReadsTypedValuesAndLeavesAbsentOnesAlone) {
  YamlSection top(YAML::Load("a: 1.5\nb: true\nc: 0x0013A20040A1B2C3\nd: 7\nsub: {e: 12}\n"),
                  "f.yaml");
  float a = 0.0f, missing = -1.0f;
  bool b = false;
  uint64_t c = 0;
  int d = 0;
  uint16_t e = 0;
  top.read("a", &a, 0.0f, 2.0f);
  top.read("missing", &missing);
  top.read("b", &b);
  top.read_unsigned("c", &c, 0, UINT64_MAX);
  top.read_int("d", &d, 0, 10);
  YamlSection sub = top.child("sub");
  sub.read("e", &e);
  sub.finish();
  top.finish();
  EXPECT_FLOAT_EQ(a, 1.5f);
  EXPECT_FLOAT_EQ(missing, -1.0f);
  EXPECT_TRUE(b);
  EXPECT_EQ(c, 0x0013A20040A1B2C3ull);
  EXPECT_EQ(d, 7);
  EXPECT_EQ(e, 12);
}

TEST(YamlSection, ErrorsNameTheFileLineAndKey) {
  EXPECT_EQ(error_of("x: 1\ny: 2\n", [](YamlSection& s) { s.read_text("x"); }),
            "f.yaml:2: key 'y': unknown key");
  EXPECT_EQ(error_of("t:\n  v: 300\n",
                     [](YamlSection& s) {
                       int v = 0;
                       YamlSection t = s.child("t");
                       t.read_int("v", &v, 0, 255);
                     }),
            "f.yaml:2: key 't.v': expected an integer in 0..255, got '300'");
  EXPECT_EQ(error_of("a: -1\n",
                     [](YamlSection& s) {
                       uint32_t a = 0;
                       s.read_unsigned("a", &a, 0, 10);
                     }),
            "f.yaml:1: key 'a': expected an integer in 0..10, got '-1'");
  EXPECT_EQ(error_of("a: 0x12zz\n",
                     [](YamlSection& s) {
                       uint64_t a = 0;
                       s.read_unsigned("a", &a, 0, UINT64_MAX, "a 64-bit address");
                     }),
            "f.yaml:1: key 'a': expected a 64-bit address, got '0x12zz'");
  EXPECT_EQ(error_of("a: .nan\n",
                     [](YamlSection& s) {
                       float a = 0.0f;
                       s.read("a", &a);
                     }),
            "f.yaml:1: key 'a': expected a finite number");
  EXPECT_EQ(error_of("a: 3\n",
                     [](YamlSection& s) {
                       float a = 0.0f;
                       s.read("a", &a, 0.0f, 2.5f);
                     }),
            "f.yaml:1: key 'a': expected a finite number in [0, 2.5], got '3'");
  EXPECT_EQ(error_of("a: [1, 2]\n", [](YamlSection& s) { s.read_text("a"); }),
            "f.yaml:1: key 'a': expected a single value");
  EXPECT_EQ(error_of("a: maybe\n",
                     [](YamlSection& s) {
                       bool a = false;
                       s.read("a", &a);
                     }),
            "f.yaml:1: key 'a': expected true or false, got 'maybe'");
}

TEST(YamlSection, PathsInAConfigAreRelativeToItsFolder) {
  EXPECT_EQ(path_beside("/etc/pasillo/config/gateway.yaml", "link.key"),
            "/etc/pasillo/config/link.key");
  EXPECT_EQ(path_beside("/etc/pasillo/config/gateway.yaml", "/keys/link.key"), "/keys/link.key");
  EXPECT_EQ(path_beside("gateway.yaml", "link.key"), "link.key");
  EXPECT_EQ(path_beside("/etc/gateway.yaml", ""), "");
}

TEST(YamlSection, AFileThatIsNotAMappingOrNotYamlIsOneLine) {
  try {
    YamlSection top(YAML::Load("- 1\n- 2\n"), "f.yaml");
    FAIL() << "a list accepted as a mapping";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "f.yaml:1: key '(top level)': expected a mapping of keys to values");
  }
  try {
    load_yaml_file("/nonexistent/x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.yaml: cannot read the file");
  }
}

// Found by fuzz_filter_config and fuzz_firmware_config: a key holding a line break, and
// yaml-cpp's message quoting the control character after a backslash, made two-line errors.
TEST(YamlSection, ControlCharactersOfTheFileAreEscapedSoTheErrorIsOneLine) {
  EXPECT_EQ(error_of("\"half\\nwindow\": 2\n", [](YamlSection&) {}),
            "f.yaml:1: key 'half\\nwindow': unknown key");
  char tmpl[] = "/tmp/pasillo_yaml_section_XXXXXX";
  const int fd = ::mkstemp(tmpl);
  ASSERT_GE(fd, 0);
  const std::string text = "median:\n  half_window: \"2\\\x01\"\n";
  ASSERT_EQ(::write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  ::close(fd);
  try {
    load_yaml_file(tmpl);
    FAIL() << "a bad escape accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              std::string(tmpl) + ":2: not valid YAML: unknown escape character: \\x01");
  }
  ::unlink(tmpl);
  EXPECT_EQ(one_line("a\nb\r\tc\x01\x7f"), "a\\nb\\r\\tc\\x01\\x7f");
}

}  // namespace
}  // namespace config
}  // namespace pasillo
