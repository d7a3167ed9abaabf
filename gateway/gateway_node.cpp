// GatewayNode: DDS edges and the link thread (see gateway_node.hpp).
#include "gateway/gateway_node.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "components/common/config/config.hpp"
#include "components/common/dds/conversions.hpp"
#include "components/common/dds/link_conversions.hpp"
#include "components/common/dds/topics.hpp"
#include "core/link/neutral_setpoint.hpp"

namespace pasillo {
namespace gateway {
namespace {

namespace link = core::link;
namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

constexpr int kWriteTimeoutMs = 100;  // a frame is < 300 bytes: 26 ms at 115200 baud [ms]

uint32_t wall_ms() {
  return dds::stamp_ms(dds::now_time());
}

// The first ten, then one in a hundred: line noise cannot flood the log.
bool worth_logging(uint32_t before, uint32_t now) {
  return now <= 10 || now / 100 != before / 100;
}

}  // namespace

void YawWriterStrengths::on_publisher_discovery(fdds::DomainParticipant* /*participant*/,
                                                rtps::WriterDiscoveryInfo&& info) {
  if (info.info.topicName().to_string() != dds::YawCmdTopic::name) return;
  std::lock_guard<std::mutex> lock(mutex_);
  switch (info.status) {
    case rtps::WriterDiscoveryInfo::DISCOVERED_WRITER:
    case rtps::WriterDiscoveryInfo::CHANGED_QOS_WRITER:
      strengths_[info.info.guid()] =
          static_cast<int32_t>(info.info.m_qos.m_ownershipStrength.value);
      break;
    case rtps::WriterDiscoveryInfo::REMOVED_WRITER: strengths_.erase(info.info.guid()); break;
  }
}

void YawWriterStrengths::on_data_on_readers(fdds::Subscriber* subscriber) {
  subscriber->notify_datareaders();
}

int32_t YawWriterStrengths::strength_of(const rtps::InstanceHandle_t& publication) const {
  const rtps::GUID_t guid = rtps::iHandle2GUID(publication);
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = strengths_.find(guid);
  return it == strengths_.end() ? -1 : it->second;
}

GatewayNode::GatewayNode(const GatewayConfig& config, const dds::NodeOptions& options,
                         std::shared_ptr<spdlog::logger> logger, const std::string& config_file)
    : config_(config), log_(std::move(logger)), start_(std::chrono::steady_clock::now()) {
  wake_fd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (wake_fd_ < 0) throw std::runtime_error("cannot create an eventfd");
  backoff_ms_ = config_.backoff_min_ms;
  const uint32_t now = now_ms();
  next_open_ms_ = now;
  LinkHandlers handlers;
  handlers.on_telemetry = [this](const link::FirmwareTelemetry& t, uint16_t sequence) {
    const LinkCounters& c = session_->counters();
    dds::to_firmware_telemetry(t, sequence, dds::now_time(), c.telemetry_received, c.sequence_gaps,
                               &telemetry_msg_);
    telemetry_writer_->write(telemetry_msg_);
    if (diagnostics_) diagnostics_->on_telemetry(telemetry_msg_);
  };
  handlers.on_nav_obstacles = [this](const link::NavObstacles& o, uint16_t /*sequence*/) {
    obstacles_ = o;
    have_obstacles_ = true;
  };
  handlers.on_nav_summary = [this](const link::NavSummary& s, uint16_t /*sequence*/) {
    // The obstacles precede their scan's summary; a lost one leaves this scan without.
    dds::to_nav_telemetry(s, have_obstacles_ ? &obstacles_ : nullptr, dds::now_time(),
                          nav_sequence_++, &nav_msg_);
    have_obstacles_ = false;
    nav_writer_->write(nav_msg_);
  };
  session_ = std::make_unique<LinkSession>(
      config_, now, [this](const uint8_t* data, size_t n) { return write_line(data, n); },
      std::move(handlers));
  if (config_.signing.enabled && !config_.signing_state_file.empty()) {
    signing_state_ = std::make_unique<SigningStateFile>(config_.signing_state_file);
    uint64_t resume_after = 0;
    std::string error;
    if (!signing_state_->open(session_->signing_time(), &resume_after, &error)) {
      ::close(wake_fd_);
      throw config::ConfigError(error);
    }
    session_->resume_signing_after(resume_after);
  }

  dds::NodeOptions node_options = options;
  node_options.listener = &strengths_;
  try {
    node_ = std::make_unique<dds::Node>(node_options);
    make_entities();
    start_param_server(config_file);
    diagnostics_ = std::make_unique<GatewayDiagnostics>(*node_, diagnostics::node_name_of(options),
                                                        config_.device, config_.diagnostics);
  } catch (...) {
    diagnostics_.reset();
    node_.reset();
    ::close(wake_fd_);
    throw;
  }
  const eprosima::fastrtps::Duration_t period = yaw_reader_->get()->get_qos().deadline().period;
  const double qos_deadline_ms = static_cast<double>(period.to_ns()) * 1e-6;
  if (std::fabs(qos_deadline_ms - static_cast<double>(config_.deadline_ms)) > 0.5) {
    log_->warn("deadline_mismatch qos_deadline_ms={} timing.deadline_ms={} (keep them equal)",
               qos_deadline_ms, config_.deadline_ms);
  }
  log_->info(
      "started transport={} device={} baud={} api_mode={} destination64={:016X} deadline_ms={} "
      "max_command_age_ms={} setpoint_period_ms={} domain={}",
      transport_name(config_.transport), config_.device, config_.baud,
      static_cast<int>(config_.api_mode), config_.destination64, config_.deadline_ms,
      config_.max_command_age_ms, config_.setpoint_period_ms, node_->domain_id());
  if (config_.signing.enabled) {
    log_->info("signing on link_id={} peer_link_id={} key_file={} state_file={}",
               config_.signing.link_id, config_.signing.peer_link_id, config_.signing_key_file,
               config_.signing_state_file.empty() ? "(none)" : config_.signing_state_file);
  } else {
    log_->info("signing off");
  }
  thread_ = std::thread([this] { run(); });
}

void GatewayNode::start_param_server(const std::string& config_file) {
  // Live: what the node itself reads on the link thread. The rest is the link session's
  // (built once), the ports' or a QoS' (rt/yaw_cmd's deadline): read only.
  params::ParamServerOptions options;
  options.node = "gateway";
  options.table = &kGatewayParams;
  options.read_only = {{"transport", ""},
                       {"serial.", ""},
                       {"xbee.", "built into the link session at start"},
                       {"timing.setpoint_period_ms", "built into the link session at start"},
                       {"timing.heartbeat_period_ms", "built into the link session at start"},
                       {"timing.deadline_ms", "built into the link session and rt/yaw_cmd's QoS"},
                       {"timing.status_period_ms", ""},
                       {"timing.frame_timeout_ms", "built into the link session at start"},
                       {"signing.", ""},
                       {"diagnostics.", "the thresholds are read at start (restart)"}};
  options.yaml_file = config_file;
  params::ParamHooks<GatewayConfig> hooks;
  hooks.validate = [](const GatewayConfig& c) { return c.validate(); };
  hooks.apply = [this](const GatewayConfig& next) { apply_config(next); };
  try {
    params_ = std::make_unique<params::ParamServer>(*node_, options, config_, hooks, log_);
  } catch (const dds::DdsError& e) {  // e.g. permissions issued before rt/param_*
    log_->warn("params_unavailable error={}", e.what());
  }
}

void GatewayNode::apply_config(const GatewayConfig& next) {
  std::unique_lock<std::mutex> lock(mutex_);
  pending_config_ = next;
  wake();
  // The link thread takes it at the top of its next loop; it never waits for DDS.
  config_cv_.wait_for(lock, std::chrono::seconds(2),
                      [this] { return !pending_config_ || stop_.load(); });
}

void GatewayNode::take_pending_config() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!pending_config_) return;
    config_ = *pending_config_;
    pending_config_.reset();
  }
  config_cv_.notify_all();
  backoff_ms_ = std::min(std::max(backoff_ms_, config_.backoff_min_ms), config_.backoff_max_ms);
  log_->info("config_applied max_command_age_ms={} backoff_min_ms={} backoff_max_ms={}",
             config_.max_command_age_ms, config_.backoff_min_ms, config_.backoff_max_ms);
}

void GatewayNode::make_entities() {
  telemetry_writer_ = node_->make_writer<dds::FirmwareTelemetryTopic>();
  nav_writer_ = node_->make_writer<dds::NavTelemetryTopic>();
  status_writer_ = node_->make_writer<dds::LinkStatusTopic>();
  laser_reader_ = node_->make_reader<dds::LaserCmdTopic>(
      [this](const pasillo::msg::LaserCommand& msg, const fdds::SampleInfo&) {
        on_laser_command(msg);
      });
  yaw_reader_ = node_->make_reader<dds::YawCmdTopic>(
      [this](const pasillo::msg::YawCommand& msg, const fdds::SampleInfo& info) {
        on_yaw_command(msg, info);
      });
}

GatewayNode::~GatewayNode() {
  stop_ = true;
  wake();
  if (thread_.joinable()) thread_.join();
  diagnostics_.reset();
  node_.reset();
  if (wake_fd_ >= 0) ::close(wake_fd_);
  const LinkCounters& c = session_->counters();
  const DeliveryCounters& d = session_->delivery();
  log_->info(
      "stopped setpoints={} neutral={} heartbeats={} frames_sent={} frames_good={} "
      "frames_bad={} messages_bad={} commands={} rejected={} stale={} retries={} tx_failures={} "
      "reconnects={}",
      c.setpoints_sent, c.neutral_sent, c.heartbeats_sent, c.frames_sent,
      session_->frame_stats().good, session_->frame_stats().total_rejected(), c.messages_bad(),
      commands_received_.load(), commands_rejected_.load(), commands_stale_.load(), d.retries,
      d.given_up, reconnects_);
}

uint32_t GatewayNode::now_ms() const {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                      std::chrono::steady_clock::now() - start_)
                      .count();
  return static_cast<uint32_t>(static_cast<uint64_t>(ms) + 1u);
}

void GatewayNode::wake() {
  const uint64_t one = 1;
  const ssize_t n = ::write(wake_fd_, &one, sizeof(one));
  (void)n;
}

void GatewayNode::on_yaw_command(const pasillo::msg::YawCommand& msg,
                                 const fdds::SampleInfo& info) {
  link::YawSetpoint setpoint{};
  const dds::YawCheck check = dds::to_yaw_setpoint(msg, &setpoint);
  if (check != dds::YawCheck::kOk) {
    const uint32_t n = ++commands_rejected_;
    if (worth_logging(n - 1, n)) {
      log_->warn("command_rejected reason={} source={} yaw_rad={} rejected_total={}",
                 dds::yaw_check_name(check), msg.source(), msg.yaw_rad(), n);
    }
    return;
  }
  WriterId writer{};
  const rtps::octet* handle = info.publication_handle.value;
  std::copy(handle, handle + writer.size(), writer.begin());
  OrderCheck order = OrderCheck::kAccepted;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    order = order_.accept(setpoint.stamp_ms, writer);
  }
  if (order != OrderCheck::kAccepted) {
    const uint32_t n = ++commands_rejected_;
    if (worth_logging(n - 1, n)) {
      log_->warn("command_rejected reason={} source={} stamp_ms={} rejected_total={}",
                 order_check_name(order), msg.source(), setpoint.stamp_ms, n);
    }
    return;
  }
  ++commands_received_;
  const int32_t strength = strengths_.strength_of(info.publication_handle);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    yaw_mail_.fresh = true;
    yaw_mail_.setpoint = setpoint;
    if (yaw_mail_.source != msg.source()) yaw_mail_.source = msg.source();
    yaw_mail_.strength = strength;
  }
  wake();
}

void GatewayNode::neutralise_if_stale(const std::string& source, link::YawSetpoint* setpoint) {
  // The stamp is the scan's, on the laser's host clock: the board this gateway runs on. The
  // promise holds where the pulse is made: the command still has the link to cross.
  const RoundTrip& rtt = session_->round_trip();
  const uint32_t link_ms =
      rtt.samples() > 0 ? static_cast<uint32_t>(rtt.last_ms() / 2.0 + 0.5) : 0u;
  const uint32_t now = wall_ms();
  if (!command_is_stale(setpoint->stamp_ms, now + link_ms, config_.max_command_age_ms)) return;
  const int32_t age_ms = static_cast<int32_t>(now - setpoint->stamp_ms);
  *setpoint = link::neutral_setpoint(setpoint->stamp_ms);
  const uint32_t n = ++commands_stale_;
  if (worth_logging(n - 1, n)) {
    log_->warn(
        "command_stale source={} age_ms={} link_ms={} max_command_age_ms={} neutral=yes "
        "stale_total={}",
        source, age_ms, link_ms, config_.max_command_age_ms, n);
  }
}

void GatewayNode::on_laser_command(const pasillo::msg::LaserCommand& msg) {
  link::LaserCommand cmd{};
  if (!dds::to_link_laser_command(msg, &cmd)) {
    ++laser_rejected_;
    log_->warn("laser_command_rejected code={}", msg.command());
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    laser_mail_.push_back(cmd.action);
  }
  wake();
}

void GatewayNode::drain_mail(uint32_t now_ms) {
  YawMail yaw;
  std::deque<link::LaserAction> laser;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (yaw_mail_.fresh) {
      yaw = yaw_mail_;
      yaw_mail_.fresh = false;
    }
    laser.swap(laser_mail_);
  }
  if (yaw.fresh) {
    neutralise_if_stale(yaw.source, &yaw.setpoint);
    const bool was_alarm = session_->scheduler().alarm();
    session_->on_yaw_command(yaw.setpoint, now_ms);
    if (owner_source_ != yaw.source || owner_strength_ != yaw.strength) {
      log_->info("owner source={} strength={}", yaw.source, yaw.strength);
      owner_source_ = yaw.source;
      owner_strength_ = yaw.strength;
    }
    if (was_alarm) log_->info("alarm_cleared source={}", yaw.source);
  }
  for (link::LaserAction action : laser) {
    if (!session_->send_laser_command(action, now_ms)) {
      log_->warn("laser_command_dropped action={} connected={}", static_cast<int>(action),
                 session_->connected());
    }
  }
}

bool GatewayNode::write_line(const uint8_t* data, size_t n) {
  if (line_failed_ || !port_.is_open()) return false;
  std::string error;
  if (!port_.write(data, n, kWriteTimeoutMs, &error)) {
    line_failed_ = true;
    line_error_ = error;
    return false;
  }
  return true;
}

void GatewayNode::try_open(uint32_t now_ms) {
  std::string error;
  if (port_.open(config_.device, config_.baud, &error)) {
    if (opened_once_) ++reconnects_;
    opened_once_ = true;
    line_failed_ = false;
    backoff_ms_ = config_.backoff_min_ms;
    open_failures_ = 0;
    session_->set_connected(true);
    log_->info("connected device={} baud={} reconnects={}", config_.device, config_.baud,
               reconnects_);
    return;
  }
  ++open_failures_;
  if (worth_logging(open_failures_ - 1, open_failures_)) {
    log_->warn("open_failed error=\"{}\" retry_in_ms={}", error, backoff_ms_);
  }
  next_open_ms_ = now_ms + backoff_ms_;
  backoff_ms_ = std::min(backoff_ms_ * 2u, config_.backoff_max_ms);
}

void GatewayNode::lose_line(const std::string& error, uint32_t now_ms) {
  log_->warn("device_lost error=\"{}\" reconnect_in_ms={}", error, backoff_ms_);
  port_.close();
  session_->set_connected(false);
  line_failed_ = false;
  next_open_ms_ = now_ms + backoff_ms_;
  backoff_ms_ = std::min(backoff_ms_ * 2u, config_.backoff_max_ms);
}

void GatewayNode::log_rejections() {
  const uint32_t frames = session_->frame_stats().total_rejected();
  if (frames != logged_frame_rejects_) {
    if (worth_logging(logged_frame_rejects_, frames)) {
      log_->warn("frame_rejected reason={} rejected_total={}",
                 link::frame_reject_name(session_->last_frame_reject()), frames);
    }
    logged_frame_rejects_ = frames;
  }
  const uint32_t messages = session_->counters().messages_bad();
  if (messages != logged_message_rejects_) {
    if (worth_logging(logged_message_rejects_, messages)) {
      log_->warn("message_rejected reason={} rejected_total={}",
                 link::message_reject_name(session_->last_message_reject()), messages);
    }
    logged_message_rejects_ = messages;
  }
}

void GatewayNode::keep_signing_state() {
  if (signing_state_ == nullptr) return;
  std::string error;
  const bool ok = signing_state_->keep(session_->signer().last_sent(), &error);
  if (!ok && !signing_state_failed_) log_->warn("signing_state_write_failed error=\"{}\"", error);
  signing_state_failed_ = !ok;
}

void GatewayNode::publish_status(uint32_t now_ms) {
  dds::LinkNodeStatus node;
  node.transport = transport_name(config_.transport);
  node.device = config_.device;
  node.connected = port_.is_open();
  node.reconnects = reconnects_;
  node.commands_received = commands_received_.load();
  node.commands_rejected = commands_rejected_.load();
  node.commands_stale = commands_stale_.load();
  node.laser_commands_rejected = laser_rejected_.load();
  node.owner_source = owner_source_;
  node.owner_strength = owner_strength_;
  fdds::RequestedDeadlineMissedStatus missed;
  if (yaw_reader_ != nullptr && yaw_reader_->get()->get_requested_deadline_missed_status(missed) ==
                                    ReturnCode_t::RETCODE_OK) {
    node.deadline_missed_dds = static_cast<uint32_t>(missed.total_count);
  }
  dds::to_link_status(*session_, node, now_ms, dds::now_time(), &status_msg_);
  status_writer_->write(status_msg_);
  if (diagnostics_) diagnostics_->on_link_status(status_msg_);
}

void GatewayNode::run() {
  PeriodicTimer status_timer(config_.status_period_ms, now_ms(), true);
  bool alarm = session_->scheduler().alarm();
  uint8_t buf[512];
  while (!stop_.load()) {
    uint32_t now = now_ms();
    take_pending_config();
    if (!port_.is_open() && static_cast<int32_t>(now - next_open_ms_) >= 0) try_open(now);
    drain_mail(now);
    session_->tick(now, wall_ms());
    if (line_failed_) lose_line(line_error_, now);
    log_rejections();
    bool publish = status_timer.due(now);
    if (session_->scheduler().alarm() != alarm) {
      alarm = session_->scheduler().alarm();
      if (alarm && session_->scheduler().has_command()) {
        log_->warn("alarm_raised reason=deadline deadline_ms={} age_ms={} neutral=yes",
                   config_.deadline_ms, elapsed_ms(session_->scheduler().last_command_ms(), now));
      }
      publish = true;
    }
    if (publish) {
      publish_status(now);
      keep_signing_state();
    }

    now = now_ms();
    uint32_t wait = std::min(session_->wait_ms(now), status_timer.wait_ms(now));
    if (!port_.is_open()) {
      const int32_t left = static_cast<int32_t>(next_open_ms_ - now);
      wait = std::min(wait, left < 0 ? 0u : static_cast<uint32_t>(left));
    }
    pollfd fds[2] = {{wake_fd_, POLLIN, 0}, {port_.fd(), POLLIN, 0}};
    const nfds_t nfds = port_.is_open() ? 2 : 1;
    const int r = ::poll(fds, nfds, static_cast<int>(wait));
    if (r <= 0) continue;
    if ((fds[0].revents & POLLIN) != 0) {
      uint64_t value = 0;
      const ssize_t n = ::read(wake_fd_, &value, sizeof(value));
      (void)n;
    }
    if (nfds == 2 && fds[1].revents != 0) {
      std::string error;
      const long got = port_.read(buf, sizeof(buf), 0, &error);
      if (got > 0) {
        session_->on_bytes(buf, static_cast<size_t>(got), now_ms());
      } else if (got < 0) {
        lose_line(error, now_ms());
      }
    }
  }
  if (port_.is_open()) {
    session_->send_neutral(now_ms(), wall_ms());
    port_.close();
  }
  publish_status(now_ms());
  keep_signing_state();
}

}  // namespace gateway
}  // namespace pasillo
