// ViewerNode: latest samples in, key commands out (see viewer_node.hpp).
#include "components/viewer/viewer_node.hpp"

#include <unistd.h>

#include "components/common/dds/topics.hpp"
#include "components/viewer/keys.hpp"
#include "components/viewer/labels.hpp"
#include "components/viewer/viewed_topics.hpp"

namespace pasillo {
namespace viewer {
namespace {

using eprosima::fastdds::dds::SampleInfo;

SampleTime steady_now() {
  return std::chrono::duration_cast<SampleTime>(
      std::chrono::steady_clock::now().time_since_epoch());
}

}  // namespace

template <class Topic>
void ViewerNode::follow(void (LatestSamples::*handler)(const typename Topic::Type&, SampleTime),
                        bool wakes) {
  node_->make_reader<Topic>(
      [this, handler, wakes](const typename Topic::Type& m, const SampleInfo&) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          (samples_.*handler)(m, steady_now());
          if (wakes) fresh_ = true;
        }
        if (wakes) data_cv_.notify_all();
      });
}

ViewerNode::ViewerNode(const dds::NodeOptions& options, std::shared_ptr<spdlog::logger> logger)
    : log_(std::move(logger)) {
  node_ = std::make_unique<dds::Node>(options);
  select_writer_ = node_->make_writer<dds::NavSelectTopic>();
  laser_writer_ = node_->make_writer<dds::LaserCmdTopic>();
  visit_viewed_topics(
      [this](auto topic, auto handler, bool wakes) { follow<decltype(topic)>(handler, wakes); });
  monitor_ = std::make_unique<diagnostics::DiagnosticsMonitor>(*node_);
  // Its own health: the samples it has received (a ground station has no threshold).
  diagnostics_ = std::make_unique<diagnostics::DiagnosticsPublisher>(
      *node_, diagnostics::node_name_of(options), diagnostics::host_name());
  diagnostics_->add("topics", [this](diagnostics::StatusBuilder& b) {
    const ViewerCounters c = counters();
    b.summary(diagnostics::Level::kOk, c.scans > 0 ? "receiving" : "no scan yet");
    b.add("scans", c.scans);
    b.add("telemetry", c.telemetry);
    b.add("yaw", c.yaw);
    b.add("laser_state", c.laser_state);
    b.add("firmware", c.firmware);
    b.add("link", c.link);
    b.add("sim_state", c.sim_state);
  });
  diagnostics_->start();
  start_params();
  log_->info("started domain={}", node_->domain_id());
}

void ViewerNode::start_params() {
  try {
    param_client_ = std::make_unique<params::ParamClient>(
        *node_, "pasillo-viewer-" + std::to_string(::getpid()));
    node_->make_reader<dds::ParamEventsTopic>(
        [this](const pasillo::msg::ParamEvent& e, const SampleInfo&) {
          std::lock_guard<std::mutex> lock(mutex_);
          param_events_.push_back(e);
        });
  } catch (const dds::DdsError& e) {  // e.g. permissions issued before rt/param_*
    param_client_.reset();
    log_->warn("params_unavailable error={}", e.what());
  }
}

std::vector<pasillo::msg::ParamEvent> ViewerNode::take_param_events() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<pasillo::msg::ParamEvent> events;
  events.swap(param_events_);
  return events;
}

ViewerNode::~ViewerNode() {
  diagnostics_.reset();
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
  samples_.fill(model, steady_now());
  model->health = monitor_->snapshot();
}

ViewerCounters ViewerNode::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return samples_.counters();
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
