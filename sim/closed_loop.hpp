// One closed-loop run, in process and faster than real time: every 100 ms a
// URG-04LX scan at the vehicle pose, the core::ScanPipeline of every host
// (median filter, scan interval, navigator), the firmware's yaw pulse (firmware::yaw_to_pulse_us),
// then the vehicle integrated in sub-steps until the next scan; success, collision and timing
// judged per scenario.
#ifndef PASILLO_SIM_CLOSED_LOOP_HPP
#define PASILLO_SIM_CLOSED_LOOP_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "core/filter/median_filter.hpp"
#include "core/nav/navigator.hpp"
#include "firmware/app/firmware_config.hpp"
#include "firmware/app/yaw_pwm.hpp"
#include "sim/scenario.hpp"

namespace pasillo {
namespace sim {

/// Who navigates in the loop.
enum class LoopNavigator : uint8_t {
  kPipeline = 0,  ///< core::ScanPipeline in process (as pasillo-filter + pasillo-navigator)
  kFirmware = 1,  ///< firmware::App in standalone mode: its SCIP session, filter, navigator, ePWM
};

/// Parses "pipeline" or "firmware"; false leaves *out unchanged.
bool parse_loop_navigator(const std::string& text, LoopNavigator* out);
/// "pipeline" or "firmware".
const char* loop_navigator_name(LoopNavigator navigator);

/// Loop settings shared by every run of a batch.
struct LoopConfig {
  LoopNavigator host = LoopNavigator::kPipeline;  ///< who navigates
  core::NavigatorConfig navigator;  ///< method and parameters (deploy/config/navigator.yaml)
  core::MedianFilterConfig filter;  ///< median filter (deploy/config/filter.yaml)
  firmware::PwmConfig pulse;        ///< yaw set-point to pulse: the firmware's own mapping
  /// kFirmware: the app's configuration (failsafe, link, laser); its pwm, median and nav are
  /// replaced by pulse, filter and navigator (the host's tuned ones), mode by standalone.
  firmware::FirmwareConfig firmware;
  double substep_s = 0.01;           ///< [s] vehicle integration step, (0, scan period]
  double speed_m_s = -1.0;           ///< [m/s] forward speed override, < 0 keeps the scenario's
  double max_yaw_rate_rad_s = -1.0;  ///< [rad/s] full-pulse yaw rate override, < 0 keeps it
  double yaw_lag_s = -1.0;           ///< [s] yaw-rate time constant override, < 0 keeps it
};

/// One scan period of a run, for trajectory files.
struct StepRecord {
  double t_s;                 ///< [s] time of the scan
  Pose pose;                  ///< [m, rad] pose at the scan
  double yaw_rate_rad_s;      ///< [rad/s] vehicle yaw rate at the scan
  double yaw_cmd_rad;         ///< [rad] navigator set-point
  double target_yaw_rad;      ///< [rad] navigator direction before shaping
  double pulse_us;            ///< [us] pulse held until the next scan
  core::Situation situation;  ///< what the navigator reported
  double clearance_m;         ///< [m] centre to the nearest surface
  double nearest_m;           ///< [m] nearest filtered reading (+inf none)
  double centre_offset_m;     ///< [m] distance from the centre line (NaN without one)
};

/// One scan of a run as the sensor sent it, with the set-point it got (equivalence tests).
struct ScanRecord {
  int64_t sensor_ms;             ///< [ms] sensor time stamp of the scan
  std::vector<uint32_t> raw_mm;  ///< values as on the wire (0 no return, 1..19 error codes)
  float yaw_rad;                 ///< [rad] the navigator's set-point for it
};

/// Outcome of one run.
struct RunResult {
  uint64_t seed = 0;              ///< variant seed
  bool success = false;           ///< the scenario's criteria were met
  bool collision = false;         ///< clearance fell below the footprint radius
  bool timeout = false;           ///< time limit reached first
  bool blocked_reported = false;  ///< the navigator reported kBlocked at least once
  std::string
      outcome;  ///< "goal", "blocked", "collision", "timeout", "turned_blocked", "core_<status>"
  double time_s = 0.0;              ///< [s] simulated time at the end of the run
  double min_clearance_m = 0.0;     ///< [m] smallest clearance minus nothing (centre distance)
  double centring_sum_sq_m2 = 0.0;  ///< [m^2] sum of squared centre-line offsets
  size_t centring_samples = 0;      ///< scans that contributed to the sum
  size_t scans = 0;                 ///< scans processed
  size_t situation_counts[6] = {0, 0, 0, 0, 0, 0};  ///< scans per core::Situation
};

/// Runs scenario once with noise and drift seeded by noise_seed; trajectory (may be null)
/// receives one record per scan, scans (may be null) every scan and its set-point. Throws
/// std::invalid_argument for a bad loop config, std::runtime_error if the firmware's laser
/// session does not start.
RunResult run_closed_loop(const Scenario& scenario, const LoopConfig& config, uint64_t noise_seed,
                          std::vector<StepRecord>* trajectory = nullptr,
                          std::vector<ScanRecord>* scans = nullptr);

/// Writes records as CSV with a header line; false if the file cannot be written.
bool write_trajectory_csv(const std::string& path, const std::vector<StepRecord>& records);

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_CLOSED_LOOP_HPP
