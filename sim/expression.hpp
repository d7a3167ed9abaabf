// Arithmetic in scenario files: numbers, parameter names, + - * /, unary
// minus, parentheses and min(a,b), max(a,b), abs(a), so that geometry can
// follow randomised parameters ("-width_m / 2", "length_m - 1").
#ifndef PASILLO_SIM_EXPRESSION_HPP
#define PASILLO_SIM_EXPRESSION_HPP

#include <map>
#include <string>

namespace pasillo {
namespace sim {

/// Parameter values by name.
using Variables = std::map<std::string, double>;

/// Evaluates text; false with *error set ("unknown parameter 'w'", ...) on failure.
bool evaluate_expression(const std::string& text, const Variables& variables, double* value,
                         std::string* error);

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_EXPRESSION_HPP
