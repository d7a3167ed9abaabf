// `pasillo bag check`: McapReader::check()'s problems, one line each.
#include "components/cli/bag/bag.hpp"
#include "components/cli/bag/bag_open.hpp"
#include "components/common/one_line.hpp"

namespace pasillo {
namespace cli {

int run_bag_check(const std::string& path, std::ostream& out, std::ostream& err) {
  mcap::McapReader reader;
  if (!reader.open(path)) {
    // Missing or unreadable: bad input. Not MCAP at all: a problem of the file.
    const bool missing = reader.error().rfind(path + ": cannot open", 0) == 0;
    (missing ? err : out) << (missing ? "pasillo bag: " : "") << one_line(reader.error()) << "\n";
    return missing ? 2 : 1;
  }
  const std::vector<std::string> problems = reader.check();
  for (const std::string& line : problems) out << line << "\n";
  if (!problems.empty()) {
    err << "pasillo bag: " << one_line(path) << ": " << problems.size() << " problem"
        << (problems.size() == 1 ? "" : "s") << "\n";
    return 1;
  }
  const mcap::Statistics s = reader.scanned_statistics();
  out << one_line(path) << ": ok (" << s.message_count << " messages, " << s.chunk_count
      << " chunks, " << s.attachment_count << " attachments, " << s.metadata_count
      << " metadata; CRCs and indexes consistent)\n";
  return 0;
}

}  // namespace cli
}  // namespace pasillo
