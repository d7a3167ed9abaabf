// Table-driven YAML reading (see the header).
#include "components/common/config/param_reader.hpp"

#include <cstdint>
#include <cstring>

#include "components/common/params/param_text.hpp"

namespace pasillo {
namespace config {

namespace {

// Checks the member just written; fails with the table's reason and the file's text.
void check_entry(const YamlSection& section, const core::ParamEntry& e, const void* member,
                 const YAML::Node& node, const std::string& text) {
  char reason[core::kConfigReasonCapacity];
  if (!core::param_entry_ok(e, member, reason, sizeof reason)) {
    section.fail(node, e.key, std::string(reason) + ", got '" + text + "'");
  }
}

void read_entry(YamlSection& section, const core::ParamEntry& e, uint8_t* base,
                const TextHandler& text) {
  uint8_t* member = base + e.offset;
  if (e.type == core::ParamType::kGroup && e.key[0] == '\0') {  // included: this section's keys
    for (size_t i = 0; i < e.group->count; ++i)
      read_entry(section, e.group->entries[i], member, text);
    return;
  }
  if (e.type == core::ParamType::kGroup) {
    YamlSection child = section.child(e.key);
    read_params(child, *e.group, member, text);
    return;
  }
  if (e.type == core::ParamType::kBool) {
    bool value = false;
    std::memcpy(&value, member, sizeof value);
    section.read(e.key, &value);
    std::memcpy(member, &value, sizeof value);
    return;
  }
  std::string s;
  YAML::Node node;
  if (!section.read_text(e.key, &s, &node)) return;
  switch (e.type) {
    case core::ParamType::kText:
      if (text) {
        text(section.prefix() + e.key, s, node);
      } else {
        section.fail(node, e.key, "not read by this program");
      }
      return;
    default: {
      // Enums by name; numbers as `pasillo param set` reads them; then the table's range.
      std::string reason;
      if (!params::parse_value(e, s, member, &reason)) section.fail(node, e.key, reason);
      if (e.type != core::ParamType::kEnum) check_entry(section, e, member, node, s);
      return;
    }
  }
}

}  // namespace

void read_params(YamlSection& section, const core::ParamTable& table, void* object,
                 const TextHandler& text) {
  uint8_t* base = static_cast<uint8_t*>(object);
  for (size_t i = 0; i < table.count; ++i) read_entry(section, table.entries[i], base, text);
  section.finish();
}

YAML::Node node_at(const YAML::Node& root, const std::string& path) {
  YAML::Node node = root;
  std::size_t start = 0;
  while (true) {
    if (!node.IsDefined() || !node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    const YAML::Node& map = node;
    const YAML::Node next = map[key];
    if (!next.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(next);
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

void check_params(const std::string& file, const YAML::Node& root, const core::ParamTable& table,
                  const void* object, const KeyOf& key_of) {
  const core::ConfigCheck check = core::params_check(table, object);
  if (check.is_ok()) return;
  const std::string key = key_of ? key_of(check.field) : std::string(check.field);
  const YAML::Node node = node_at(root, key);
  yaml_fail(file, node.IsDefined() ? node : YAML::Node(YAML::NodeType::Undefined), key,
            check.reason);
}

YAML::Node read_params_file(const std::string& file, const core::ParamTable& table, void* object,
                            const TextHandler& text) {
  const YAML::Node root = load_yaml_file(file);
  YamlSection top(root, file, "");
  read_params(top, table, object, text);
  return root;
}

}  // namespace config
}  // namespace pasillo
