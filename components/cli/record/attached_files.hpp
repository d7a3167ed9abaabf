// The files `pasillo record --attach` stores in each recording as MCAP
// Attachment records (the components' configuration as flown): read once at
// start, so every part of a split recording carries the same bytes.
#ifndef PASILLO_COMPONENTS_CLI_RECORD_ATTACHED_FILES_HPP
#define PASILLO_COMPONENTS_CLI_RECORD_ATTACHED_FILES_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "components/common/mcap/records.hpp"

namespace pasillo {
namespace cli {

/// One file to attach.
struct AttachedFile {
  std::string name;             ///< the attachment's name: NAME of NAME=PATH, else PATH's base name
  std::string media_type;       ///< from the extension: application/yaml for .yaml/.yml
  std::string path;             ///< where it was read
  uint64_t create_time_ns = 0;  ///< the file's modification time [ns since the epoch]
  mcap::Bytes data;
};

/// The media type an attachment of this name gets (application/octet-stream when unknown).
std::string attachment_media_type(const std::string& name);

/// Reads every "PATH" or "NAME=PATH"; false with *error (one line naming the
/// file) for a file that cannot be read or a name given twice.
bool read_attached_files(const std::vector<std::string>& specs, std::vector<AttachedFile>* out,
                         std::string* error);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_RECORD_ATTACHED_FILES_HPP
