// `pasillo bag recover`: mcap::recover() and its report of what was kept and lost.
#include "components/common/mcap/recover.hpp"

#include "components/cli/bag/bag.hpp"
#include "components/cli/bag/bag_open.hpp"
#include "components/common/one_line.hpp"

namespace pasillo {
namespace cli {
namespace {

std::string recovered_path(const std::string& path) {
  const std::string ext = ".mcap";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0) {
    return path.substr(0, path.size() - ext.size()) + ".recovered.mcap";
  }
  return path + ".recovered.mcap";
}

}  // namespace

int run_bag_recover(const std::string& path, const std::string& output, std::ostream& out,
                    std::ostream& err) {
  mcap::McapReader reader;
  if (!open_recording(reader, path, err)) return 2;
  const std::string target = output.empty() ? recovered_path(path) : output;
  mcap::RecoveryReport r;
  std::string error;
  if (!mcap::recover(reader, target, r, error)) {
    err << "pasillo bag: " << one_line(error) << "\n";
    return error.find(": cannot create") != std::string::npos ? 2 : 1;
  }
  const std::string name = one_line(path);
  out << name << ": " << r.input_bytes << " bytes; " << r.unreadable_bytes
      << " unreadable after the last complete record\n";
  out << "kept: " << r.chunks_kept << " of " << r.chunks_found << " chunks, " << r.messages_kept
      << " messages";
  if (!r.messages_per_topic.empty()) {
    out << " (";
    bool first = true;
    for (const auto& kv : r.messages_per_topic) {
      out << (first ? "" : ", ") << one_line(kv.first) << " " << kv.second;
      first = false;
    }
    out << ")";
  }
  out << ", " << r.attachments_kept << " attachments, " << r.metadata_kept << " metadata";
  if (r.messages_kept > 0) {
    out << "; log time " << iso_utc(r.first_log_time) << " to " << iso_utc(r.last_log_time);
  }
  out << "\n";
  out << "lost: " << r.chunks_found - r.chunks_kept << " unreadable chunks, "
      << r.messages_without_channel << " messages on undefined channels, the last "
      << r.unreadable_bytes << " bytes (an incomplete record: the cut)\n";
  for (const std::string& line : r.problems) out << "  " << line << "\n";
  out << "wrote " << one_line(target) << "\n";
  return 0;
}

}  // namespace cli
}  // namespace pasillo
