// The soak's samples as CSV, one row per process per second:
// t_s,process,rss_kib,fds,threads,cpu_pct. Written as the run goes (a run that
// dies keeps what it sampled) and read back for the judgment and the plot,
// so the soak holds no growing history itself.
#ifndef PASILLO_TESTS_SOAK_SOAK_CSV_HPP
#define PASILLO_TESTS_SOAK_SOAK_CSV_HPP

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "tests/soak/soak_judge.hpp"

namespace pasillo {
namespace soak {

constexpr const char* kCsvHeader = "t_s,process,rss_kib,fds,threads,cpu_pct";

/// Appends one row to an open file.
void write_row(std::FILE* out, const std::string& process, const Row& row);

/// The rows of a soak CSV per process, and the processes in order of first appearance;
/// false with *error when the file cannot be read or a row is malformed.
bool read_csv(const std::string& path, std::map<std::string, std::vector<Row>>* rows,
              std::vector<std::string>* order, std::string* error);

}  // namespace soak
}  // namespace pasillo

#endif  // PASILLO_TESTS_SOAK_SOAK_CSV_HPP
