// open_recording(), iso_utc().
#include "components/cli/bag/bag_open.hpp"

#include <cstdio>
#include <ctime>

#include "components/common/one_line.hpp"

namespace pasillo {
namespace cli {

bool open_recording(mcap::McapReader& reader, const std::string& path, std::ostream& err) {
  if (reader.open(path)) return true;
  err << "pasillo bag: " << one_line(reader.error()) << "\n";
  return false;
}

std::string iso_utc(uint64_t ns) {
  const std::time_t seconds = static_cast<std::time_t>(ns / 1000000000u);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char text[64];
  std::snprintf(text, sizeof(text), "%04d-%02d-%02dT%02d:%02d:%02d.%09uZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                static_cast<unsigned>(ns % 1000000000u));
  return text;
}

}  // namespace cli
}  // namespace pasillo
