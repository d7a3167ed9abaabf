// LatestSamples: what each message does to the view, in one place. The live
// DDS callbacks (ViewerNode) and the recording player (BagPlayer) call the
// same on_* handlers with the message and its receive time; fill() copies the
// latest samples into a ViewModel, ages taken against a time of the same clock
// (steady time when live, the recording's log time when playing a bag).
#ifndef PASILLO_COMPONENTS_VIEWER_LATEST_SAMPLES_HPP
#define PASILLO_COMPONENTS_VIEWER_LATEST_SAMPLES_HPP

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "components/viewer/view_model.hpp"

namespace pasillo {
namespace viewer {

/// A receive time [ns] on the clock of the source (steady clock or recording log time).
using SampleTime = std::chrono::nanoseconds;

/// Samples received since start (or the recording's start), per topic [samples].
struct ViewerCounters {
  uint64_t scans = 0;
  uint64_t telemetry = 0;
  uint64_t yaw = 0;
  uint64_t laser_state = 0;
  uint64_t firmware = 0;
  uint64_t link = 0;
  uint64_t sim_state = 0;
  uint64_t sim_world = 0;
};

/// The latest sample of every topic the viewer shows, and the simulated trajectory.
/// Not thread-safe: the caller serialises (ViewerNode holds a mutex).
class LatestSamples {
 public:
  void on_scan(const sensor_msgs::msg::LaserScan& m, SampleTime at);
  void on_telemetry(const pasillo::msg::NavTelemetry& m, SampleTime at);
  void on_yaw(const pasillo::msg::YawCommand& m, SampleTime at);
  void on_laser_state(const pasillo::msg::LaserState& m, SampleTime at);
  void on_firmware(const pasillo::msg::FirmwareTelemetry& m, SampleTime at);
  void on_link(const pasillo::msg::LinkStatus& m, SampleTime at);
  void on_sim_state(const pasillo::msg::SimState& m, SampleTime at);
  void on_sim_world(const pasillo::msg::SimWorld& m, SampleTime at);

  /// Copies the latest samples into *model (telemetry of the yaw owner, else the latest),
  /// ages against now; keeps model's field, notice and the stats it does not count.
  void fill(ViewModel* model, SampleTime now) const;
  const ViewerCounters& counters() const { return counters_; }
  /// Back to nothing received (a recording played again from its start).
  void clear() { *this = LatestSamples(); }

 private:
  ViewerCounters counters_;
  std::optional<sensor_msgs::msg::LaserScan> scan_;
  std::map<std::string, pasillo::msg::NavTelemetry> telemetry_;  // per navigator id
  std::string last_telemetry_source_;
  std::optional<pasillo::msg::YawCommand> yaw_;
  std::optional<pasillo::msg::LaserState> laser_;
  std::optional<pasillo::msg::FirmwareTelemetry> firmware_;
  std::optional<pasillo::msg::LinkStatus> link_;
  std::optional<pasillo::msg::SimState> sim_;
  std::optional<pasillo::msg::SimWorld> world_;
  std::vector<WorldPoint> trajectory_;
  // Receive times of the periodic topics (telemetry per navigator id); unset: never.
  std::optional<SampleTime> scan_at_;
  std::map<std::string, SampleTime> telemetry_at_;
  std::optional<SampleTime> yaw_at_;
  std::optional<SampleTime> firmware_at_;
  std::optional<SampleTime> link_at_;
  std::optional<SampleTime> sim_at_;
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_LATEST_SAMPLES_HPP
