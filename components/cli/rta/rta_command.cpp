// `pasillo rta TABLE.csv`: reads a task table, runs the response-time analysis of rta.hpp and
// prints it as a readable table, JSON or CSV. Exit 0 all tasks meet, 1 some miss, 2 bad input.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "components/cli/commands.hpp"
#include "components/cli/rta/rta.hpp"

namespace pasillo {
namespace cli {
namespace {

struct TaskVerdict {
  rta::Nanos work = 0;
  bool work_meets = false;
  rta::ResponseTime response;
};

std::string yes_no(bool value) {
  return value ? "yes" : "no";
}

std::string response_text(const rta::ResponseTime& response) {
  return response.meets ? rta::format_ms(response.response) : "miss";
}

// A time as a JSON number of ms (exact to the printed decimals), null when it overflowed.
nlohmann::json ms_json(rta::Nanos value) {
  if (value == rta::kSaturated) return nullptr;
  return std::stod(rta::format_ms(value));
}

void print_table(const std::string& path, const std::vector<rta::Task>& tasks,
                 const std::vector<TaskVerdict>& verdicts, double u, bool all_meet) {
  std::printf("%s: %zu tasks, U = sum C/T = %.3f %%\n", path.c_str(), tasks.size(), u * 100.0);
  std::printf("%-16s %8s %10s %10s %10s %10s %12s %5s %12s %5s\n", "task", "priority", "C_ms",
              "T_ms", "D_ms", "B_ms", "W_ms(5.2)", "W<D", "R_ms", "R<=D");
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const rta::Task& t = tasks[i];
    const TaskVerdict& v = verdicts[i];
    std::printf("%-16s %8lld %10s %10s %10s %10s %12s %5s %12s %5s\n", t.name.c_str(),
                static_cast<long long>(t.priority), rta::format_ms(t.c).c_str(),
                rta::format_ms(t.t).c_str(), rta::format_ms(t.d).c_str(),
                rta::format_ms(t.b).c_str(), rta::format_ms(v.work).c_str(),
                yes_no(v.work_meets).c_str(), response_text(v.response).c_str(),
                yes_no(v.response.meets).c_str());
  }
  std::printf("%s\n",
              all_meet ? "all tasks meet their deadlines" : "some tasks miss their deadlines");
}

void print_csv(const std::vector<rta::Task>& tasks, const std::vector<TaskVerdict>& verdicts) {
  std::printf("name,priority,C_ms,T_ms,D_ms,B_ms,W_ms,W_meets,R_ms,R_meets,iterations\n");
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const rta::Task& t = tasks[i];
    const TaskVerdict& v = verdicts[i];
    std::printf("%s,%lld,%s,%s,%s,%s,%s,%d,%s,%d,%zu\n", t.name.c_str(),
                static_cast<long long>(t.priority), rta::format_ms(t.c).c_str(),
                rta::format_ms(t.t).c_str(), rta::format_ms(t.d).c_str(),
                rta::format_ms(t.b).c_str(), rta::format_ms(v.work).c_str(), v.work_meets ? 1 : 0,
                response_text(v.response).c_str(), v.response.meets ? 1 : 0, v.response.iterations);
  }
}

void print_json(const std::string& path, const std::vector<rta::Task>& tasks,
                const std::vector<TaskVerdict>& verdicts, double u, bool all_meet) {
  nlohmann::json out;
  out["file"] = path;
  out["utilisation"] = u;
  out["all_meet"] = all_meet;
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const rta::Task& t = tasks[i];
    const TaskVerdict& v = verdicts[i];
    rows.push_back({{"name", t.name},
                    {"priority", t.priority},
                    {"C_ms", ms_json(t.c)},
                    {"T_ms", ms_json(t.t)},
                    {"D_ms", ms_json(t.d)},
                    {"B_ms", ms_json(t.b)},
                    {"W_ms", ms_json(v.work)},
                    {"W_meets", v.work_meets},
                    {"R_ms", v.response.meets ? ms_json(v.response.response) : nullptr},
                    {"R_meets", v.response.meets},
                    {"iterations", v.response.iterations}});
  }
  out["tasks"] = rows;
  std::printf("%s\n", out.dump().c_str());
}

}  // namespace

int run_rta(const RtaOptions& options) {
  std::ifstream file(options.path, std::ios::binary);
  if (!file) {
    std::fprintf(stderr, "pasillo rta: %s: cannot open the file\n", options.path.c_str());
    return kExitBadInput;
  }
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const rta::ParseResult table = rta::parse_task_table(text);
  if (!table.ok) {
    std::fprintf(stderr, "pasillo rta: %s:%zu: %s\n", options.path.c_str(), table.error_line,
                 table.error.c_str());
    return kExitBadInput;
  }

  std::vector<TaskVerdict> verdicts(table.tasks.size());
  bool all_meet = true;
  for (std::size_t i = 0; i < table.tasks.size(); ++i) {
    TaskVerdict& v = verdicts[i];
    v.work = rta::worst_case_work(table.tasks, i);
    v.work_meets = v.work < table.tasks[i].d;  // eq. 5.2 is a strict inequality
    v.response = rta::response_time(table.tasks, i);
    if (v.response.gave_up) {
      std::fprintf(stderr,
                   "pasillo rta: %s:%zu: task '%s': the iteration did not settle in %zu steps "
                   "(periods far shorter than the deadline)\n",
                   options.path.c_str(), table.tasks[i].line, table.tasks[i].name.c_str(),
                   rta::kMaxIterations);
      return kExitBadInput;
    }
    all_meet = all_meet && v.response.meets;
  }
  const double u = rta::utilisation(table.tasks);

  if (options.format == "json") {
    print_json(options.path, table.tasks, verdicts, u, all_meet);
  } else if (options.format == "csv") {
    print_csv(table.tasks, verdicts);
  } else {
    print_table(options.path, table.tasks, verdicts, u, all_meet);
  }
  return all_meet ? 0 : 1;
}

}  // namespace cli
}  // namespace pasillo
