// Recovery of a cut MCAP file (a recorder killed with -9, a power loss): every
// message, attachment and metadata record the linear scan can read (the complete
// chunks before the cut; chunks whose CRC or decompression fails are left out)
// rewritten by McapWriter into a new file that is valid, indexed and summarised,
// with a report of what was kept and what was lost.
#ifndef PASILLO_COMPONENTS_COMMON_MCAP_RECOVER_HPP
#define PASILLO_COMPONENTS_COMMON_MCAP_RECOVER_HPP

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "components/common/mcap/reader.hpp"

namespace pasillo {
namespace mcap {

struct RecoveryReport {
  uint64_t input_bytes = 0;
  uint64_t unreadable_bytes = 0;  ///< after the last complete record (the cut)
  uint64_t chunks_found = 0;      ///< Chunk records met by the scan
  uint64_t chunks_kept = 0;       ///< of which read (CRC and decompression good)
  uint64_t messages_kept = 0;
  uint64_t messages_without_channel = 0;  ///< on a channel the file never defined: left out
  uint64_t attachments_kept = 0;
  uint64_t metadata_kept = 0;
  uint64_t first_log_time = 0;  ///< [ns] of the messages kept
  uint64_t last_log_time = 0;   ///< [ns]
  std::map<std::string, uint64_t> messages_per_topic;
  std::vector<std::string> problems;  ///< what the scan met, one line each
};

/// Rewrites what `reader`'s linear scan can read into `out_path` (never an
/// existing file), with the compression of the input's first chunk and chunks of
/// about the input's size. False with `error` (one line) when the output cannot be written.
bool recover(McapReader& reader, const std::string& out_path, RecoveryReport& report,
             std::string& error);

}  // namespace mcap
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_MCAP_RECOVER_HPP
