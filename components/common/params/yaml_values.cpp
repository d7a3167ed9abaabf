// YAML values written in place, and scalars flattened (see yaml_values.hpp).
#include "components/common/params/yaml_values.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace pasillo {
namespace params {
namespace {

// One line of a block mapping: indent, key, the value text, and what follows it.
struct KeyLine {
  std::size_t indent = 0;
  std::string key;
  std::size_t value_start = 0;  // where the value (or the comment) starts
  std::size_t value_end = 0;    // end of the value text (spaces before a comment excluded)
  bool has_value = false;       // a scalar after the colon (not a section)
};

bool is_key_start(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}
bool is_key_char(char c) {
  return is_key_start(c) || (c >= '0' && c <= '9');
}

// `^( *)([A-Za-z_][A-Za-z0-9_]*):( +|$)(.*)$`, by hand (GCC 12's <regex> trips its own
// -Wmaybe-uninitialized under the sanitizers).
bool parse_key_line(const std::string& line, KeyLine* out) {
  std::size_t i = 0;
  while (i < line.size() && line[i] == ' ') ++i;
  const std::size_t key_begin = i;
  if (i >= line.size() || !is_key_start(line[i])) return false;
  while (i < line.size() && is_key_char(line[i])) ++i;
  if (i >= line.size() || line[i] != ':') return false;
  const std::size_t key_end = i++;
  if (i < line.size() && line[i] != ' ') return false;
  while (i < line.size() && line[i] == ' ') ++i;
  out->indent = key_begin;
  out->key = line.substr(key_begin, key_end - key_begin);
  out->value_start = i;
  const std::string rest = line.substr(i);
  // The value ends at " #" (a comment) or the line's end, trailing spaces dropped.
  std::size_t end = rest.find(" #");
  if (!rest.empty() && rest[0] == '#') end = 0;
  if (end == std::string::npos) end = rest.size();
  while (end > 0 && rest[end - 1] == ' ') --end;
  out->value_end = out->value_start + end;
  out->has_value = end > 0;
  return true;
}

std::string join_path(const std::vector<std::pair<std::size_t, std::string>>& stack,
                      const std::string& key) {
  std::string path;
  for (const auto& level : stack) path += level.second + ".";
  return path + key;
}

// A value written over the old one; the comment after it keeps its column when it fits.
std::string replace_value(const std::string& line, const KeyLine& k, const std::string& value) {
  const std::string head = line.substr(0, k.value_start);
  const std::string tail = line.substr(k.value_end);  // spaces and the comment, or ""
  if (tail.empty()) return head + value;
  const std::size_t hash = tail.find('#');
  const std::size_t column = k.value_end + hash;  // the comment's column
  std::string out = head + value;
  out += out.size() + 1 <= column ? std::string(column - out.size(), ' ') : std::string(" ");
  return out + tail.substr(hash);
}

// Where each section of the file ends and how deep its keys are indented.
struct Section {
  std::size_t last_line = 0;     // index of its last key line (its own line when empty)
  std::size_t child_indent = 0;  // indentation of its keys
};

// Visits every key line with its full path; sections (and "" for the top level) collected.
template <class F>
std::map<std::string, Section> scan(const std::vector<std::string>& lines, F&& on_key) {
  std::map<std::string, Section> sections;
  sections[""] = Section{lines.empty() ? 0 : lines.size() - 1, 0};
  std::vector<std::pair<std::size_t, std::string>> stack;  // (indent, key) of open sections
  for (std::size_t i = 0; i < lines.size(); ++i) {
    KeyLine k;
    if (!parse_key_line(lines[i], &k)) continue;
    while (!stack.empty() && stack.back().first >= k.indent) stack.pop_back();
    const std::string path = join_path(stack, k.key);
    std::string parent;
    for (const auto& level : stack) {
      parent = parent.empty() ? level.second : parent + "." + level.second;
      sections[parent].last_line = i;
    }
    if (!stack.empty()) sections[parent].child_indent = k.indent;
    if (!k.has_value) {
      stack.emplace_back(k.indent, k.key);
      sections[path] = Section{i, k.indent + 2};
      continue;
    }
    on_key(i, k, path);
  }
  return sections;
}

}  // namespace

std::string rewrite_yaml_values(const std::string& text, const std::vector<YamlValue>& values) {
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  std::vector<bool> done(values.size(), false);
  scan(lines, [&](std::size_t i, const KeyLine& k, const std::string& path) {
    for (std::size_t v = 0; v < values.size(); ++v) {
      if (values[v].key != path) continue;
      lines[i] = replace_value(lines[i], k, values[v].value);
      done[v] = true;
    }
  });
  // Missing keys: after the last line of their deepest existing section.
  for (std::size_t v = 0; v < values.size(); ++v) {
    if (done[v] || !values[v].add_if_missing) continue;
    const std::map<std::string, Section> sections =
        scan(lines, [](std::size_t, const KeyLine&, const std::string&) {});
    const std::string& path = values[v].key;
    std::string best;
    for (const auto& s : sections) {
      if (!s.first.empty() && path.rfind(s.first + ".", 0) == 0 && s.first.size() > best.size())
        best = s.first;
    }
    const Section& section = sections.at(best);
    std::string rest = best.empty() ? path : path.substr(best.size() + 1);
    std::size_t indent = section.child_indent;
    std::vector<std::string> added;
    for (std::size_t dot; (dot = rest.find('.')) != std::string::npos; indent += 2) {
      added.push_back(std::string(indent, ' ') + rest.substr(0, dot) + ":");
      rest = rest.substr(dot + 1);
    }
    added.push_back(std::string(indent, ' ') + rest + ": " + values[v].value);
    const std::size_t at = lines.empty() ? 0 : section.last_line + 1;
    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), added.begin(), added.end());
  }
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

bool save_yaml_values(const std::string& path, const std::vector<YamlValue>& values,
                      std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read " + path;
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::string out = rewrite_yaml_values(text.str(), values);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp, std::ios::trunc);
    file << out;
    file.flush();
    if (!file) {
      *error = "cannot write " + tmp;
      std::remove(tmp.c_str());
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    *error = "cannot replace " + path;
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

namespace {

void flatten(const YAML::Node& node, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>* out) {
  if (node.IsMap()) {
    for (const auto& item : node) {
      const std::string key = item.first.as<std::string>();
      flatten(item.second, prefix.empty() ? key : prefix + "." + key, out);
    }
  } else if (node.IsScalar()) {
    out->emplace_back(prefix, node.Scalar());
  } else if (node.IsSequence()) {
    throw std::runtime_error("key '" + prefix + "': a sequence is not a parameter value");
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> flatten_yaml(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("not YAML: ") + e.what());
  }
  std::vector<std::pair<std::string, std::string>> out;
  if (root.IsNull()) return out;
  if (!root.IsMap()) throw std::runtime_error("not a YAML mapping of keys");
  flatten(root, "", &out);
  return out;
}

}  // namespace params
}  // namespace pasillo
