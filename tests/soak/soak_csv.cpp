// Writing and reading the soak's CSV.
#include "tests/soak/soak_csv.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace pasillo {
namespace soak {

void write_row(std::FILE* out, const std::string& process, const Row& row) {
  std::fprintf(out, "%.3f,%s,%.0f,%d,%d,%.2f\n", row.t_s, process.c_str(), row.rss_kib, row.fds,
               row.threads, row.cpu_pct);
}

bool read_csv(const std::string& path, std::map<std::string, std::vector<Row>>* rows,
              std::vector<std::string>* order, std::string* error) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line) || line != kCsvHeader) {
    *error = path + ": not a soak CSV (header '" + std::string(kCsvHeader) + "')";
    return false;
  }
  for (int number = 2; std::getline(in, line); ++number) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::string name;
    Row r;
    if (!(fields >> r.t_s >> name >> r.rss_kib >> r.fds >> r.threads >> r.cpu_pct)) {
      *error = path + ":" + std::to_string(number) + ": malformed row";
      return false;
    }
    if (rows->find(name) == rows->end()) order->push_back(name);
    (*rows)[name].push_back(r);
  }
  return true;
}

}  // namespace soak
}  // namespace pasillo
