// CSV for `pasillo bag export --format csv`: a JSON message flattened into
// columns, nested fields joined with '.' ("header.stamp.sec") and arrays one
// column per element ("ranges[0]", "ranges[1]", ...); cells are the JSON
// numbers as printed (exact for floats), strings as they are, booleans as
// true/false, null as an empty cell; RFC 4180 quoting.
#ifndef PASILLO_COMPONENTS_CLI_BAG_CSV_ROW_HPP
#define PASILLO_COMPONENTS_CLI_BAG_CSV_ROW_HPP

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace pasillo {
namespace cli {

/// (column, cell) for every leaf of `value`, in field order; `prefix` names `value` itself.
void flatten_json(const nlohmann::ordered_json& value, const std::string& prefix,
                  std::vector<std::pair<std::string, std::string>>& out);

/// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_BAG_CSV_ROW_HPP
