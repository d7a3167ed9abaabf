// What the bag commands share: opening a recording with one-line errors
// (missing file, not MCAP) and times as ISO 8601 UTC. (Topic names in either form,
// "/scan" or "rt/scan", are dds::recorded_topic_name's, recorded_message.hpp.)
#ifndef PASILLO_COMPONENTS_CLI_BAG_BAG_OPEN_HPP
#define PASILLO_COMPONENTS_CLI_BAG_BAG_OPEN_HPP

#include <cstdint>
#include <ostream>
#include <string>

#include "components/common/mcap/reader.hpp"

namespace pasillo {
namespace cli {

/// Opens `path`; false after writing "pasillo bag: <reader's error>" to `err`.
bool open_recording(mcap::McapReader& reader, const std::string& path, std::ostream& err);

/// "2026-12-22T05:58:59.123456789Z" for a time in ns since the epoch.
std::string iso_utc(uint64_t ns);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_BAG_BAG_OPEN_HPP
