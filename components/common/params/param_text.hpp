// Parameters as text, for live access (rt/param_request): a member's value as a YAML
// file writes it, a text parsed into an entry's storage with the reader's checks, and
// every leaf of a table described with its running and default values.
#ifndef PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_TEXT_HPP
#define PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_TEXT_HPP

#include <string>
#include <vector>

#include "core/common/params.hpp"

namespace pasillo {
namespace params {

/// One parameter as the table describes it, with its values as text.
struct ParamInfo {
  std::string key;            ///< full key path ("nd.margin_m")
  std::string type;           ///< core::param_type_name ("float", "enum", ...)
  std::string unit;           ///< "m", ... ("" when none)
  std::string range;          ///< allowed values, with the special values ("[0, 5]; 0 = off")
  std::string default_value;  ///< the default-constructed struct's value
  std::string value;          ///< the running value
  std::string doc;            ///< one-line description
  bool read_only = false;     ///< cannot change while the node runs
};

/// The value of entry at member (its address) as a file writes it; "" for text entries.
std::string value_text(const core::ParamEntry& entry, const void* member);
/// Allowed values of entry ("[0, 5]; 0 = off").
std::string range_text(const core::ParamEntry& entry);
/// "must be in [0, 5] m" / "must be one of axis, potential, nd" (the file reader's words).
std::string range_reason(const core::ParamEntry& entry);

/// Parses text (a YAML scalar: number, true/false, choice name, 0x hex) into the member
/// of entry at member; false with *reason ("expected a number, must be in ..., got 'x'")
/// and the member unchanged when it does not parse or does not fit the storage. The
/// range is NOT checked here (core::param_entry_ok does).
bool parse_value(const core::ParamEntry& entry, const std::string& text, void* member,
                 std::string* reason);

/// Every leaf of table in table order, values read from running and defaults.
std::vector<ParamInfo> describe_all(const core::ParamTable& table, const void* running,
                                    const void* defaults);

}  // namespace params
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_TEXT_HPP
