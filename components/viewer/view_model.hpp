// What the viewer draws: the latest sample of every topic it follows, the
// potential grid to show (the navigator's or the viewer's own), the simulated
// trajectory and the viewer's own rates. Plain data: rendering needs no DDS.
#ifndef PASILLO_COMPONENTS_VIEWER_VIEW_MODEL_HPP
#define PASILLO_COMPONENTS_VIEWER_VIEW_MODEL_HPP

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "components/common/diagnostics/diagnostics_table.hpp"
#include "pasillo/msg/FirmwareTelemetry.h"
#include "pasillo/msg/LaserState.h"
#include "pasillo/msg/LinkStatus.h"
#include "pasillo/msg/NavTelemetry.h"
#include "pasillo/msg/SimState.h"
#include "pasillo/msg/SimWorld.h"
#include "pasillo/msg/YawCommand.h"
#include "sensor_msgs/msg/LaserScan.h"

namespace pasillo {
namespace viewer {

/// Where the potential grid on screen comes from.
enum class GridOrigin : uint8_t {
  kNone = 0,       ///< no grid to show
  kNavigator = 1,  ///< NavTelemetry.grid (pasillo-navigator --grid-every N)
  kViewer = 2,     ///< evaluated by the viewer with the core and the navigator's config
};

/// A potential grid in the robot frame: cell (row, col) has centre
/// (x_min_m + (col + 0.5) cell_m, y_min_m + (row + 0.5) cell_m), stored at row * cols + col.
struct FieldGrid {
  GridOrigin origin = GridOrigin::kNone;  ///< who computed it
  uint16_t rows = 0;                      ///< [cells] along y
  uint16_t cols = 0;                      ///< [cells] along x
  float x_min_m = 0.0f;                   ///< [m] left edge
  float y_min_m = 0.0f;                   ///< [m] lower edge
  float cell_m = 0.0f;                    ///< [m] cell side
  std::vector<float> values;              ///< [-] potential U, rows * cols

  /// True when there is nothing to draw (no cells or a size mismatch).
  bool empty() const {
    return rows == 0 || cols == 0 || !(cell_m > 0.0f) ||
           values.size() != static_cast<size_t>(rows) * cols;
  }
};

/// A position in the simulated world frame [m].
struct WorldPoint {
  double x_m;
  double y_m;
};

/// The viewer's own figures, shown in the status panel.
struct ViewStats {
  uint64_t scans_received = 0;      ///< rt/scan_filtered samples received [samples]
  uint64_t telemetry_received = 0;  ///< rt/nav_telemetry samples received [samples]
  uint64_t frames_rendered = 0;     ///< frames drawn so far [frames]
  double scan_rate_hz = 0.0;        ///< [Hz] scans received per second, last second
  double render_fps = 0.0;          ///< [Hz] frames drawn per second, last second
  double render_ms = 0.0;           ///< [ms] time to draw the previous frame
};

/// Time since the last sample of the periodic topics, when the frame was drawn; < 0 when
/// unknown (never received, or a model built without a clock) [s].
struct SampleAges {
  double scan_s = -1.0;       ///< rt/scan_filtered
  double telemetry_s = -1.0;  ///< rt/nav_telemetry (the shown navigator's)
  double yaw_s = -1.0;        ///< rt/yaw_cmd
  double firmware_s = -1.0;   ///< rt/firmware_telemetry
  double link_s = -1.0;       ///< rt/link_status
  double sim_s = -1.0;        ///< rt/sim_state
};

/// Where the playback of a recording stands (pasillo-viewer --bag), for the status panel.
struct Playback {
  double position_s = 0.0;  ///< [s] from the recording's first message
  double duration_s = 0.0;  ///< [s] from the first message to the last
  double rate = 1.0;        ///< [-] recorded seconds played per second
  bool paused = false;
  bool ended = false;     ///< at the last message, not looping
  uint64_t messages = 0;  ///< messages applied so far
  uint64_t total = 0;     ///< drawable messages in the recording
};

/// One navigator parameter as the viewer shows it (from the node's list reply).
struct TunedParam {
  std::string key;         ///< key path ("nd.margin_m")
  std::string value;       ///< running value, as a file writes it
  std::string unit;        ///< "m", "rad/m", ... ("" when none)
  std::string range;       ///< allowed values ("[0, 5]; 0 = off")
  double step = 0.0;       ///< what + / - add (from the range) [unit]
  bool read_only = false;  ///< the node refuses a change
};

/// The tuned navigator's parameters and the outcome of the last key (ParamTuner).
struct TuningView {
  std::string node;                ///< the navigator tuned ("" when none is shown)
  std::vector<TunedParam> params;  ///< the tuned keys the node has, in tuned_keys() order
  std::size_t selected = 0;        ///< index in params of the key + / - step
  std::string status;              ///< last outcome ("accepted ...", "refused: ...", ...)
  bool refused = false;            ///< status is a refusal or a missing reply
  bool waiting = false;            ///< a request is out
};

/// A periodic topic older than this is drawn as stale [s].
constexpr double kStaleAfterS = 1.5;

/// Everything one frame shows.
struct ViewModel {
  std::optional<sensor_msgs::msg::LaserScan> scan;          ///< latest rt/scan_filtered
  std::optional<pasillo::msg::NavTelemetry> telemetry;      ///< telemetry of the shown navigator
  std::optional<pasillo::msg::YawCommand> yaw;              ///< latest rt/yaw_cmd (the owner's)
  std::optional<pasillo::msg::LaserState> laser;            ///< latest rt/laser_state
  std::optional<pasillo::msg::FirmwareTelemetry> firmware;  ///< latest rt/firmware_telemetry
  std::optional<pasillo::msg::LinkStatus> link;             ///< latest rt/link_status
  std::optional<pasillo::msg::SimState> sim;                ///< latest rt/sim_state
  std::optional<pasillo::msg::SimWorld> world;              ///< rt/sim_world
  std::vector<WorldPoint> trajectory;                       ///< simulated positions so far [m]
  FieldGrid field;                                          ///< potential grid to draw
  std::vector<std::string> navigators;                      ///< navigator ids seen, sorted
  float safety_radius_m = 1.0f;                             ///< [m] R of the navigator's config
  float vehicle_radius_m = 0.35f;    ///< [m] half the vehicle diameter of the navigator's config
  std::string notice;                ///< last action taken (a key), shown in the status panel
  ViewStats stats;                   ///< the viewer's rates
  SampleAges ages;                   ///< how old the periodic samples are
  std::optional<Playback> playback;  ///< set when the frame is drawn from a recording
  /// Every node's rt/diagnostics (DiagnosticsMonitor: worst level, STALE when silent);
  /// empty when none was heard (or a recording is played).
  std::vector<diagnostics::NodeSnapshot> health;
  /// The shown navigator's parameters (live only: a recording has no parameter service).
  std::optional<TuningView> tuning;
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_VIEW_MODEL_HPP
