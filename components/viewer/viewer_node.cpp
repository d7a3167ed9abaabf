// ViewerNode: latest samples in, key commands out (see viewer_node.hpp).
#include "components/viewer/viewer_node.hpp"

#include <cmath>

#include "components/common/dds/topics.hpp"
#include "components/viewer/keys.hpp"
#include "components/viewer/labels.hpp"

namespace pasillo {
namespace viewer {
namespace {

constexpr size_t kMaxTrajectory = 100000;  // positions kept [points]
constexpr double kTrajectoryStepM = 0.02;  // a position nearer the last one is not kept [m]

using eprosima::fastdds::dds::SampleInfo;
using Clock = std::chrono::steady_clock;

// Seconds from at to now, -1 when at was never set.
double age_s(Clock::time_point at, Clock::time_point now) {
  return at == Clock::time_point{} ? -1.0 : std::chrono::duration<double>(now - at).count();
}

}  // namespace

ViewerNode::ViewerNode(const dds::NodeOptions& options, std::shared_ptr<spdlog::logger> logger)
    : log_(std::move(logger)) {
  node_ = std::make_unique<dds::Node>(options);
  select_writer_ = node_->make_writer<dds::NavSelectTopic>();
  laser_writer_ = node_->make_writer<dds::LaserCmdTopic>();
  node_->make_reader<dds::ScanFilteredTopic>(
      [this](const sensor_msgs::msg::LaserScan& m, const SampleInfo&) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          scan_ = m;
          scan_at_ = Clock::now();
          ++counters_.scans;
          fresh_ = true;
        }
        data_cv_.notify_all();
      });
  node_->make_reader<dds::NavTelemetryTopic>(
      [this](const pasillo::msg::NavTelemetry& m, const SampleInfo&) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          telemetry_[m.source()] = m;
          telemetry_at_[m.source()] = Clock::now();
          last_telemetry_source_ = m.source();
          ++counters_.telemetry;
          fresh_ = true;
        }
        data_cv_.notify_all();
      });
  node_->make_reader<dds::YawCmdTopic>(
      [this](const pasillo::msg::YawCommand& m, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        yaw_ = m;
        yaw_at_ = Clock::now();
        ++counters_.yaw;
      });
  node_->make_reader<dds::LaserStateTopic>(
      [this](const pasillo::msg::LaserState& m, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        laser_ = m;
        ++counters_.laser_state;
      });
  node_->make_reader<dds::FirmwareTelemetryTopic>(
      [this](const pasillo::msg::FirmwareTelemetry& m, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        firmware_ = m;
        firmware_at_ = Clock::now();
        ++counters_.firmware;
      });
  node_->make_reader<dds::LinkStatusTopic>(
      [this](const pasillo::msg::LinkStatus& m, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        link_ = m;
        link_at_ = Clock::now();
        ++counters_.link;
      });
  node_->make_reader<dds::SimStateTopic>(
      [this](const pasillo::msg::SimState& m, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        sim_ = m;
        sim_at_ = Clock::now();
        ++counters_.sim_state;
        if (!std::isfinite(m.x_m()) || !std::isfinite(m.y_m())) return;
        const bool moved =
            trajectory_.empty() || std::hypot(m.x_m() - trajectory_.back().x_m,
                                              m.y_m() - trajectory_.back().y_m) >= kTrajectoryStepM;
        if (moved && trajectory_.size() < kMaxTrajectory) {
          trajectory_.push_back(WorldPoint{m.x_m(), m.y_m()});
        }
      });
  node_->make_reader<dds::SimWorldTopic>(
      [this](const pasillo::msg::SimWorld& m, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (world_ && (world_->scenario() != m.scenario() || world_->seed() != m.seed())) {
          trajectory_.clear();  // a new run
        }
        world_ = m;
        ++counters_.sim_world;
      });
  log_->info("started domain={}", node_->domain_id());
}

ViewerNode::~ViewerNode() {
  node_.reset();
  const ViewerCounters c = counters();
  log_->info(
      "stopped scans={} telemetry={} yaw={} laser_state={} firmware={} link={} sim_state={} "
      "sim_world={}",
      c.scans, c.telemetry, c.yaw, c.laser_state, c.firmware, c.link, c.sim_state, c.sim_world);
}

bool ViewerNode::wait_for_data(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return data_cv_.wait_for(lock, timeout, [&] { return fresh_; });
}

void ViewerNode::update(ViewModel* model) {
  std::lock_guard<std::mutex> lock(mutex_);
  fresh_ = false;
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
  const Clock::time_point now = Clock::now();
  if (shown != telemetry_.end()) {
    model->telemetry = shown->second;
    model->ages.telemetry_s = age_s(telemetry_at_[shown->first], now);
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

ViewerCounters ViewerNode::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

void ViewerNode::send_method(uint8_t method) {
  const bool ok = select_writer_->write(method_selection(method));
  log_->info("sent topic={} method={} target=all ok={}", dds::NavSelectTopic::name,
             method_label(method), ok);
}

void ViewerNode::send_navigator(const std::string& id) {
  const bool ok = select_writer_->write(navigator_selection(id));
  log_->info("sent topic={} target={} active=true ok={}", dds::NavSelectTopic::name, id, ok);
}

void ViewerNode::send_laser(uint8_t command) {
  const bool ok = laser_writer_->write(laser_command(command));
  log_->info("sent topic={} command={} ok={}", dds::LaserCmdTopic::name, command, ok);
}

}  // namespace viewer
}  // namespace pasillo
