// Strict YAML configuration reading shared by every loader (the components'
// configs, the gateway's, the firmware host's, launch files): a YamlSection
// reads the known keys of one mapping with their types and ranges, and
// finish() rejects any other key. Every error is one line
// "FILE:LINE: key 'a.b': reason" thrown as ConfigError.
#ifndef PASILLO_COMPONENTS_COMMON_YAML_SECTION_HPP
#define PASILLO_COMPONENTS_COMMON_YAML_SECTION_HPP

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>
#include "components/common/one_line.hpp"

namespace pasillo {
namespace config {

/// A configuration error: one line naming the file, line and key.
class ConfigError : public std::runtime_error {
 public:
  /// what, with control characters escaped (one_line): always one line.
  explicit ConfigError(const std::string& what) : std::runtime_error(one_line(what)) {}
};

/// "FILE:LINE" of node (1-based), or FILE when the node has no position.
std::string yaml_where(const std::string& file, const YAML::Node& node);
/// Throws ConfigError "FILE:LINE: key 'key': reason".
[[noreturn]] void yaml_fail(const std::string& file, const YAML::Node& node, const std::string& key,
                            const std::string& reason);
/// A path named in config `file`: unchanged when empty or absolute, else relative to
/// the folder of `file`.
std::string path_beside(const std::string& file, const std::string& path);
/// Parses the file; ConfigError "FILE: cannot read the file" or "FILE:LINE: not valid YAML: ...".
YAML::Node load_yaml_file(const std::string& path);

/// One mapping of a file: typed reads of known keys; finish() rejects the others.
class YamlSection {
 public:
  /// `prefix` names the mapping in errors ("timing." for the keys under timing).
  YamlSection(const YAML::Node& node, const std::string& file, const std::string& prefix = "");

  bool present() const { return node_.IsDefined() && node_.IsMap(); }
  /// The mapping under `key` (absent: an empty section).
  YamlSection child(const char* key);

  /// A finite number.
  void read(const char* key, float* out);
  /// A finite number in [lo, hi].
  void read(const char* key, float* out, float lo, float hi);
  /// true or false.
  void read(const char* key, bool* out);
  /// An integer in 0..65535.
  void read(const char* key, uint16_t* out) { read_int(key, out, 0, 65535); }
  /// An integer in lo..hi (decimal).
  template <class T>
  void read_int(const char* key, T* out, long long lo, long long hi) {
    YAML::Node v = scalar(key);
    if (!v.IsDefined()) return;
    long long value = 0;
    try {
      value = v.as<long long>();
    } catch (const YAML::Exception&) {
      fail(v, key, "expected an integer, got '" + v.Scalar() + "'");
    }
    if (value < lo || value > hi) {
      fail(v, key,
           "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got '" +
               v.Scalar() + "'");
    }
    *out = static_cast<T>(value);
  }
  /// An unsigned integer in lo..hi, decimal or 0x hex; `expected` replaces
  /// "an integer in lo..hi" in the error when given.
  template <class T>
  void read_unsigned(const char* key, T* out, uint64_t lo, uint64_t hi,
                     const std::string& expected = "") {
    YAML::Node v = scalar(key);
    if (!v.IsDefined()) return;
    const std::string s = v.Scalar();
    errno = 0;
    char* end = nullptr;
    const unsigned long long value = std::strtoull(s.c_str(), &end, 0);
    if (s.empty() || s[0] == '-' || s[0] == ' ' || errno != 0 || *end != '\0' || value < lo ||
        value > hi) {
      fail(v, key,
           "expected " +
               (expected.empty() ? "an integer in " + std::to_string(lo) + ".." + std::to_string(hi)
                                 : expected) +
               ", got '" + s + "'");
    }
    *out = static_cast<T>(value);
  }
  /// A string handed to parse(text, out) -> bool; `expected` lists the choices.
  template <class T, class Parse>
  void read_choice(const char* key, T* out, Parse parse, const char* expected) {
    YAML::Node v = scalar(key);
    if (!v.IsDefined()) return;
    if (!parse(v.Scalar(), out)) {
      fail(v, key, std::string("expected ") + expected + ", got '" + v.Scalar() + "'");
    }
  }
  /// The text of `key`, empty when absent.
  std::string read_text(const char* key);
  /// The text of `key` and its node (for errors); false when absent.
  bool read_text(const char* key, std::string* out, YAML::Node* node);
  /// The node under `key` (undefined when absent), for error positions.
  YAML::Node raw(const char* key) const;
  /// Throws ConfigError for `key` of this section at `node`'s line.
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& reason) const;
  /// Rejects every key that no read asked for.
  void finish() const;

  const std::string& file() const { return file_; }
  const std::string& prefix() const { return prefix_; }

 private:
  // The value of key, or an undefined node when absent; fails unless it is a scalar.
  YAML::Node scalar(const char* key);
  // The number under key and its node; false when absent, fails unless a number.
  bool read_number(const char* key, double* value, YAML::Node* node);

  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> known_;
};

}  // namespace config
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_YAML_SECTION_HPP
