// A component's YAML file with new values written in place, line by line, so that its
// comments, order and layout stay (yaml-cpp would drop the comments): `pasillo param set
// --save`. And the other way, a file's scalars as key paths (`pasillo param load`).
#ifndef PASILLO_COMPONENTS_COMMON_PARAMS_YAML_VALUES_HPP
#define PASILLO_COMPONENTS_COMMON_PARAMS_YAML_VALUES_HPP

#include <string>
#include <utility>
#include <vector>

namespace pasillo {
namespace params {

/// A value to write into a file.
struct YamlValue {
  std::string key;      ///< dotted key path
  std::string value;    ///< text as the file writes it
  bool add_if_missing;  ///< false: only a key the file already has is rewritten
};

/// text (a block-style YAML mapping) with each value written: a key present keeps its
/// line, indentation and trailing comment, with the value replaced (the comment keeps its
/// column when the value fits); a missing key (add_if_missing) is added after the last key
/// of its deepest existing section, missing sections with it, two spaces per level.
std::string rewrite_yaml_values(const std::string& text, const std::vector<YamlValue>& values);

/// Writes rewrite_yaml_values of the file at path back atomically (a temporary beside it,
/// renamed over it); false with *error (one line) when it cannot be read or written.
bool save_yaml_values(const std::string& path, const std::vector<YamlValue>& values,
                      std::string* error);

/// Every scalar of a YAML document as (dotted key path, text), in document order; throws
/// std::runtime_error (one line) for text that is not YAML or a sequence in it.
std::vector<std::pair<std::string, std::string>> flatten_yaml(const std::string& text);

}  // namespace params
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_PARAMS_YAML_VALUES_HPP
