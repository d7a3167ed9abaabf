// The host YAML reader derived from the parameter tables (core/common/params.hpp):
// every key of a table is read with its type and range, groups are mappings,
// any other key is rejected (components/common/yaml_section.hpp), and the whole
// struct is then checked against its table (cross-field rules included). Every
// error is one line "FILE:LINE: key 'a.b': reason" thrown as ConfigError.
#ifndef PASILLO_COMPONENTS_COMMON_CONFIG_PARAM_READER_HPP
#define PASILLO_COMPONENTS_COMMON_CONFIG_PARAM_READER_HPP

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>

#include "components/common/yaml_section.hpp"
#include "core/common/params.hpp"

namespace pasillo {
namespace config {

/// Receives a kText entry's value: full key path, the text and its node (for errors).
using TextHandler =
    std::function<void(const std::string& path, const std::string& text, const YAML::Node& where)>;
/// Maps a failing field of the table check to the key a file writes ("signing.key" ->
/// "signing.key_file"); identity when empty.
using KeyOf = std::function<std::string(const std::string& field)>;

/// Reads the keys of table present in section into object (absent keys keep their
/// values), then rejects the section's other keys. Text entries go to text.
void read_params(YamlSection& section, const core::ParamTable& table, void* object,
                 const TextHandler& text = nullptr);
/// Checks object against table; ConfigError naming the key (and its line in root).
void check_params(const std::string& file, const YAML::Node& root, const core::ParamTable& table,
                  const void* object, const KeyOf& key_of = nullptr);
/// Reads file over *object (read_params at the top level) and returns its root.
YAML::Node read_params_file(const std::string& file, const core::ParamTable& table, void* object,
                            const TextHandler& text = nullptr);

/// A whole file: read over `initial`, checked, returned; throws ConfigError.
template <class T>
T load_params(const std::string& file, const core::ParamTable& table, T initial = T{},
              const TextHandler& text = nullptr) {
  const YAML::Node root = read_params_file(file, table, &initial, text);
  check_params(file, root, table, &initial);
  return initial;
}

/// The node at a dotted key path under root (undefined when absent).
YAML::Node node_at(const YAML::Node& root, const std::string& path);

}  // namespace config
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_CONFIG_PARAM_READER_HPP
