// The what-if replay of a recording: the recorded /scan_filtered through a
// NavigatorReplay, its set-points paired by scan stamp with the recorded
// /yaw_cmd of one navigator and compared (docs/RECORDING.md, "What-if replay").
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_REPLAY_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_REPLAY_HPP

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "components/cli/offline/recording.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace cli {

/// Which recorded scans the replayed navigator gets.
enum class ReplayFeed {
  kConsumed,  ///< those the recorded navigator navigated (a /yaw_cmd or /nav_telemetry of it)
  kAll,       ///< every recorded scan (a navigator that missed none)
};

struct ReplaySetup {
  core::NavigatorConfig config;   ///< valid; its method unless the recording selects another
  std::string source;             ///< navigator id (YawCommand.source)
  bool follow_selections = true;  ///< apply the recorded /nav_select (false: --method fixes it)
  ReplayFeed feed = ReplayFeed::kConsumed;
  double tolerance_rad = 0.0;  ///< [rad] |recorded - replayed| up to this agrees
};

/// One recorded scan and what happened to it.
struct ReplayRow {
  std::size_t scan_index = 0;  ///< position in /scan_filtered (log-time order), 0-based
  double stamp_s = 0.0;        ///< [s] scan stamp
  bool fed = false;            ///< given to the replayed navigator
  bool rejected = false;       ///< fed, and the navigator rejected it (no command)
  bool recorded = false;       ///< a recorded command of the source has this stamp
  float recorded_yaw = 0.0f;   ///< [rad]
  uint8_t recorded_situation = 0;
  float replayed_yaw = 0.0f;  ///< [rad] (fed and not rejected)
  uint8_t replayed_situation = 0;
  bool exact = false;      ///< recorded and replayed set-points bit-identical
  bool agrees = false;     ///< |error| <= tolerance
  double error_rad = 0.0;  ///< |recorded - replayed| (recorded, fed, not rejected)
};

/// Agreement of the commands recorded in one situation.
struct SituationAgreement {
  std::size_t paired = 0;
  std::size_t exact = 0;
  std::size_t agrees = 0;
  double max_error_rad = 0.0;
};

struct ReplayReport {
  std::string source;
  std::vector<std::string> other_sources;  ///< other navigators on /yaw_cmd
  std::vector<ReplayRow> rows;             ///< one per recorded scan
  std::size_t fed = 0;
  std::size_t not_consumed = 0;         ///< scans skipped: no sign the recorded navigator had them
  std::size_t rejected = 0;             ///< fed scans the navigator rejected
  std::size_t fed_without_command = 0;  ///< fed, no recorded command (telemetry-only, or lost)
  std::size_t commands = 0;             ///< recorded commands of the source (held copies excluded)
  std::size_t held_copies = 0;          ///< repeated commands (same stamp and sequence) ignored
  std::size_t unpaired_commands = 0;    ///< recorded commands with no recorded scan of their stamp
  std::size_t sequence_gaps = 0;        ///< jumps in the navigator's sequence: scans not recorded
  std::size_t restarts = 0;             ///< the navigator's sequence went back: it restarted
  std::size_t selections = 0;           ///< recorded /nav_select samples that changed its role
  std::size_t paired = 0;
  std::size_t exact = 0;
  std::size_t agrees = 0;
  std::size_t situation_mismatches = 0;
  double median_error_rad = 0.0;
  double max_error_rad = 0.0;
  std::optional<std::size_t> first_divergence;         ///< index into rows
  std::map<uint8_t, SituationAgreement> by_situation;  ///< by the recorded situation
};

/// The recorded /yaw_cmd sources, sorted; false with *error for undecodable bytes.
bool recorded_sources(const Recording& recording, std::vector<std::string>* sources,
                      std::string* error);

/// Replays; false with *error (one line naming the file) for a recording it cannot use.
bool replay_recording(const Recording& recording, const ReplaySetup& setup, ReplayReport* report,
                      std::string* error);

/// "free", "avoiding", ... for a YawCommand situation code ("code N" when unknown).
std::string situation_label(uint8_t code);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_REPLAY_HPP
