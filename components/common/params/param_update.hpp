// A set of parameter changes checked as a whole on a copy of the running struct: every
// key known and writable, every text parsed and in range, then the table's cross-field
// rules and the struct's own validate(). Accepted only when all of it passes (never half
// applied); the reason of a refusal is one line naming the key.
#ifndef PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_UPDATE_HPP
#define PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_UPDATE_HPP

#include <functional>
#include <string>
#include <vector>

#include "core/common/params.hpp"

namespace pasillo {
namespace params {

/// Keys that cannot change while a node runs (ports, devices, sizes): a key path, or a
/// group prefix ending in '.' ("session."), and why ("" says just "read only").
struct ReadOnlyRule {
  std::string key;     ///< "transport", or "serial." for a whole group
  std::string reason;  ///< shown after "read only: " ("set by rt/nav_select"); may be empty
};

/// The rule that makes path read only, nullptr when none does.
const ReadOnlyRule* read_only_rule(const std::vector<ReadOnlyRule>& rules, const std::string& path);

/// One requested change.
struct Assignment {
  std::string key;    ///< full key path
  std::string value;  ///< text as a YAML file writes it
};

/// One key whose value changed.
struct Change {
  std::string key;        ///< full key path
  std::string old_value;  ///< before
  std::string new_value;  ///< after
};

/// What became of a set.
struct UpdateResult {
  bool accepted = false;        ///< true: *copy holds the new values
  std::string reason;           ///< one line when refused ("nd.margin_m: read only")
  std::vector<Change> changes;  ///< keys whose value changed, in request order
};

/// Applies assignments to copy (a copy of running, same table) and checks the whole:
/// unknown key, text key, parse error, out of range, a read-only key whose value would
/// change, the table's rules, then validate (the struct's validate(); may be null).
/// Refused: copy may be partly written and must be dropped.
UpdateResult apply_assignments(const core::ParamTable& table, const void* running, void* copy,
                               const std::vector<Assignment>& assignments,
                               const std::vector<ReadOnlyRule>& read_only,
                               const std::function<core::ConfigCheck(const void*)>& validate);

}  // namespace params
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_UPDATE_HPP
