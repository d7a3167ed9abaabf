// `pasillo play`: publishes a recording's CDR bytes again with the recorded
// timing (log times, scaled by --rate), on each channel's topic (remappable),
// type and QoS (the topic table's profile, else the recorded offered QoS), so
// that the real filter, navigators and gateway run on a recorded flight.
#ifndef PASILLO_COMPONENTS_CLI_PLAY_PLAY_COMMAND_HPP
#define PASILLO_COMPONENTS_CLI_PLAY_PLAY_COMMAND_HPP

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "components/cli/commands.hpp"

namespace pasillo {
namespace cli {

/// Options of `pasillo play`.
struct PlayOptions {
  DdsOptions dds;                   ///< where to join DDS
  std::string path;                 ///< the MCAP file
  double rate = 1.0;                ///< [-] speed factor of the recorded timing
  bool loop = false;                ///< start again at the end, until SIGINT
  std::vector<std::string> topics;  ///< only these (recorded names, rt/scan or /scan)
  double start_s = 0.0;             ///< [s] skip this much of the recording's start
  std::vector<std::string> remap;   ///< FROM:=TO topic renames
  double wait_s = 2.0;  ///< [s] at most this long for every writer to match its readers first
  int min_readers = 1;  ///< readers each writer waits for (a writer cannot know how many come)
};

/// Adds `play` to app; returns the subcommand (its DDS options are the caller's to add).
CLI::App* add_play_command(CLI::App& app, PlayOptions* options);
/// Plays the file; 0 when every message was written, 1 otherwise, 2 for bad input.
int run_play(const PlayOptions& options);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_PLAY_PLAY_COMMAND_HPP
