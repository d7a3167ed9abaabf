// LaserNode: the driver thread and its DDS edges (see laser_node.hpp).
#include "components/laser/laser_node.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "components/common/config/config.hpp"
#include "components/common/dds/conversions.hpp"
#include "components/common/dds/topics.hpp"
#include "components/common/serial/serial_port.hpp"

namespace pasillo {
namespace laser {
namespace {

namespace cmd = pasillo::msg::LaserCommand_Constants;
using core::link::LaserStateCode;
constexpr int kPollMs = 50;  // driver thread wake-up while streaming [ms]

}  // namespace

LaserNode::LaserNode(const LaserOptions& options, const core::scip::SessionConfig& session,
                     const dds::NodeOptions& node_options, std::shared_ptr<spdlog::logger> logger)
    : options_(options), session_config_(session), log_(std::move(logger)) {
  node_ = std::make_unique<dds::Node>(node_options);
  scan_writer_ = node_->make_writer<dds::ScanTopic>();
  state_writer_ = node_->make_writer<dds::LaserStateTopic>();
  tf_static_writer_ = node_->make_writer<dds::TfStaticTopic>();
  command_reader_ = node_->make_reader<dds::LaserCmdTopic>(
      [this](const pasillo::msg::LaserCommand& msg, const eprosima::fastdds::dds::SampleInfo&) {
        on_command(msg);
      });
  start_param_server();
  diagnostics_ = std::make_unique<LaserDiagnostics>(
      *node_, diagnostics::node_name_of(node_options), options_.device, options_.diagnostics,
      [this] {
        return LaserHealthCounters{published_.load(), rejected_.load(), reconnects_.load(),
                                   open_failures_.load(), state_.load()};
      });
  if (session_config_.autostart) {
    commands_.push_back(cmd::INIT);
    commands_.push_back(cmd::START);
  }
  publish_state("");
  publish_mount();
  log_->info("started device={} baud={} autostart={} domain={}", options_.device,
             session_config_.baud, session_config_.autostart, node_->domain_id());
  thread_ = std::thread([this] { run(); });
}

void LaserNode::start_param_server() {
  // Listed, described and read live; not set: the session is negotiated with the sensor
  // at init (scan request, rates, timeouts), so a change needs a restart with --config.
  params::ParamServerOptions served;
  served.node = "laser";
  served.table = &config::kLaserSettingsParams;
  served.read_only = {{"session.", "the SCIP session is set up at init (restart with --config)"},
                      {"frame_id", "every scan and the mount carry it (restart with --config)"},
                      {"parent_frame_id", "rt/tf_static is published once at start (restart)"},
                      {"mount.", "rt/tf_static is published once at start (restart)"},
                      {"diagnostics.", "the thresholds are read at start (restart)"}};
  params::ParamHooks<config::LaserSettings> hooks;
  hooks.apply = [](const config::LaserSettings&) {};  // never called: every key is read only
  try {
    params_ = std::make_unique<params::ParamServer>(
        *node_, served,
        config::LaserSettings{session_config_, options_.frame_id, options_.parent_frame_id,
                              options_.mount, options_.diagnostics},
        hooks, log_);
  } catch (const dds::DdsError& e) {  // e.g. permissions issued before rt/param_*
    log_->warn("params_unavailable error={}", e.what());
  }
}

LaserNode::~LaserNode() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  diagnostics_.reset();
  node_.reset();
  log_->info("stopped published={} rejected={} reconnects={} open_failures={}", published_.load(),
             rejected_.load(), reconnects_.load(), open_failures_.load());
}

LaserCounters LaserNode::counters() const {
  return LaserCounters{published_.load(), rejected_.load(), reconnects_.load(),
                       open_failures_.load()};
}

void LaserNode::on_command(const pasillo::msg::LaserCommand& msg) {
  if (msg.command() != cmd::INIT && msg.command() != cmd::START && msg.command() != cmd::STOP) {
    log_->warn("command_rejected code={}", msg.command());
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    commands_.push_back(msg.command());
  }
  wake_.notify_all();
}

bool LaserNode::wait_or_stop(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stop_.load(); });
  return stop_.load();
}

void LaserNode::publish_state(const std::string& error) {
  last_state_ = std::chrono::steady_clock::now();
  pasillo::msg::LaserState msg;
  msg.stamp(dds::now_time());
  msg.state(dds::to_laser_state(state_.load()));
  msg.frames_good(static_cast<uint32_t>(published_.load()));
  msg.frames_bad(static_cast<uint32_t>(rejected_.load()));
  msg.open_failures(static_cast<uint32_t>(open_failures_.load()));
  msg.device(options_.device);
  msg.error(error);
  state_writer_->write(msg);
}

LaserStateCode LaserNode::session_state() const {
  return session_ ? session_->core().state() : LaserStateCode::kUninitialised;
}

void LaserNode::drop_session() {
  session_.reset();
  link_.close();
}

void LaserNode::report(const std::string& error) {
  const LaserStateCode state = session_state();
  if (state_.load() != state) {
    log_->info("state from={} to={}{}{}", laser_state_name(state_.load()), laser_state_name(state),
               error.empty() ? "" : " error=", error);
  }
  state_ = state;
  last_error_ = error;
  if (!error.empty()) diagnostics_->on_error(error);
  publish_state(error);
}

bool LaserNode::initialise(std::string* error) {
  drop_session();
  if (!link_.open(options_.device, session_config_.baud, error)) {
    // A device that is not (yet) a serial port is retried for ever, as a daemon under
    // systemd should be, but said once, in one line, and counted on rt/laser_state.
    ++open_failures_;
    if (*error != open_error_said_) {
      open_error_said_ = *error;
      const std::string why = serial::why_not_a_serial_port(options_.device);
      log_->error(
          "cannot open laser device {}: {} ({}); retrying with back-off up to {} s until it "
          "opens; failed opens are counted in rt/laser_state open_failures",
          options_.device, why.empty() ? "open failed" : why, *error, options_.backoff_max_s);
    }
    return false;
  }
  if (!open_error_said_.empty()) log_->info("opened laser device {}", options_.device);
  open_error_said_.clear();
  session_ = std::make_unique<ScipSession>(link_, session_config_);
  rejected_base_ = rejected_.load();
  if (!session_->connect(error)) return false;
  const core::scip::Identity& id = session_->identity();
  log_->info(
      "connected baud={} product=\"{}\" firmware=\"{}\" serial=\"{}\" model=AMIN {} AMAX {} "
      "AFRT {} ARES {}",
      session_->stats().baud, id.product, id.firmware, id.serial, session_->angle_model().amin,
      session_->angle_model().amax, session_->angle_model().afrt, session_->angle_model().ares);
  diagnostics_->on_connected(id, session_->stats().baud, session_config_, session_->angle_model());
  return true;
}

void LaserNode::publish_scan(const ScanSample& sample) {
  const core::ScanView view{sample.range_m,
                            sample.count,
                            sample.geometry.angle_min_rad,
                            sample.geometry.angle_increment_rad,
                            sample.geometry.range_min_m,
                            sample.geometry.range_max_m};
  dds::to_laser_scan(view, &scan_msg_);
  scan_msg_.header().stamp(dds::time_from_seconds(sample.stamp_s));
  scan_msg_.header().frame_id(options_.frame_id);
  scan_msg_.time_increment(sample.geometry.time_increment_s);
  scan_msg_.scan_time(sample.geometry.scan_time_s);
  if (scan_writer_->write(scan_msg_)) ++published_;
  diagnostics_->on_scan(sample.stamp_s - static_cast<double>(sample.sensor_time_ms) / 1000.0);
}

void LaserNode::publish_mount() {
  // Once: transient local keeps it for readers that join later (rviz2, Foxglove, a recorder).
  const config::LaserMount& m = options_.mount;
  tf2_msgs::msg::TFMessage msg;
  msg.transforms().push_back(
      dds::to_transform_stamped(options_.parent_frame_id, options_.frame_id, {m.x_m, m.y_m, m.z_m},
                                {m.roll_rad, m.pitch_rad, m.yaw_rad}, dds::now_time()));
  if (!tf_static_writer_->write(msg)) log_->warn("tf_static_write_failed");
  log_->info("tf_static parent={} child={} xyz=({}, {}, {}) rpy=({}, {}, {})",
             options_.parent_frame_id, options_.frame_id, m.x_m, m.y_m, m.z_m, m.roll_rad,
             m.pitch_rad, m.yaw_rad);
}

// Period of the rt/laser_state samples between state changes.
constexpr std::chrono::seconds kStatePeriod{1};

void LaserNode::run() {
  double backoff = options_.backoff_min_s;
  bool want_sending = false;
  while (!stop_.load()) {
    // rt/laser_state on every change (report) and once per second, with the counters.
    if (std::chrono::steady_clock::now() - last_state_ >= kStatePeriod) publish_state(last_error_);
    uint8_t command = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!commands_.empty()) {
        command = commands_.front();
        commands_.pop_front();
      }
    }
    std::string error;
    const LaserStateCode state = session_state();
    if (command == cmd::INIT ||
        (command == cmd::START && state == LaserStateCode::kUninitialised)) {
      const uint64_t open_failures = open_failures_.load();
      if (!initialise(&error)) {
        drop_session();
        report(error);
        if (open_failures_.load() == open_failures) {  // an open failure was told once
          log_->warn("init_failed error=\"{}\" retry_in_s={}", error, backoff);
        } else {
          log_->debug("open_failed error=\"{}\" retry_in_s={}", error, backoff);
        }
        // Keep the command: retry after the back-off.
        {
          std::lock_guard<std::mutex> lock(mutex_);
          commands_.push_front(command);
        }
        if (wait_or_stop(backoff)) break;
        backoff = std::min(backoff * 2.0, options_.backoff_max_s);
      } else {
        backoff = options_.backoff_min_s;
        report("");
        if (command == cmd::START) {
          std::lock_guard<std::mutex> lock(mutex_);
          commands_.push_front(cmd::START);
        }
      }
      continue;
    }
    if (command == cmd::START && state == LaserStateCode::kStopped) {
      want_sending = true;
      if (session_->start_streaming(&error)) {
        report("");
        continue;
      }
      drop_session();  // START again brings the session up from the start
      report(error);
      log_->warn("start_failed error=\"{}\" retry_in_s={}", error, backoff);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        commands_.push_front(cmd::START);
      }
      if (wait_or_stop(backoff)) break;
      backoff = std::min(backoff * 2.0, options_.backoff_max_s);
      continue;
    }
    if (command == cmd::STOP) {
      want_sending = false;
      if (state == LaserStateCode::kSending) {
        if (!session_->stop_streaming(&error)) {
          log_->warn("stop_failed error=\"{}\"", error);
          drop_session();  // the sensor's state is unknown: the next START inits
        }
        report(error);
      }
      continue;
    }
    if (state == LaserStateCode::kSending) {
      const bool ok = session_->poll(
          kPollMs, [this](const ScanSample& s) { publish_scan(s); }, &error);
      const uint64_t rejected = rejected_base_ + session_->stats().frames_rejected;
      if (rejected > rejected_.load()) {
        // The first ten rejections, then one in a hundred: noise cannot flood the log.
        const core::scip::Rejection& r = session_->last_rejection();
        if (rejected <= 10 || rejected / 100 != rejected_.load() / 100) {
          log_->warn("frame_rejected reason={} line={} at_byte={} rejected_total={}",
                     core::scip::reject_reason_name(r.reason), core::scip::line_kind_name(r.line),
                     r.start_offset, rejected);
        }
      }
      rejected_ = rejected;
      if (!ok) {
        ++reconnects_;
        log_->warn("stream_lost error=\"{}\" reconnect_in_s={}", error, backoff);
        drop_session();
        report(error);
        if (wait_or_stop(backoff)) break;
        backoff = std::min(backoff * 2.0, options_.backoff_max_s);
        std::lock_guard<std::mutex> lock(mutex_);
        commands_.push_front(want_sending ? cmd::START : cmd::INIT);
      }
      continue;
    }
    if (wait_or_stop(0.05)) break;
  }
  if (session_state() == LaserStateCode::kSending) {
    std::string error;
    session_->stop_streaming(&error);  // leave the sensor quiet for the next driver
  }
  link_.close();
}

}  // namespace laser
}  // namespace pasillo
