// `pasillo bag info|export|check|recover` over MCAP recordings (docs/RECORDING.md,
// "pasillo bag"): each reads the file through the streaming McapReader (one
// chunk in memory at a time), writes its report to `out` and one-line errors
// naming the file to `err`, and returns the process exit status.
#ifndef PASILLO_COMPONENTS_CLI_BAG_BAG_HPP
#define PASILLO_COMPONENTS_CLI_BAG_BAG_HPP

#include <ostream>
#include <string>

namespace pasillo {
namespace cli {

/// Duration, start and end, size, compression, chunks, topics (type, count,
/// rate), attachments and metadata; as text or JSON. 0, or 2 for bad input.
int run_bag_info(const std::string& path, bool json, std::ostream& out, std::ostream& err);

/// Every message of `topic` ("/scan" or "rt/scan") decoded with the generated
/// type of its schema name, one JSON object per line (jsonl) or one CSV row.
/// 0; 1 when some messages did not decode (each reported); 2 for bad input.
int run_bag_export(const std::string& path, const std::string& topic, const std::string& format,
                   std::ostream& out, std::ostream& err);

/// Structure, CRCs and index consistency: one line per problem ("FILE: offset
/// N: what") on `out`; 0 sound, 1 problems, 2 when the file cannot be opened.
int run_bag_check(const std::string& path, std::ostream& out, std::ostream& err);

/// Rewrites what a cut file holds up to its last complete chunk into `output`
/// ("" : FILE with ".recovered.mcap" for ".mcap"), valid and indexed; reports
/// what was kept and lost. 0 written; 1 the output could not be written; 2 bad input.
int run_bag_recover(const std::string& path, const std::string& output, std::ostream& out,
                    std::ostream& err);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_BAG_BAG_HPP
