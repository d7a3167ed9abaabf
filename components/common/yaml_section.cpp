// YamlSection: typed reads of known keys with one-line errors (see the header).
#include "components/common/yaml_section.hpp"

#include <cmath>

namespace pasillo {
namespace config {

namespace {

std::string format_bound(float x) {
  std::string s = std::to_string(x);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

std::string yaml_where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1);
}

void yaml_fail(const std::string& file, const YAML::Node& node, const std::string& key,
               const std::string& reason) {
  throw ConfigError(yaml_where(file, node) + ": key '" + key + "': " + reason);
}

std::string path_beside(const std::string& file, const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  const std::size_t slash = file.rfind('/');
  return slash == std::string::npos ? path : file.substr(0, slash + 1) + path;
}

YAML::Node load_yaml_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot read the file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

YamlSection::YamlSection(const YAML::Node& node, const std::string& file, const std::string& prefix)
    : node_(node), file_(file), prefix_(prefix) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    yaml_fail(file_, node_, prefix_.empty() ? "(top level)" : prefix_.substr(0, prefix_.size() - 1),
              "expected a mapping of keys to values");
  }
}

YamlSection YamlSection::child(const char* key) {
  known_.insert(key);
  return YamlSection(raw(key), file_, prefix_ + key + ".");
}

bool YamlSection::read_number(const char* key, double* value, YAML::Node* node) {
  YAML::Node v = scalar(key);
  if (!v.IsDefined()) return false;
  try {
    *value = v.as<double>();
  } catch (const YAML::Exception&) {
    fail(v, key, "expected a number, got '" + v.Scalar() + "'");
  }
  *node = v;
  return true;
}

void YamlSection::read(const char* key, float* out) {
  double value = 0.0;
  YAML::Node v;
  if (!read_number(key, &value, &v)) return;
  if (!std::isfinite(value)) fail(v, key, "expected a finite number");
  *out = static_cast<float>(value);
}

void YamlSection::read(const char* key, float* out, float lo, float hi) {
  double value = 0.0;
  YAML::Node v;
  if (!read_number(key, &value, &v)) return;
  if (!std::isfinite(value) || value < lo || value > hi) {
    fail(v, key,
         "expected a finite number in [" + format_bound(lo) + ", " + format_bound(hi) + "], got '" +
             v.Scalar() + "'");
  }
  *out = static_cast<float>(value);
}

void YamlSection::read(const char* key, bool* out) {
  YAML::Node v = scalar(key);
  if (!v.IsDefined()) return;
  try {
    *out = v.as<bool>();
  } catch (const YAML::Exception&) {
    fail(v, key, "expected true or false, got '" + v.Scalar() + "'");
  }
}

std::string YamlSection::read_text(const char* key) {
  YAML::Node v = scalar(key);
  return v.IsDefined() ? v.Scalar() : std::string();
}

bool YamlSection::read_text(const char* key, std::string* out, YAML::Node* node) {
  YAML::Node v = scalar(key);
  if (!v.IsDefined()) return false;
  *out = v.Scalar();
  if (node != nullptr) *node = v;
  return true;
}

YAML::Node YamlSection::raw(const char* key) const {
  if (!present()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& map = node_;
  return map[key];
}

void YamlSection::fail(const YAML::Node& node, const std::string& key,
                       const std::string& reason) const {
  yaml_fail(file_, node, prefix_ + key, reason);
}

void YamlSection::finish() const {
  if (!present()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (known_.count(key) == 0) fail(kv.first, key, "unknown key");
  }
}

YAML::Node YamlSection::scalar(const char* key) {
  known_.insert(key);
  YAML::Node v = raw(key);
  if (!v.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
  if (!v.IsScalar()) fail(v, key, "expected a single value");
  return v;
}

}  // namespace config
}  // namespace pasillo
