// The application's tasks: reception, decode, navigation and XBee, and the
// yaw output they share.
#include "firmware/app/app.hpp"

#include "core/common/math.hpp"
#include "core/nav/obstacle_sectors.hpp"
#include "core/scip/ranges.hpp"

namespace pasillo {
namespace firmware {

namespace link = core::link;

namespace {

// Bytes moved per SCI read [bytes].
constexpr size_t kReadChunk = 64u;

// Metres to whole centimetres, saturated to the link's int16 [cm].
int16_t to_cm(float m) {
  const float cm = m * 100.0f + (m < 0.0f ? -0.5f : 0.5f);
  if (!(cm > -32768.0f)) return static_cast<int16_t>(-32768);
  if (!(cm < 32767.0f)) return static_cast<int16_t>(32767);
  return static_cast<int16_t>(cm);
}

// The laser SCI as the SCIP session's port.
class LaserPort : public core::scip::SessionPort {
 public:
  explicit LaserPort(hal::SciPort& sci) : sci_(sci) {}
  size_t write(const uint8_t* data, size_t n) override { return sci_.write(data, n); }
  bool set_baud(uint32_t baud) override { return sci_.set_baud(baud); }

 private:
  hal::SciPort& sci_;
};

}  // namespace

App::App(const FirmwareConfig& config, const hal::Hal& hal)
    : config_(config),
      hal_(hal),
      started_(false),
      timing_(),
      tasks_(),
      boot_ms_(0u),
      state_(),
      data_(),
      navigation_(),
      failsafe_(config.failsafe),
      laser_ranges_(),
      laser_(config.laser, laser_ranges_, kMaxReadings),
      metres_(),
      decoded_seq_(0u),
      unwrapper_(),
      nd_workspace_(),
      pipeline_(core::PipelineConfig{config.median, config.nav, core::ScanIntervalConfig()},
                nd_workspace_, nullptr),
      nav_result_(),
      navigated_seq_(0u),
      link_(config.link, config.signing),
      last_telemetry_ms_(0u),
      sent_summary_seq_(0u) {}

core::ConfigCheck App::start() {
  started_ = false;
  if (hal_.clock == nullptr) return core::ConfigCheck::fail("hal.clock", "is missing");
  if (hal_.link == nullptr) return core::ConfigCheck::fail("hal.link", "is missing");
  if (hal_.yaw_pwm == nullptr) return core::ConfigCheck::fail("hal.yaw_pwm", "is missing");
  const core::ConfigCheck check = config_.validate();
  if (!check.is_ok()) return check;
  if (config_.mode == link::FirmwareMode::kStandalone && hal_.laser == nullptr) {
    return core::ConfigCheck::fail("hal.laser", "is missing (standalone mode needs the laser SCI)");
  }
  if (compute_pwm_timing(config_.pwm.sysclkout_hz, config_.pwm.frequency_hz, &timing_) !=
      core::Status::kOk) {
    return core::ConfigCheck::fail("pwm.frequency_hz", "no ePWM prescaler fits");
  }
  if (make_task_set(config_, &tasks_) != core::Status::kOk) {
    return core::ConfigCheck::fail("laser.baud", "gives no scan timing for the laser steps");
  }
  // The failsafe trips early by its reaction, so the pin is neutral by timeout_ms.
  const uint32_t trip_ms = failsafe_trip_age_ms(config_, tasks_);
  if (trip_ms == 0u) {
    return core::ConfigCheck::fail("failsafe.timeout_ms",
                                   "must exceed the failsafe reaction (xbee period + deadline + "
                                   "one PWM frame)");
  }
  FailsafeConfig trip = config_.failsafe;
  trip.timeout_ms = trip_ms;
  failsafe_ = Failsafe(trip);
  const uint32_t now = hal_.clock->now_ms();
  boot_ms_ = now;
  last_telemetry_ms_ = now;
  const hal::EpwmSetup setup = make_epwm_setup(timing_, config_.pwm.neutral_us);
  hal_.yaw_pwm->configure(setup);
  {
    hal::GateLock lock(hal_.gate);
    state_.mode = config_.mode;
    state_.pulse_us = config_.pwm.neutral_us;
    state_.cmpa = setup.cmpa;
    state_.flags = link::kTelemetryFailsafe;
    state_.setpoint_age_ms = 0xFFFFu;
    state_.laser_state = link::LaserStateCode::kUninitialised;
    if (config_.mode == link::FirmwareMode::kCompanion) {
      state_.laser_state = config_.companion_start_sending ? link::LaserStateCode::kSending
                                                           : link::LaserStateCode::kStopped;
    } else if (config_.laser.autostart) {
      laser_.command(link::LaserAction::kInit, now);
      push_action(link::LaserAction::kStart);
    }
  }
  started_ = true;
  return core::ConfigCheck::ok();
}

// ---- Laser reception (prio 4) ----------------------------------------------

bool App::laser_task() {
  if (!started_ || config_.mode != link::FirmwareMode::kStandalone) return false;
  const uint32_t now = hal_.clock->now_ms();
  {
    hal::GateLock lock(hal_.gate);
    // Commands wait while the driver is busy with an init, so init + start in a row work.
    while (state_.pending_count > 0u && !laser_.initialising()) {
      const link::LaserAction action = state_.pending[state_.pending_head];
      state_.pending_head = static_cast<uint8_t>((state_.pending_head + 1u) % kPendingActions);
      --state_.pending_count;
      if (!laser_.command(action, now)) ++state_.commands_rejected;
    }
  }
  uint8_t buffer[kReadChunk];
  bool worked = false;
  for (int i = 0; i < 32; ++i) {
    const size_t n = hal_.laser->read(buffer, sizeof(buffer));
    if (n == 0u) break;
    laser_.receive(buffer, n, now, *this);
    worked = true;
  }
  LaserPort port(*hal_.laser);
  laser_.poll(now, port);
  {
    hal::GateLock lock(hal_.gate);
    state_.laser_state = laser_.state();
  }
  return worked;
}

void App::on_scan(const core::scip::ScanDelivery& scan) {
  if (scan.count > kMaxReadings) return;
  {
    hal::GateLock lock(hal_.gate);
    for (size_t i = 0; i < scan.count; ++i) {
      data_.raw[i] = scan.raw[i] > 0xFFFFu ? static_cast<uint16_t>(0xFFFFu)
                                           : static_cast<uint16_t>(scan.raw[i]);
    }
    data_.raw_count = scan.count;
    data_.geometry = *scan.geometry;
    data_.raw_sensor_ms = scan.sensor_ms;
    data_.raw_received_ms = scan.received_ms;
    ++data_.raw_seq;
  }
  if (hal_.decode_wake != nullptr) hal_.decode_wake->post();
}

// ---- Decode (prio 3) -------------------------------------------------------

bool App::decode_task() {
  if (!started_) return false;
  size_t count = 0u;
  core::scip::ScanGeometry geometry;
  uint32_t sensor_ms = 0u;
  uint32_t received_ms = 0u;
  uint32_t seq = 0u;
  {
    // Short critical section: take the raw scan and the filtered buffer.
    hal::GateLock lock(hal_.gate);
    if (data_.raw_seq == decoded_seq_) return false;
    if (data_.filtered_owner != DataServer::kOwnerNone) return false;  // retried when released
    data_.filtered_owner = DataServer::kOwnerDecode;
    seq = data_.raw_seq;
    decoded_seq_ = seq;
    count = data_.raw_count;
    geometry = data_.geometry;
    sensor_ms = data_.raw_sensor_ms;
    received_ms = data_.raw_received_ms;
    for (size_t i = 0; i < count; ++i) metres_[i] = core::scip::raw_to_metres(data_.raw[i]);
  }
  const core::ScanView view = {metres_,
                               count,
                               geometry.angle_min_rad,
                               geometry.angle_increment_rad,
                               geometry.range_min_m,
                               geometry.range_max_m};
  const bool ok = pipeline_.filter(view, data_.filtered, kMaxReadings) == core::Status::kOk;
  // Every received scan is unwrapped (wraps are seen); the interval is the navigator's.
  const int64_t stamp_ms = static_cast<int64_t>(unwrapper_.unwrap(sensor_ms));
  {
    hal::GateLock lock(hal_.gate);
    data_.filtered_owner = DataServer::kOwnerNone;
    if (ok) {
      data_.filtered_geometry = geometry;
      data_.filtered_count = count;
      data_.filtered_stamp_ms = stamp_ms;
      data_.filtered_received_ms = received_ms;
      data_.filtered_seq = seq;
    }
  }
  if (ok && hal_.navigation_wake != nullptr) hal_.navigation_wake->post();
  return true;
}

// ---- Navigation (prio 2) ---------------------------------------------------

bool App::navigation_task() {
  if (!started_) return false;
  const uint32_t start_us = hal_.clock->now_us();
  core::ScanView view;
  int64_t stamp_ms = 0;
  {
    hal::GateLock lock(hal_.gate);
    if (data_.filtered_seq == navigated_seq_) return false;
    if (data_.filtered_owner != DataServer::kOwnerNone) return false;
    data_.filtered_owner = DataServer::kOwnerNavigation;
    navigated_seq_ = data_.filtered_seq;
    view.range_m = data_.filtered;
    view.count = data_.filtered_count;
    view.angle_min_rad = data_.filtered_geometry.angle_min_rad;
    view.angle_increment_rad = data_.filtered_geometry.angle_increment_rad;
    view.range_min_m = data_.filtered_geometry.range_min_m;
    view.range_max_m = data_.filtered_geometry.range_max_m;
    stamp_ms = data_.filtered_stamp_ms;
  }
  // The navigator runs outside the gate: the filtered buffer is ours until released.
  const core::Status s = pipeline_.navigate(view, stamp_ms, &nav_result_);
  const uint32_t elapsed_us = hal_.clock->now_us() - start_us;
  // What the ground station shows of this scan: the obstacles inside R (docs/LINK.md).
  core::Point2 points[link::kMaxObstaclePoints];
  const size_t point_count =
      s == core::Status::kOk
          ? core::nearest_per_sector(view, config_.nav.safety_radius_m, link::kMaxObstaclePoints,
                                     points, link::kMaxObstaclePoints)
          : 0u;
  const uint32_t now = hal_.clock->now_ms();
  bool decode_waiting = false;
  {
    hal::GateLock lock(hal_.gate);
    data_.filtered_owner = DataServer::kOwnerNone;
    decode_waiting = data_.raw_seq != decoded_seq_;
    if (s == core::Status::kOk) {
      navigation_.yaw_rad = nav_result_.yaw_rad;
      navigation_.summary.axis_rad = nav_result_.axis.valid ? nav_result_.axis.angle_rad : 0.0f;
      navigation_.summary.yaw_rad = nav_result_.yaw_rad;
      navigation_.summary.confidence = nav_result_.axis.valid ? nav_result_.axis.confidence : 0.0f;
      navigation_.summary.compute_us =
          elapsed_us > 0xFFFFu ? static_cast<uint16_t>(0xFFFFu) : static_cast<uint16_t>(elapsed_us);
      navigation_.summary.situation = static_cast<uint8_t>(nav_result_.situation);
      navigation_.summary.method = static_cast<uint8_t>(nav_result_.method);
      navigation_.obstacles.count = static_cast<uint8_t>(point_count);
      for (size_t i = 0; i < point_count; ++i) {
        navigation_.obstacles.point[i].x_cm = to_cm(points[i].x);
        navigation_.obstacles.point[i].y_cm = to_cm(points[i].y);
      }
      ++navigation_.summary_seq;
      failsafe_.on_valid_setpoint(now);
      update_output(now);
    }
  }
  if (decode_waiting && hal_.decode_wake != nullptr) hal_.decode_wake->post();
  return true;
}

// ---- XBee (prio 1) ---------------------------------------------------------

bool App::xbee_task() {
  if (!started_) return false;
  bool worked = false;
  uint8_t buffer[kReadChunk];
  for (int i = 0; i < 16; ++i) {
    const size_t n = hal_.link->read(buffer, sizeof(buffer));
    if (n == 0u) break;
    worked = true;
    const uint32_t now = hal_.clock->now_ms();
    for (size_t k = 0; k < n; ++k) {
      link::Message msg;
      if (link_.feed(buffer[k], now, &msg)) handle_message(msg, now);
    }
  }
  const uint32_t now = hal_.clock->now_ms();
  link_.poll(now);
  uint32_t summary_seq = 0u;
  link::NavSummary summary = link::NavSummary();
  link::NavObstacles obstacles = link::NavObstacles();
  {
    hal::GateLock lock(hal_.gate);
    update_output(now);
    summary_seq = navigation_.summary_seq;
    summary = navigation_.summary;
    obstacles = navigation_.obstacles;
  }
  if (summary_seq != sent_summary_seq_) {
    sent_summary_seq_ = summary_seq;
    link::Message msg;
    // The scan's obstacles first: the gateway pairs them with the summary that follows.
    msg.type = link::MessageType::kNavObstacles;
    msg.flags = 0u;
    msg.sequence = 0u;
    msg.nav_obstacles = obstacles;
    link_.send(msg);
    msg.type = link::MessageType::kNavSummary;
    msg.flags = 0u;
    msg.sequence = 0u;
    msg.nav_summary = summary;
    link_.send(msg);
    worked = true;
  }
  if (now - last_telemetry_ms_ >= config_.link.telemetry_period_ms) {
    last_telemetry_ms_ = now;
    send_telemetry(now);
    worked = true;
  }
  if (link_.flush(*hal_.link) > 0u) worked = true;
  return worked;
}

void App::handle_message(const link::Message& msg, uint32_t now_ms) {
  switch (msg.type) {
    case link::MessageType::kYawSetpoint: {
      hal::GateLock lock(hal_.gate);
      if (config_.mode != link::FirmwareMode::kCompanion) {
        ++state_.setpoints_ignored;
        return;
      }
      navigation_.yaw_rad = msg.yaw_setpoint.yaw_rad;
      failsafe_.on_valid_setpoint(now_ms, msg.yaw_setpoint.age_ms);
      update_output(now_ms);
      return;
    }
    case link::MessageType::kHeartbeat: {
      link::Message reply;
      reply.type = link::MessageType::kHeartbeat;
      reply.flags = 0u;
      reply.sequence = 0u;
      reply.heartbeat.sender_ms = uptime_ms(now_ms);
      reply.heartbeat.echo_ms = msg.heartbeat.sender_ms;
      link_.send(reply);
      return;
    }
    case link::MessageType::kLaserCommand: {
      hal::GateLock lock(hal_.gate);
      if (config_.mode == link::FirmwareMode::kCompanion) {
        apply_companion_action(msg.laser_command.action);
      } else {
        push_action(msg.laser_command.action);
      }
      return;
    }
    default: return;
  }
}

void App::apply_companion_action(link::LaserAction action) {
  // The laser is the companion board's: the state machine alone, gate held.
  switch (action) {
    case link::LaserAction::kInit: state_.laser_state = link::LaserStateCode::kStopped; break;
    case link::LaserAction::kStart:
      if (state_.laser_state == link::LaserStateCode::kUninitialised) {
        ++state_.commands_rejected;
      } else {
        state_.laser_state = link::LaserStateCode::kSending;
      }
      break;
    case link::LaserAction::kStop:
      if (state_.laser_state == link::LaserStateCode::kUninitialised) {
        ++state_.commands_rejected;
      } else {
        state_.laser_state = link::LaserStateCode::kStopped;
      }
      break;
  }
}

void App::push_action(link::LaserAction action) {
  if (state_.pending_count >= kPendingActions) {
    ++state_.commands_rejected;
    return;
  }
  state_.pending[(state_.pending_head + state_.pending_count) % kPendingActions] = action;
  ++state_.pending_count;
}

void App::update_output(uint32_t now_ms) {
  const bool state_ok = state_.laser_state == link::LaserStateCode::kSending;
  const FailsafeDecision d = failsafe_.evaluate(now_ms, state_ok);
  const uint16_t pulse =
      d.drive ? yaw_to_pulse_us(config_.pwm, navigation_.yaw_rad) : config_.pwm.neutral_us;
  state_.flags = d.flags;
  state_.setpoint_age_ms = d.age_ms;
  if (pulse != state_.pulse_us) {
    const uint16_t cmpa = pulse_to_cmpa(timing_, static_cast<float>(pulse));
    hal_.yaw_pwm->set_compare_a(cmpa);
    state_.pulse_us = pulse;
    state_.cmpa = cmpa;
  }
}

void App::send_telemetry(uint32_t now_ms) {
  link::Message msg;
  msg.type = link::MessageType::kFirmwareTelemetry;
  msg.flags = 0u;
  msg.sequence = 0u;
  {
    hal::GateLock lock(hal_.gate);
    msg.firmware_telemetry.mode = state_.mode;
    msg.firmware_telemetry.laser_state = state_.laser_state;
    msg.firmware_telemetry.flags = state_.flags;
    msg.firmware_telemetry.pulse_us = state_.pulse_us;
    msg.firmware_telemetry.setpoint_age_ms = state_.setpoint_age_ms;
    msg.firmware_telemetry.watchdog_trips = failsafe_.trips();
  }
  msg.firmware_telemetry.frames_good = link_.stats().messages_good;
  msg.firmware_telemetry.frames_bad = link_.stats().bad();
  msg.firmware_telemetry.uptime_ms = uptime_ms(now_ms);
  link_.send(msg);
}

void App::step() {
  laser_task();
  decode_task();
  navigation_task();
  xbee_task();
}

AppStatus App::status() {
  AppStatus s;
  hal::GateLock lock(hal_.gate);
  s.mode = state_.mode;
  s.laser_state = state_.laser_state;
  s.pulse_us = state_.pulse_us;
  s.cmpa = state_.cmpa;
  s.flags = state_.flags;
  s.setpoint_age_ms = state_.setpoint_age_ms;
  s.watchdog_trips = failsafe_.trips();
  s.yaw_rad = navigation_.yaw_rad;
  s.scans_received = data_.raw_seq;
  s.scans_navigated = navigation_.summary_seq;
  s.commands_rejected = state_.commands_rejected;
  s.setpoints_ignored = state_.setpoints_ignored;
  s.uptime_ms = started_ ? uptime_ms(hal_.clock->now_ms()) : 0u;
  return s;
}

}  // namespace firmware
}  // namespace pasillo
