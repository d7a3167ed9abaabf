// The 100 ms loop: sense, the core scan pipeline, map to a pulse, fly the sub-steps.
#include "sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/nav/scan_pipeline.hpp"
#include "sim/firmware_loop.hpp"
#include "sim/urg_sensor.hpp"
#include "sim/vehicle.hpp"

namespace pasillo {
namespace sim {

namespace {

bool inside_any(const std::vector<Box>& boxes, Vec2 p) {
  for (const Box& b : boxes) {
    if (b.contains(p)) return true;
  }
  return false;
}

}  // namespace

bool parse_loop_navigator(const std::string& text, LoopNavigator* out) {
  if (text == "pipeline") {
    *out = LoopNavigator::kPipeline;
  } else if (text == "firmware") {
    *out = LoopNavigator::kFirmware;
  } else {
    return false;
  }
  return true;
}

const char* loop_navigator_name(LoopNavigator navigator) {
  return navigator == LoopNavigator::kFirmware ? "firmware" : "pipeline";
}

RunResult run_closed_loop(const Scenario& scenario, const LoopConfig& config, uint64_t noise_seed,
                          std::vector<StepRecord>* trajectory, std::vector<ScanRecord>* scans) {
  if (!config.pulse.validate().is_ok()) {
    throw std::invalid_argument(std::string("pulse config: ") + config.pulse.validate().field);
  }
  if (!config.navigator.validate().is_ok()) {
    throw std::invalid_argument(std::string("navigator config: ") +
                                config.navigator.validate().field);
  }
  UrgSensor sensor(scenario.sensor, noise_seed);
  VehicleConfig vehicle_config = scenario.vehicle;
  if (config.speed_m_s >= 0.0) vehicle_config.speed_m_s = config.speed_m_s;
  if (config.max_yaw_rate_rad_s >= 0.0)
    vehicle_config.max_yaw_rate_rad_s = config.max_yaw_rate_rad_s;
  if (config.yaw_lag_s >= 0.0) vehicle_config.yaw_lag_s = config.yaw_lag_s;
  Vehicle vehicle(vehicle_config, scenario.start, noise_seed);
  // The hosts' pipeline with the firmware's storage (ND workspace only).
  auto workspace = std::make_unique<core::NdWorkspace>();
  auto pipeline = std::make_unique<core::ScanPipeline>(
      core::PipelineConfig{config.filter, config.navigator, core::ScanIntervalConfig()},
      *workspace);
  auto nav = std::make_unique<core::NavResult>();
  const double period = scenario.sensor.scan_period_s;
  if (!(config.substep_s > 0.0) || config.substep_s > period) {
    throw std::invalid_argument("substep_s must be in (0, scan period]");
  }
  const int substeps = static_cast<int>(std::lround(period / config.substep_s));
  const double dt = period / substeps;
  std::unique_ptr<FirmwareNavigator> app;
  if (config.host == LoopNavigator::kFirmware) {
    firmware::FirmwareConfig fw =
        standalone_firmware_config(config.firmware, config.navigator, config.filter,
                                   static_cast<uint16_t>(scenario.sensor.start_step),
                                   static_cast<uint16_t>(scenario.sensor.end_step));
    fw.pwm = config.pulse;
    app = std::make_unique<FirmwareNavigator>(fw);
    // The handshake (QT, SCIP2.0, PP, MS) before the flight clock starts.
    if (!app->connect(10000u))
      throw std::runtime_error("firmware: the laser session did not start");
    if (std::fabs(dt * 1000.0 - std::round(dt * 1000.0)) > 1e-9) {
      throw std::invalid_argument("substep_s must be whole milliseconds with the firmware");
    }
  }
  const uint32_t substep_ms = static_cast<uint32_t>(std::lround(dt * 1000.0));
  const double radius = footprint_radius_m(config.navigator);
  const SuccessCriteria& success = scenario.success;

  RunResult result;
  result.seed = scenario.seed;
  result.min_clearance_m = std::numeric_limits<double>::infinity();
  UrgScan scan;
  std::vector<float> filtered(sensor.count());
  size_t step = 0;
  for (;;) {
    const double t = static_cast<double>(step) * period;
    const VehicleState& state = vehicle.state();
    const Vec2 position{state.pose.x, state.pose.y};
    const double clearance = scenario.world.clearance(position);
    result.min_clearance_m = std::min(result.min_clearance_m, clearance);
    if (clearance < radius) {
      result.collision = true;
      result.outcome = "collision";
      break;
    }
    if (success.kind == SuccessKind::kReachGoal && inside_any(success.goal, position)) {
      result.success = true;
      result.outcome = "goal";
      break;
    }
    if (t >= success.time_limit_s) {
      result.timeout = true;
      result.outcome = "timeout";
      break;
    }

    sensor.scan(scenario.world, state.pose, &scan);
    // The sensor stamp of this scan in whole milliseconds, as the URG's.
    const int64_t stamp_ms = static_cast<int64_t>(std::llround(t * 1000.0));
    double pulse = 0.0;
    if (app) {
      // The sensor's bytes to the firmware, which navigates on its own clock.
      if (!app->scan(scan.raw_mm, static_cast<uint32_t>(stamp_ms))) {
        result.outcome = "firmware_missed_scan";
        break;
      }
      *nav = app->last_navigation();
      pulse = app->pulse_us();
    } else {
      const core::Status status =
          pipeline->step(scan.view(), stamp_ms, filtered.data(), filtered.size(), nav.get());
      if (status != core::Status::kOk) {
        result.outcome = std::string("core_") + core::status_name(status);
        break;
      }
      pulse = static_cast<double>(firmware::yaw_to_pulse_us(config.pulse, nav->yaw_rad));
    }
    ++result.scans;
    ++result.situation_counts[static_cast<size_t>(nav->situation) % 6];
    const double yaw_cmd = nav->yaw_rad;
    if (scans != nullptr) scans->push_back(ScanRecord{stamp_ms, scan.raw_mm, nav->yaw_rad});

    double offset = std::numeric_limits<double>::quiet_NaN();
    if (!scenario.centre_lines.empty()) {
      offset = scenario.centre_offset(position);
      result.centring_sum_sq_m2 += offset * offset;
      ++result.centring_samples;
    }
    if (trajectory != nullptr) {
      trajectory->push_back(StepRecord{t, state.pose, state.yaw_rate_rad_s, yaw_cmd,
                                       nav->target_yaw_rad, pulse, nav->situation, clearance,
                                       nav->nearest_m, offset});
    }
    if (nav->situation == core::Situation::kBlocked) {
      result.blocked_reported = true;
      if (success.kind == SuccessKind::kBlocked) {
        // The pilot would stop here: the run ends at the first blocked report.
        const bool near_end = inside_any(success.blocked_region, position);
        const bool still = std::fabs(yaw_cmd) <= success.blocked_max_yaw_rad;
        result.success = near_end && still;
        result.outcome = near_end ? (still ? "blocked" : "turned_blocked") : "blocked_early";
        break;
      }
    }
    for (int i = 0; i < substeps; ++i) {
      if (app) {
        app->advance(substep_ms);  // the firmware's pulse may change (failsafe) between scans
        pulse = app->pulse_us();
      }
      vehicle.step(pulse, dt);
    }
    ++step;
  }
  result.time_s = static_cast<double>(step) * period;
  return result;
}

bool write_trajectory_csv(const std::string& path, const std::vector<StepRecord>& records) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  std::fprintf(f,
               "t_s,x_m,y_m,yaw_rad,yaw_rate_rad_s,yaw_cmd_rad,target_yaw_rad,pulse_us,situation,"
               "clearance_m,nearest_m,centre_offset_m\n");
  for (const StepRecord& r : records) {
    std::fprintf(f, "%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.0f,%s,%.4f,%.4f,%.4f\n", r.t_s, r.pose.x,
                 r.pose.y, r.pose.yaw, r.yaw_rate_rad_s, r.yaw_cmd_rad, r.target_yaw_rad,
                 r.pulse_us, core::situation_name(r.situation), r.clearance_m, r.nearest_m,
                 r.centre_offset_m);
  }
  return std::fclose(f) == 0;
}

}  // namespace sim
}  // namespace pasillo
