// Command-line value checks shared by the programs (CLI11 validators) whose error
// is the one short line a user can act on: CLI11's NonNegativeNumber and
// PositiveNumber print DBL_MAX in full ("not in range 0.000000 to 1797693...")
// and CLI11 2.1 reads "-1" into a 64-bit unsigned option as 18446744073709551615.
#ifndef PASILLO_COMPONENTS_COMMON_CLI_CHECKS_HPP
#define PASILLO_COMPONENTS_COMMON_CLI_CHECKS_HPP

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace pasillo {
namespace cli_checks {

namespace detail {
// The number in text and whether all of it was a finite number.
inline bool finite_number(const std::string& text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return !text.empty() && end != nullptr && *end == '\0' && std::isfinite(*value);
}
}  // namespace detail

/// A finite number >= 0: "expected a number >= 0, got 'X'".
inline CLI::Validator non_negative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (detail::finite_number(text, &v) && v >= 0.0) return "";
        return "expected a number >= 0, got '" + text + "'";
      },
      "NONNEGATIVE");
}

/// A finite number > 0: "expected a number > 0, got 'X'".
inline CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (detail::finite_number(text, &v) && v > 0.0) return "";
        return "expected a number > 0, got '" + text + "'";
      },
      "POSITIVE");
}

/// A decimal integer >= 0 for a 64-bit unsigned option: "expected an integer >= 0, got '-1'".
inline CLI::Validator unsigned_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        return digits ? "" : "expected an integer >= 0, got '" + text + "'";
      },
      "UINT");
}

}  // namespace cli_checks
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_CLI_CHECKS_HPP
