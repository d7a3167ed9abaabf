// NavigatorNode: one navigator step per filtered scan (see navigator_node.hpp).
#include "components/navigator/navigator_node.hpp"

#include <chrono>

#include "components/common/dds/conversions.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace navigator {
namespace {

constexpr std::chrono::microseconds kWorkerTick{10000};  // writer-swap resolution, longest wait

double monotonic_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

NavigatorNode::NavigatorNode(const core::NavigatorConfig& config, const NavigatorIdentity& identity,
                             const dds::NodeOptions& options,
                             std::shared_ptr<spdlog::logger> logger)
    : config_(config),
      identity_(identity),
      log_(std::move(logger)),
      policy_(identity.id, config.method, identity.standby_strength, identity.active_strength),
      workspace_(std::make_unique<core::NavigatorWorkspace>()),
      pipeline_(std::make_unique<core::ScanPipeline>(
          core::PipelineConfig{core::MedianFilterConfig(), config, core::ScanIntervalConfig()},
          workspace_->nd, &workspace_->potential)),
      result_(std::make_unique<core::NavResult>()),
      hold_(identity.hold) {
  if (identity_.grid_every > 0) {
    grid_.resize(core::PotentialGridSpec{}.cells());
    telemetry_msg_.grid().values().reserve(grid_.size());
  }
  // Capacity for the largest message, so that the hot path only assigns.
  telemetry_msg_.gaps().reserve(core::kNdMaxGaps);
  yaw_msg_.source() = identity_.id;
  telemetry_msg_.source() = identity_.id;
  node_ = std::make_unique<dds::Node>(options);
  yaw_writer_ = node_->make_writer<dds::YawCmdTopic>();
  set_strength(policy_.role().strength);  // at start: set_qos counts on every profile
  telemetry_writer_ = node_->make_writer<dds::NavTelemetryTopic>();
  select_reader_ = node_->make_reader<dds::NavSelectTopic>(
      [this](const pasillo::msg::NavigatorSelect& msg, const eprosima::fastdds::dds::SampleInfo&) {
        on_select(msg);
      });
  start_param_server();
  // Before the scan reader: on_scan feeds the diagnostics from the first scan on (a scan
  // arriving while the node was still being built crashed it once in the soak).
  add_diagnostics(options);
  scan_reader_ = node_->make_reader<dds::ScanFilteredTopic>(
      [this](const sensor_msgs::msg::LaserScan& msg, const eprosima::fastdds::dds::SampleInfo&) {
        on_scan(msg);
      });
  diagnostics_->start();  // its thread reads scan_reader_
  if (identity_.hold.hold_s > 0.0 || node_->secure()) {
    worker_thread_ = std::thread([this] { worker_loop(); });
  }
  log_->info("started id={} method={} strength={} hold_ms={:.0f} domain={}", identity_.id,
             core::method_name(policy_.role().method), policy_.role().strength,
             identity_.hold.hold_s * 1e3, node_->domain_id());
}

NavigatorNode::~NavigatorNode() {
  {
    std::lock_guard<std::mutex> lock(stop_mutex_);
    stopping_ = true;
  }
  stop_cv_.notify_all();
  if (worker_thread_.joinable()) worker_thread_.join();
  diagnostics_.reset();
  node_.reset();
  log_->info("stopped id={} scans={} commands={} held={} invalid={} selections={}", identity_.id,
             scans_.load(), commands_.load(), held_.load(), invalid_.load(), selections_.load());
}

void NavigatorNode::start_param_server() {
  params::ParamServerOptions options;
  options.node = identity_.id;
  options.table = &core::kNavigatorParams;
  options.read_only = {{"method", "set by rt/nav_select (pasillo nav select)"}};
  options.yaml_file = identity_.config_file;
  params::ParamHooks<core::NavigatorConfig> hooks;
  hooks.validate = [](const core::NavigatorConfig& c) { return c.validate(); };
  hooks.apply = [this](const core::NavigatorConfig& next) { apply_config(next); };
  hooks.observe = [this](core::NavigatorConfig* c) {
    std::lock_guard<std::mutex> lock(mutex_);
    c->method = policy_.role().method;
  };
  try {
    params_ = std::make_unique<params::ParamServer>(*node_, options, config_, hooks, log_);
  } catch (const dds::DdsError& e) {  // e.g. permissions issued before rt/param_*
    log_->warn("params_unavailable error={}", e.what());
  }
}

void NavigatorNode::apply_config(const core::NavigatorConfig& next) {
  // Under the lock every scan step holds: between two scans, never inside one. The yaw
  // writer (and its ownership strength) and the set-point's state stay as they are.
  std::lock_guard<std::mutex> lock(mutex_);
  core::NavigatorConfig live = next;
  live.method = policy_.role().method;
  if (pipeline_->navigator().set_config(live) != core::Status::kOk) {
    log_->warn("config_not_applied");  // not reached: the server validated it
    return;
  }
  config_ = live;
  log_->info("config_applied after_scans={}", scans_.load());
}

NavigatorCounters NavigatorNode::counters() const {
  return NavigatorCounters{scans_.load(), commands_.load(), invalid_.load(), selections_.load(),
                           held_.load()};
}

void NavigatorNode::worker_loop() {
  std::unique_lock<std::mutex> stop_lock(stop_mutex_);
  std::chrono::microseconds wait = kWorkerTick;
  while (!stop_cv_.wait_for(stop_lock, wait, [this] { return stopping_; })) {
    std::optional<int32_t> strength;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      strength = pending_strength_;
      pending_strength_.reset();
      wait = hold_step();
    }
    if (strength) replace_yaw_writer(*strength);
  }
}

std::chrono::microseconds NavigatorNode::hold_step() {
  if (!policy_.role().writes_yaw) {
    hold_.clear();
    return kWorkerTick;
  }
  const double now_s = monotonic_s();
  const std::optional<float> yaw = hold_.due(now_s);
  if (yaw) {
    // The same command (stamp, sequence) with the faded yaw: its age stays visible.
    yaw_msg_.yaw_rad(*yaw);
    if (yaw_writer_->write(yaw_msg_)) ++held_;
  }
  // Wake for the next copy on time (copies keep their period), else at the tick.
  const std::optional<double> next_s = hold_.next_due_in(monotonic_s());
  if (!next_s) return kWorkerTick;
  const auto next = std::chrono::microseconds(static_cast<int64_t>(*next_s * 1e6) + 100);
  return std::min<std::chrono::microseconds>(next, kWorkerTick);
}

void NavigatorNode::replace_yaw_writer(int32_t strength) {
  // Outside the listener callbacks and without the lock while Fast DDS makes and
  // deletes entities; the swap itself is under the lock that every write holds.
  try {
    eprosima::fastdds::dds::DataWriter* old = yaw_writer_->get();
    eprosima::fastdds::dds::DataWriterQos qos = old->get_qos();
    qos.ownership_strength().value = static_cast<uint32_t>(strength < 0 ? 0 : strength);
    eprosima::fastdds::dds::DataWriter* fresh = node_->create_raw_writer_like(old, qos);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      yaw_writer_->reset(fresh);
    }
    node_->delete_raw_writer(old);
    log_->info("strength_applied value={} writer=new", strength);
  } catch (const dds::DdsError& e) {
    log_->warn("strength_not_set value={} error={}", strength, e.what());
  }
}

// The node name of the statuses: the identity, with the navigator's id unless the identity
// already ends with it ("navigator_ground"), so that two navigators never share a name.
void NavigatorNode::add_diagnostics(const dds::NodeOptions& options) {
  std::string name = diagnostics::node_name_of(options);
  const std::string suffix = "_" + identity_.id;
  if (name.size() < suffix.size() ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    name += suffix;
  }
  diagnostics_ = std::make_unique<diagnostics::ScanConsumerDiagnostics>(
      *node_, name, identity_.diagnostics, [this] {
        return diagnostics::ScanConsumerDiagnostics::Counts{
            scans_.load(), scan_reader_ != nullptr ? scan_reader_->lost() : 0, invalid_.load()};
      });
  diagnostics_->publisher().add("situation", [this](diagnostics::StatusBuilder& b) {
    const auto situation = static_cast<core::Situation>(situation_.load());
    const Role r = role();
    b.summary(situation == core::Situation::kNoValidData ? diagnostics::Level::kWarn
                                                         : diagnostics::Level::kOk,
              core::situation_name(situation));
    b.add("situation", std::string(core::situation_name(situation)));
    b.add("method", std::string(core::method_name(r.method)));
  });
  diagnostics_->publisher().add("yaw_cmd", [this](diagnostics::StatusBuilder& b) {
    const Role r = role();
    const bool selected = r.writes_yaw && r.strength >= identity_.active_strength;
    b.summary(diagnostics::Level::kOk, !r.writes_yaw ? "telemetry only"
                                       : selected    ? "selected: owns rt/yaw_cmd while alive"
                                                     : "hot standby");
    b.add_bool("writes_yaw", r.writes_yaw);
    b.add_bool("selected", selected);
    b.add("strength", static_cast<uint64_t>(r.strength < 0 ? 0 : r.strength));
    b.add("commands", commands_.load());
    b.add("held", held_.load());
  });
}

Role NavigatorNode::role() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return policy_.role();
}

void NavigatorNode::set_strength(int32_t strength) {
  eprosima::fastdds::dds::DataWriterQos qos = yaw_writer_->get()->get_qos();
  qos.ownership_strength().value = static_cast<uint32_t>(strength < 0 ? 0 : strength);
  if (yaw_writer_->get()->set_qos(qos) != ReturnCode_t::RETCODE_OK) {
    log_->warn("strength_not_set value={}", strength);
  }
}

void NavigatorNode::apply_strength(int32_t strength) {
  if (node_->secure()) {
    // Fast DDS 2.9.1 with DDS Security: remote readers keep a running writer's old
    // strength (docs/SECURITY.md), so the worker thread swaps in a new writer with
    // the new strength (entities cannot be deleted from this listener callback).
    pending_strength_ = strength;
    return;
  }
  set_strength(strength);
}

void NavigatorNode::on_select(const pasillo::msg::NavigatorSelect& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const Role before = policy_.role();
  if (!policy_.apply(Selection{msg.target(), msg.method(), msg.active(), msg.strength()})) return;
  const Role& now = policy_.role();
  if (now.method != before.method) pipeline_->navigator().set_method(now.method);
  if (now.strength != before.strength) apply_strength(now.strength);
  ++selections_;
  log_->info("selected target={} method={} writes_yaw={} strength={}", msg.target(),
             core::method_name(now.method), now.writes_yaw, now.strength);
}

void NavigatorNode::on_scan(const sensor_msgs::msg::LaserScan& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto start = std::chrono::steady_clock::now();
  ++scans_;
  diagnostics_->on_scan();
  core::ScanView view{};
  const dds::ScanCheck check = dds::to_scan_view(msg, &view);
  // The scan interval from the sensor stamp, rounded to the sensor's milliseconds.
  const int64_t stamp_ms = dds::to_stamp_ms(msg.header().stamp());
  core::Status status = core::Status::kInvalidArgument;
  if (check == dds::ScanCheck::kOk) status = pipeline_->navigate(view, stamp_ms, result_.get());
  if (status != core::Status::kOk) {
    const uint64_t n = ++invalid_;
    if (n <= 10 || n % 100 == 0) {
      log_->warn(
          "scan_rejected reason={} readings={} invalid_total={}",
          check != dds::ScanCheck::kOk ? dds::scan_check_name(check) : core::status_name(status),
          msg.ranges().size(), n);
    }
    return;
  }
  const uint32_t sequence = sequence_++;
  if (policy_.role().writes_yaw) {
    dds::to_yaw_command(*result_, config_, msg.header().stamp(), identity_.id, sequence, &yaw_msg_);
    if (yaw_writer_->write(yaw_msg_)) ++commands_;
    hold_.on_fresh(monotonic_s(), yaw_msg_.yaw_rad());
  }
  const auto stop = std::chrono::steady_clock::now();
  const auto compute_us = static_cast<uint32_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(stop - start).count());
  diagnostics_->record_compute(compute_us);
  situation_ = static_cast<uint8_t>(result_->situation);
  // The potential grid (for viewers) only when asked, on potential-field steps.
  const core::PotentialGridSpec spec;
  bool with_grid = identity_.grid_every > 0 && sequence % identity_.grid_every == 0 &&
                   result_->method == core::Method::kPotential &&
                   pipeline_->navigator().potential_field().built();
  if (with_grid) {
    with_grid = pipeline_->navigator().potential_field().evaluate_grid(
                    spec, grid_.data(), nullptr, nullptr, grid_.size()) == core::Status::kOk;
  }
  dds::to_nav_telemetry(*result_, msg.header().stamp(), identity_.id, sequence, compute_us,
                        with_grid ? &spec : nullptr, with_grid ? grid_.data() : nullptr,
                        &telemetry_msg_);
  telemetry_writer_->write(telemetry_msg_);
}

}  // namespace navigator
}  // namespace pasillo
