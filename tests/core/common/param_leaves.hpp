// Test helper: every leaf of a parameter table with its full key path and offset,
// collected through core::params_visit.
#ifndef PASILLO_TESTS_CORE_COMMON_PARAM_LEAVES_HPP
#define PASILLO_TESTS_CORE_COMMON_PARAM_LEAVES_HPP

#include <cstddef>
#include <string>
#include <vector>

#include "core/common/params.hpp"

namespace pasillo {
namespace test {

/// One parameter of a table, as params_visit reports it.
struct Leaf {
  std::string path;               ///< full key path ("nd.margin_m")
  const core::ParamEntry* entry;  ///< its entry
  size_t offset;                  ///< offset of the member in the table's struct [bytes]
};

/// Every leaf of `table`, in visiting order.
inline std::vector<Leaf> leaves(const core::ParamTable& table) {
  std::vector<Leaf> out;
  core::params_visit(
      table,
      [](const char* path, const core::ParamEntry& e, size_t offset, void* context) {
        static_cast<std::vector<Leaf>*>(context)->push_back(Leaf{path, &e, offset});
      },
      &out);
  return out;
}

}  // namespace test
}  // namespace pasillo

#endif  // PASILLO_TESTS_CORE_COMMON_PARAM_LEAVES_HPP
