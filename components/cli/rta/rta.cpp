// Response-time analysis (thesis section 5.4.2): task-table parsing, eq. 5.2, eq. 5.7 and the
// exact fixed-point response time, in exact integer nanoseconds.
#include "components/cli/rta/rta.hpp"

#include <cctype>
#include <cstdio>
#include <map>
#include <set>

namespace pasillo {
namespace rta {
namespace {

constexpr Nanos kNanosPerMs = 1000000;
constexpr int kMaxDecimals = 6;

const char* const kColumns[] = {"name", "priority", "C_ms", "T_ms", "D_ms", "B_ms"};
constexpr std::size_t kColumnCount = sizeof(kColumns) / sizeof(kColumns[0]);

std::string trim(const std::string& text) {
  std::size_t begin = 0;
  std::size_t end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin])) != 0) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1])) != 0) --end;
  return text.substr(begin, end - begin);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string::npos) {
      fields.push_back(trim(line.substr(start)));
      return fields;
    }
    fields.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

Nanos saturating_add(Nanos a, Nanos b) {
  Nanos sum = 0;
  return __builtin_add_overflow(a, b, &sum) ? kSaturated : sum;
}

Nanos saturating_mul(Nanos a, Nanos b) {
  Nanos product = 0;
  return __builtin_mul_overflow(a, b, &product) ? kSaturated : product;
}

// ceil(a / b) for a >= 0, b > 0.
Nanos ceil_div(Nanos a, Nanos b) {
  return a / b + (a % b != 0 ? 1 : 0);
}

bool interferes(const std::vector<Task>& tasks, std::size_t j, std::size_t i) {
  return j != i && tasks[j].priority >= tasks[i].priority;
}

bool parse_priority(const std::string& text, std::int64_t* out, std::string* why) {
  if (text.empty()) {
    *why = "is empty";
    return false;
  }
  std::size_t k = 0;
  if (text[0] == '-' || text[0] == '+') k = 1;
  if (k == text.size()) {
    *why = "is not an integer";
    return false;
  }
  std::int64_t value = 0;
  for (; k < text.size(); ++k) {
    if (std::isdigit(static_cast<unsigned char>(text[k])) == 0) {
      *why = "is not an integer";
      return false;
    }
    value = value * 10 + (text[k] - '0');
    if (value > kMaxPriority) {
      *why = "is too large (at most " + std::to_string(kMaxPriority) + ")";
      return false;
    }
  }
  if (text[0] == '-' && value != 0) {
    *why = "is negative";
    return false;
  }
  *out = value;
  return true;
}

}  // namespace

bool parse_time_ms(const std::string& text, Nanos* out, std::string* why) {
  if (text.empty()) {
    *why = "is empty";
    return false;
  }
  std::size_t k = 0;
  bool negative = false;
  if (text[0] == '-' || text[0] == '+') {
    negative = text[0] == '-';
    k = 1;
  }
  Nanos whole = 0;
  Nanos fraction = 0;
  int decimals = 0;
  bool seen_digit = false;
  bool seen_point = false;
  for (; k < text.size(); ++k) {
    const char ch = text[k];
    if (ch == '.' && !seen_point) {
      seen_point = true;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(ch)) == 0) {
      *why = "is not a number";
      return false;
    }
    seen_digit = true;
    const int digit = ch - '0';
    if (!seen_point) {
      whole = whole * 10 + digit;
      if (whole > kMaxTimeMs) {
        *why = "is too large (at most " + std::to_string(kMaxTimeMs) + " ms)";
        return false;
      }
    } else if (decimals < kMaxDecimals) {
      fraction = fraction * 10 + digit;
      ++decimals;
    } else if (digit != 0) {
      *why = "has more than 6 decimals (finer than 1 ns)";
      return false;
    }
  }
  if (!seen_digit) {
    *why = "is not a number";
    return false;
  }
  for (; decimals < kMaxDecimals; ++decimals) fraction *= 10;
  const Nanos value = whole * kNanosPerMs + fraction;
  if (negative && value != 0) {
    *why = "is negative";
    return false;
  }
  if (value > kMaxTimeMs * kNanosPerMs) {
    *why = "is too large (at most " + std::to_string(kMaxTimeMs) + " ms)";
    return false;
  }
  *out = value;
  return true;
}

ParseResult parse_task_table(const std::string& text) {
  ParseResult result;
  auto fail = [&result](std::size_t line, const std::string& why) {
    result.ok = false;
    result.error_line = line;
    result.error = why;
    result.tasks.clear();
    return result;
  };

  std::size_t column_of[kColumnCount] = {};
  bool have_header = false;
  std::size_t header_fields = 0;
  std::size_t header_line = 0;
  std::set<std::string> names;

  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = trim(text.substr(start, end - start));
    start = end + 1;
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = split_fields(line);

    if (!have_header) {
      std::map<std::string, std::size_t> index;
      for (std::size_t f = 0; f < fields.size(); ++f) {
        if (index.count(fields[f]) != 0) {
          return fail(line_number, "header: column '" + fields[f] + "' appears twice");
        }
        index[fields[f]] = f;
      }
      for (std::size_t c = 0; c < kColumnCount; ++c) {
        const auto found = index.find(kColumns[c]);
        if (found == index.end()) {
          return fail(line_number, std::string("header: missing column '") + kColumns[c] +
                                       "' (expected name,priority,C_ms,T_ms,D_ms,B_ms)");
        }
        column_of[c] = found->second;
        index.erase(found);
      }
      if (!index.empty()) {
        return fail(line_number, "header: unknown column '" + index.begin()->first + "'");
      }
      have_header = true;
      header_fields = fields.size();
      header_line = line_number;
      continue;
    }

    if (fields.size() != header_fields) {
      return fail(line_number, std::to_string(fields.size()) + " fields, the header has " +
                                   std::to_string(header_fields));
    }
    Task task;
    task.line = line_number;
    task.name = fields[column_of[0]];
    if (task.name.empty()) return fail(line_number, "name is empty");
    if (!names.insert(task.name).second) {
      return fail(line_number, "duplicate task name '" + task.name + "'");
    }
    std::string why;
    if (!parse_priority(fields[column_of[1]], &task.priority, &why)) {
      return fail(line_number, "priority '" + fields[column_of[1]] + "' " + why);
    }
    Nanos* const times[] = {&task.c, &task.t, &task.d, &task.b};
    for (std::size_t c = 2; c < kColumnCount; ++c) {
      const std::string& field = fields[column_of[c]];
      if (!parse_time_ms(field, times[c - 2], &why)) {
        return fail(line_number, std::string(kColumns[c]) + " '" + field + "' " + why);
      }
    }
    if (task.c == 0) return fail(line_number, "C_ms must be > 0");
    if (task.t == 0) return fail(line_number, "T_ms must be > 0");
    if (task.d == 0) return fail(line_number, "D_ms must be > 0");
    if (task.d > task.t) {
      return fail(line_number, "D_ms " + format_ms(task.d) + " > T_ms " + format_ms(task.t) +
                                   " (the analysis assumes D <= T)");
    }
    result.tasks.push_back(task);
  }
  if (!have_header)
    return fail(line_number, "no header (expected name,priority,C_ms,T_ms,D_ms,B_ms)");
  if (result.tasks.empty()) return fail(header_line, "empty table: no task after the header");
  result.ok = true;
  return result;
}

Nanos worst_case_work(const std::vector<Task>& tasks, std::size_t i) {
  const Task& task = tasks[i];
  Nanos work = saturating_add(task.c, task.b);
  for (std::size_t j = 0; j < tasks.size(); ++j) {
    if (!interferes(tasks, j, i)) continue;
    work = saturating_add(work, saturating_mul(ceil_div(task.d, tasks[j].t), tasks[j].c));
  }
  return work;
}

ResponseTime response_time(const std::vector<Task>& tasks, std::size_t i) {
  const Task& task = tasks[i];
  ResponseTime result;
  Nanos response = saturating_add(task.c, task.b);
  for (std::size_t j = 0; j < tasks.size(); ++j) {
    if (interferes(tasks, j, i)) response = saturating_add(response, tasks[j].c);
  }
  while (response <= task.d) {
    if (result.iterations == kMaxIterations) {
      result.gave_up = true;
      result.response = response;
      return result;
    }
    ++result.iterations;
    Nanos next = saturating_add(task.c, task.b);
    for (std::size_t j = 0; j < tasks.size(); ++j) {
      if (!interferes(tasks, j, i)) continue;
      next = saturating_add(next, saturating_mul(ceil_div(response, tasks[j].t), tasks[j].c));
    }
    if (next == response) {
      result.meets = true;
      result.response = response;
      return result;
    }
    response = next;
  }
  result.response = response;
  return result;
}

double utilisation(const std::vector<Task>& tasks) {
  double sum = 0.0;
  for (const Task& task : tasks) sum += static_cast<double>(task.c) / static_cast<double>(task.t);
  return sum;
}

std::string format_ms(Nanos value) {
  if (value == kSaturated) return "overflow";
  char text[48];
  std::snprintf(text, sizeof(text), "%lld.%06lld", static_cast<long long>(value / kNanosPerMs),
                static_cast<long long>(value % kNanosPerMs));
  std::string out(text);
  while (!out.empty() && out.back() == '0') out.pop_back();
  if (!out.empty() && out.back() == '.') out.pop_back();
  return out;
}

}  // namespace rta
}  // namespace pasillo
