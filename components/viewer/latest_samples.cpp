// LatestSamples: the per-message handlers of the view (see latest_samples.hpp).
#include "components/viewer/latest_samples.hpp"

#include <cmath>

namespace pasillo {
namespace viewer {
namespace {

constexpr size_t kMaxTrajectory = 100000;  // positions kept [points]
constexpr double kTrajectoryStepM = 0.02;  // a position nearer the last one is not kept [m]

// Seconds from at to now, -1 when at was never set.
double age_s(const std::optional<SampleTime>& at, SampleTime now) {
  return at ? std::chrono::duration<double>(now - *at).count() : -1.0;
}

}  // namespace

void LatestSamples::on_scan(const sensor_msgs::msg::LaserScan& m, SampleTime at) {
  scan_ = m;
  scan_at_ = at;
  ++counters_.scans;
}

void LatestSamples::on_telemetry(const pasillo::msg::NavTelemetry& m, SampleTime at) {
  telemetry_[m.source()] = m;
  telemetry_at_[m.source()] = at;
  last_telemetry_source_ = m.source();
  ++counters_.telemetry;
}

void LatestSamples::on_yaw(const pasillo::msg::YawCommand& m, SampleTime at) {
  yaw_ = m;
  yaw_at_ = at;
  ++counters_.yaw;
}

void LatestSamples::on_laser_state(const pasillo::msg::LaserState& m, SampleTime) {
  laser_ = m;
  ++counters_.laser_state;
}

void LatestSamples::on_firmware(const pasillo::msg::FirmwareTelemetry& m, SampleTime at) {
  firmware_ = m;
  firmware_at_ = at;
  ++counters_.firmware;
}

void LatestSamples::on_link(const pasillo::msg::LinkStatus& m, SampleTime at) {
  link_ = m;
  link_at_ = at;
  ++counters_.link;
}

void LatestSamples::on_sim_state(const pasillo::msg::SimState& m, SampleTime at) {
  sim_ = m;
  sim_at_ = at;
  ++counters_.sim_state;
  if (!std::isfinite(m.x_m()) || !std::isfinite(m.y_m())) return;
  const bool moved =
      trajectory_.empty() || std::hypot(m.x_m() - trajectory_.back().x_m,
                                        m.y_m() - trajectory_.back().y_m) >= kTrajectoryStepM;
  if (moved && trajectory_.size() < kMaxTrajectory) {
    trajectory_.push_back(WorldPoint{m.x_m(), m.y_m()});
  }
}

void LatestSamples::on_sim_world(const pasillo::msg::SimWorld& m, SampleTime) {
  if (world_ && (world_->scenario() != m.scenario() || world_->seed() != m.seed())) {
    trajectory_.clear();  // a new run
  }
  world_ = m;
  ++counters_.sim_world;
}

void LatestSamples::fill(ViewModel* model, SampleTime now) const {
  model->scan = scan_;
  model->yaw = yaw_;
  model->laser = laser_;
  model->firmware = firmware_;
  model->link = link_;
  model->sim = sim_;
  model->world = world_;
  model->trajectory = trajectory_;
  model->navigators.clear();
  for (const auto& entry : telemetry_) model->navigators.push_back(entry.first);
  // The navigator that owns rt/yaw_cmd is the one shown, else the last one heard.
  auto shown = yaw_ ? telemetry_.find(yaw_->source()) : telemetry_.end();
  if (shown == telemetry_.end()) shown = telemetry_.find(last_telemetry_source_);
  if (shown != telemetry_.end()) {
    model->telemetry = shown->second;
    const auto at = telemetry_at_.find(shown->first);
    model->ages.telemetry_s =
        at == telemetry_at_.end() ? -1.0 : age_s(std::optional<SampleTime>(at->second), now);
  } else {
    model->telemetry.reset();
    model->ages.telemetry_s = -1.0;
  }
  model->ages.scan_s = age_s(scan_at_, now);
  model->ages.yaw_s = age_s(yaw_at_, now);
  model->ages.firmware_s = age_s(firmware_at_, now);
  model->ages.link_s = age_s(link_at_, now);
  model->ages.sim_s = age_s(sim_at_, now);
  model->stats.scans_received = counters_.scans;
  model->stats.telemetry_received = counters_.telemetry;
}

}  // namespace viewer
}  // namespace pasillo
