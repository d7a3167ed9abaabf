// Whole-set validation of parameter changes (see param_update.hpp).
#include "components/common/params/param_update.hpp"

#include <cstring>
#include <set>

#include "components/common/params/param_text.hpp"

namespace pasillo {
namespace params {
namespace {

UpdateResult refused(const std::string& key, const std::string& why) {
  UpdateResult r;
  r.reason = key.empty() ? why : key + ": " + why;
  return r;
}

std::string check_text(const core::ConfigCheck& check) {
  return std::string(check.field) + ": " + check.reason;
}

}  // namespace

const ReadOnlyRule* read_only_rule(const std::vector<ReadOnlyRule>& rules,
                                   const std::string& path) {
  for (const ReadOnlyRule& rule : rules) {
    const bool group = !rule.key.empty() && rule.key.back() == '.';
    if (group ? path.rfind(rule.key, 0) == 0 : path == rule.key) return &rule;
  }
  return nullptr;
}

UpdateResult apply_assignments(const core::ParamTable& table, const void* running, void* copy,
                               const std::vector<Assignment>& assignments,
                               const std::vector<ReadOnlyRule>& read_only,
                               const std::function<core::ConfigCheck(const void*)>& validate) {
  if (assignments.empty()) return refused("", "no key to set");
  const auto* before = static_cast<const uint8_t*>(running);
  auto* after = static_cast<uint8_t*>(copy);
  std::set<std::string> seen;
  UpdateResult result;
  for (const Assignment& a : assignments) {
    if (!seen.insert(a.key).second) return refused(a.key, "given twice");
    size_t offset = 0;
    const core::ParamEntry* e = core::param_find(table, a.key.c_str(), &offset);
    if (e == nullptr) return refused(a.key, "unknown key");
    if (e->type == core::ParamType::kText) return refused(a.key, "read only: a text key");
    std::string reason;
    if (!parse_value(*e, a.value, after + offset, &reason)) return refused(a.key, reason);
    char why[core::kConfigReasonCapacity];
    if (!core::param_entry_ok(*e, after + offset, why, sizeof why)) {
      return refused(a.key, std::string(why) + ", got '" + a.value + "'");
    }
    const std::string old_value = value_text(*e, before + offset);
    const std::string new_value = value_text(*e, after + offset);
    if (std::memcmp(before + offset, after + offset, e->size) == 0) continue;  // no change
    if (const ReadOnlyRule* rule = read_only_rule(read_only, a.key)) {
      return refused(a.key, rule->reason.empty() ? "read only" : "read only: " + rule->reason);
    }
    result.changes.push_back(Change{a.key, old_value, new_value});
  }
  const core::ConfigCheck rules = core::params_check(table, copy);
  if (!rules.is_ok()) return refused("", "refused as a whole: " + check_text(rules));
  if (validate) {
    const core::ConfigCheck check = validate(copy);
    if (!check.is_ok()) return refused("", "refused as a whole: " + check_text(check));
  }
  result.accepted = true;
  return result;
}

}  // namespace params
}  // namespace pasillo
