// The file names of one recording: FILE.mcap, or FILE_1.mcap, FILE_2.mcap...
// when split; a default name with the start time; never an existing file (a
// recorder restarted under the same name gets FILE-2.mcap, FILE-3.mcap...).
// And the free space where they go.
#ifndef PASILLO_COMPONENTS_CLI_RECORD_RECORDING_FILES_HPP
#define PASILLO_COMPONENTS_CLI_RECORD_RECORDING_FILES_HPP

#include <cstdint>
#include <ctime>
#include <string>

namespace pasillo {
namespace cli {

class RecordingFiles {
 public:
  /// `output`: "" (pasillo_YYYYMMDD-HHMMSS in the current folder), an existing folder
  /// (that name inside it) or a file name (".mcap" optional); `split`: numbered parts.
  RecordingFiles(const std::string& output, bool split, std::time_t start);

  /// The next file to write: one that does not exist yet.
  std::string next();
  /// The folder the files go to.
  const std::string& folder() const { return folder_; }
  /// The name without part number and ".mcap" (after any restart suffix).
  const std::string& base() const { return base_; }

 private:
  std::string candidate(int part) const;
  std::string folder_;
  std::string base_;
  bool split_;
  int part_ = 0;
};

/// Free space for an unprivileged writer on the file system of `path`; -1 when unknown [MB].
double free_megabytes(const std::string& path);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_RECORD_RECORDING_FILES_HPP
