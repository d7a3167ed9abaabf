// Recursive-descent evaluator: expr = term {(+|-) term}, term = unary {(*|/) unary},
// unary = -unary | primary, primary = number | name | name(args) | (expr).
#include "sim/expression.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace pasillo {
namespace sim {

namespace {

class Parser {
 public:
  Parser(const std::string& text, const Variables& variables) : s_(text), vars_(variables) {}

  double parse() {
    const double v = expr();
    skip();
    if (i_ != s_.size()) throw std::runtime_error("unexpected '" + s_.substr(i_) + "'");
    return v;
  }

 private:
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  double expr() {
    double v = term();
    for (;;) {
      if (eat('+'))
        v += term();
      else if (eat('-'))
        v -= term();
      else
        return v;
    }
  }
  double term() {
    double v = unary();
    for (;;) {
      if (eat('*')) {
        v *= unary();
      } else if (eat('/')) {
        const double d = unary();
        if (d == 0.0) throw std::runtime_error("division by zero");
        v /= d;
      } else {
        return v;
      }
    }
  }
  double unary() {
    if (eat('-')) return -unary();
    if (eat('+')) return unary();
    return primary();
  }
  double primary() {
    skip();
    if (eat('(')) {
      const double v = expr();
      if (!eat(')')) throw std::runtime_error("missing ')'");
      return v;
    }
    if (i_ >= s_.size()) throw std::runtime_error("expression ends early");
    const char c = s_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = s_.c_str() + i_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin) throw std::runtime_error("bad number");
      i_ += static_cast<size_t>(end - begin);
      return v;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const size_t start = i_;
      while (i_ < s_.size() &&
             (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) {
        ++i_;
      }
      const std::string name = s_.substr(start, i_ - start);
      if (eat('(')) return call(name);
      const auto it = vars_.find(name);
      if (it == vars_.end()) throw std::runtime_error("unknown parameter '" + name + "'");
      return it->second;
    }
    throw std::runtime_error(std::string("unexpected '") + c + "'");
  }
  double call(const std::string& name) {
    std::vector<double> args;
    if (!eat(')')) {
      do {
        args.push_back(expr());
      } while (eat(','));
      if (!eat(')')) throw std::runtime_error("missing ')' after arguments of " + name);
    }
    if ((name == "min" || name == "max") && args.size() == 2) {
      return name == "min" ? std::min(args[0], args[1]) : std::max(args[0], args[1]);
    }
    if (name == "abs" && args.size() == 1) return std::fabs(args[0]);
    throw std::runtime_error("unknown function '" + name + "' (min(a,b), max(a,b), abs(a))");
  }

  const std::string& s_;
  const Variables& vars_;
  size_t i_ = 0;
};

}  // namespace

bool evaluate_expression(const std::string& text, const Variables& variables, double* value,
                         std::string* error) {
  try {
    const double v = Parser(text, variables).parse();
    if (!std::isfinite(v)) throw std::runtime_error("not a finite number");
    *value = v;
    return true;
  } catch (const std::exception& e) {
    if (error != nullptr) *error = e.what();
    return false;
  }
}

}  // namespace sim
}  // namespace pasillo
