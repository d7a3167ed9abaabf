// `pasillo record`: records DDS topics as they are discovered into MCAP files
// (ROS 2 profile: the serialised CDR as received, .msg schemas generated from
// idl/, the writers' offered QoS), split by size or duration, with a per-topic
// account of what was received and what could not be kept (docs/RECORDING.md).
#ifndef PASILLO_COMPONENTS_CLI_RECORD_RECORD_COMMAND_HPP
#define PASILLO_COMPONENTS_CLI_RECORD_RECORD_COMMAND_HPP

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "components/cli/commands.hpp"

namespace pasillo {
namespace cli {

/// Exit status of `pasillo record` stopped by the free-space floor (a one-line message).
constexpr int kExitDiskFloor = 3;

/// Options of `pasillo record`.
struct RecordOptions {
  DdsOptions dds;                    ///< where to join DDS
  std::string output;                ///< file, folder or "" (default name with the time)
  std::vector<std::string> topics;   ///< topics to record ("rt/scan" or "/scan")
  bool all = false;                  ///< every topic, also those that start later
  std::vector<std::string> exclude;  ///< topics left out
  std::vector<std::string> attach;   ///< files stored as attachments: PATH or NAME=PATH
  std::string compression = "zstd";  ///< zstd | lz4 | none
  double split_size_mb = 0.0;        ///< [MB] start a new file past this size, 0 = never
  double split_duration_s = 0.0;     ///< [s] start a new file after this long, 0 = never
  double min_free_mb = 100.0;        ///< [MB] stop when less is free, 0 = never
  double flush_s = 1.0;              ///< [s] end a chunk and hand it to the kernel this often
  double duration_s = 0.0;           ///< [s] stop after this long, 0 = until SIGINT/SIGTERM
};

/// Adds `record` to app; returns the subcommand (its DDS options are the caller's to add).
CLI::App* add_record_command(CLI::App& app, RecordOptions* options);
/// Records until SIGINT/SIGTERM, --duration-s or the disk floor; 0 after a clean stop,
/// kExitDiskFloor on the floor, 1 on a write error, 2 for bad options or DDS set-up.
int run_record(const RecordOptions& options);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_RECORD_RECORD_COMMAND_HPP
