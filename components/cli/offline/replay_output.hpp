// What `pasillo nav replay` prints: a readable summary, one JSON object, or one
// CSV row per recorded scan; and the picture's data.
#ifndef PASILLO_COMPONENTS_CLI_OFFLINE_REPLAY_OUTPUT_HPP
#define PASILLO_COMPONENTS_CLI_OFFLINE_REPLAY_OUTPUT_HPP

#include <cstdio>
#include <string>

#include "components/cli/offline/replay.hpp"
#include "components/cli/offline/yaw_plot.hpp"

namespace pasillo {
namespace cli {

/// What the report does not hold: the file, the configuration's origin, the options.
struct ReplayContext {
  std::string path;
  std::string config_origin;
  std::string method;         ///< the starting method's name
  bool method_fixed = false;  ///< --method: recorded selections ignored
  std::string feed;
  double tolerance_rad = 0.0;
};

void print_replay_summary(std::FILE* out, const ReplayContext& context, const ReplayReport& r);
std::string replay_json(const ReplayContext& context, const ReplayReport& r);
/// Header `scan,stamp_s,fed,rejected,recorded_yaw_rad,replayed_yaw_rad,error_rad,
/// recorded_situation,replayed_situation,agrees,exact`; yaws with 9 significant digits.
void print_replay_csv(std::FILE* out, const ReplayReport& r);
YawPlot replay_plot(const ReplayContext& context, const ReplayReport& r);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_OFFLINE_REPLAY_OUTPUT_HPP
