// Response-time analysis of a fixed-priority task set (thesis section 5.4.2):
// the task-table parser, the worst-case work of eq. 5.2, the utilisation of
// eq. 5.7 and the exact response time by fixed-point iteration. Pure: no I/O.
#ifndef PASILLO_COMPONENTS_CLI_RTA_RTA_HPP
#define PASILLO_COMPONENTS_CLI_RTA_RTA_HPP

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace pasillo {
namespace rta {

/// A time [ns]. Table values are given in ms with at most 6 decimals, so they are exact here.
using Nanos = std::int64_t;
/// A sum or product that does not fit in Nanos (it is larger than any deadline).
constexpr Nanos kSaturated = std::numeric_limits<Nanos>::max();
/// Largest time a table may hold [ms].
constexpr std::int64_t kMaxTimeMs = 1000000;
/// Largest priority a table may hold.
constexpr std::int64_t kMaxPriority = 1000000;
/// Fixed-point steps after which the iteration gives up (only for absurd tables).
constexpr std::size_t kMaxIterations = 10000000;

/// One row of the task table.
struct Task {
  std::string name;
  std::int64_t priority = 0;  ///< higher number = higher priority (SYS/BIOS convention)
  Nanos c = 0;                ///< [ns] worst-case execution time C
  Nanos t = 0;                ///< [ns] period (or minimum inter-arrival time) T
  Nanos d = 0;                ///< [ns] relative deadline D, D <= T
  Nanos b = 0;                ///< [ns] worst-case blocking by lower-priority tasks B
  std::size_t line = 0;       ///< line of the table the task came from (1-based)
};

/// The outcome of parsing a task table.
struct ParseResult {
  bool ok = false;
  std::size_t error_line = 0;  ///< line of the error (1-based), 0 when it concerns no line
  std::string error;           ///< what is wrong, when !ok
  std::vector<Task> tasks;
};

/// Parses the CSV text of a task table: header `name,priority,C_ms,T_ms,D_ms,B_ms` (columns in
/// any order), one task per line; blank lines and lines starting with '#' are ignored.
ParseResult parse_task_table(const std::string& text);

/// Parses a time in ms ("7", "0.369", at most 6 decimals, non-negative) into ns.
/// Returns false with `why` set when the text is not such a number.
bool parse_time_ms(const std::string& text, Nanos* out, std::string* why);

/// Eq. 5.2 of the thesis: W(D_i) = sum_{j in hp(i)} ceil(D_i / T_j) C_j + C_i + B_i, the work
/// the processor may have to do within the deadline of task i [ns] (kSaturated if it overflows).
/// hp(i): the other tasks whose priority is higher than or equal to task i's.
Nanos worst_case_work(const std::vector<Task>& tasks, std::size_t i);

/// The exact response time of one task.
struct ResponseTime {
  bool meets = false;          ///< converged at R <= D
  Nanos response = 0;          ///< [ns] R when meets; the first iterate beyond D otherwise
  std::size_t iterations = 0;  ///< fixed-point steps taken
  bool gave_up = false;        ///< kMaxIterations reached without settling (not a verdict)
};

/// R = C_i + B_i + sum_{j in hp(i)} ceil(R / T_j) C_j by fixed-point iteration from
/// R0 = C_i + B_i + sum_{hp} C_j, stopping when R_{k+1} == R_k (meets iff R <= D_i) or R > D_i.
ResponseTime response_time(const std::vector<Task>& tasks, std::size_t i);

/// Eq. 5.7: U = sum_j C_j / T_j (a fraction; 0.549... for the thesis's table).
double utilisation(const std::vector<Task>& tasks);

/// A time in ms with no trailing zeros: 7369000 -> "7.369", 207000000 -> "207".
std::string format_ms(Nanos value);

}  // namespace rta
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_RTA_RTA_HPP
