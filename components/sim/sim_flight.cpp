// SimFlight: sets up the ptys, the firmware app and DDS, then runs the real-time
// loop (poll <= 2 ms, firmware step, vehicle steps due, judge, publish).
#include "components/sim/sim_flight.hpp"

#include <fcntl.h>

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "components/common/dds/topics.hpp"
#include "components/sim/sim_messages.hpp"
#include "components/sim/sim_scan_source.hpp"
#include "core/link/messages.hpp"

namespace pasillo {
namespace simproc {

namespace {

using SteadyClock = std::chrono::steady_clock;

double seconds(SteadyClock::duration d) {
  return std::chrono::duration<double>(d).count();
}

sim::VehicleConfig vehicle_config(const sim::Scenario& scenario, double speed_m_s) {
  sim::VehicleConfig c = scenario.vehicle;
  if (speed_m_s >= 0.0) c.speed_m_s = speed_m_s;
  return c;
}

}  // namespace

SimFlight::SimFlight(sim::Scenario scenario, const firmware::FirmwareConfig& firmware,
                     SimFlightOptions options, dds::NodeOptions node_options,
                     std::shared_ptr<spdlog::logger> log)
    : scenario_(std::move(scenario)),
      firmware_config_(firmware),
      options_(std::move(options)),
      node_options_(std::move(node_options)),
      log_(std::move(log)),
      vehicle_config_(vehicle_config(scenario_, options_.speed_m_s)),
      vehicle_(vehicle_config_, scenario_.start, options_.seed),
      judge_(scenario_, options_.time_limit_s, sim::footprint_radius_m(firmware.nav)),
      pose_(std::make_shared<SharedPose>(scenario_.start)) {
  firmware_config_.mode = options_.standalone ? core::link::FirmwareMode::kStandalone
                                              : core::link::FirmwareMode::kCompanion;
  if (options_.standalone) firmware_config_.laser.autostart = true;
  judge_.observe(sim::Vec2{scenario_.start.x, scenario_.start.y}, 0.0);
}

SimFlight::~SimFlight() {
  if (emulator_thread_.joinable()) {
    const uint64_t one = 1;
    (void)!::write(emulator_stop_fd_, &one, sizeof one);
    emulator_thread_.join();
  }
  if (emulator_stop_fd_ >= 0) ::close(emulator_stop_fd_);
  if (trajectory_ != nullptr) std::fclose(trajectory_);
}

// "sim: real-time factor": flight time over wall time in a 5 s window, against
// diagnostics::SimDiagnosticsConfig's defaults.
void SimFlight::add_diagnostics() {
  diagnostics_ = std::make_unique<diagnostics::DiagnosticsPublisher>(
      *node_, diagnostics::node_name_of(node_options_), diagnostics::host_name());
  diagnostics_->add("real-time factor", [this](diagnostics::StatusBuilder& b) {
    const diagnostics::SimDiagnosticsConfig limits;
    const double now = std::chrono::duration<double>(SteadyClock::now().time_since_epoch()).count();
    // The window starts with the flight: the wait before it is no slowness.
    const uint64_t steps = flying_.load() ? steps_window_.update(now, steps_flown_.load()) : 0;
    const double span = flying_.load() ? steps_window_.span_s() : 0.0;
    const double factor = span > 0.0 ? static_cast<double>(steps) * options_.step_s / span : 0.0;
    char text[96];
    std::snprintf(text, sizeof text, "real-time factor %.3f", factor);
    if (!flying_.load()) {
      b.summary(diagnostics::Level::kOk, "waiting for the first set-point");
    } else if (span < 2.0) {
      b.summary(diagnostics::Level::kOk, "measuring");
    } else if (std::fabs(factor - 1.0) >= limits.rtf_error) {
      b.summary(diagnostics::Level::kError, text);
    } else if (std::fabs(factor - 1.0) >= limits.rtf_warn) {
      b.summary(diagnostics::Level::kWarn, text);
    } else {
      b.summary(diagnostics::Level::kOk, text);
    }
    b.add("real_time_factor", factor, 3);
    b.add("steps", steps_flown_.load());
    b.add("step_s", options_.step_s, 4);
    b.add("rtf_warn", static_cast<double>(limits.rtf_warn), 2);
    b.add("rtf_error", static_cast<double>(limits.rtf_error), 2);
  });
  diagnostics_->start();
}

void SimFlight::open() {
  std::string error;
  if (!options_.trajectory_path.empty()) {
    trajectory_ = std::fopen(options_.trajectory_path.c_str(), "w");
    if (trajectory_ == nullptr) {
      throw SetupError("--trajectory " + options_.trajectory_path + ": cannot be written");
    }
    std::fprintf(trajectory_,
                 "t_s,x_m,y_m,yaw_rad,yaw_rate_rad_s,pulse_us,setpoint_yaw_rad,clearance_m,"
                 "min_clearance_m,progress,failsafe\n");
  }
  if (!link_pty_.open(options_.link_baud, options_.link, &error)) {
    throw SetupError("--link " + options_.link + ": " + error);
  }

  node_ = std::make_unique<dds::Node>(node_options_);
  state_writer_ = node_->make_writer<dds::SimStateTopic>();
  world_writer_ = node_->make_writer<dds::SimWorldTopic>();
  add_diagnostics();
  start_param_server();
  world_writer_->write(
      make_world_message(scenario_, options_.label, sim::footprint_radius_m(firmware_config_.nav)));
  node_->make_reader<dds::NavTelemetryTopic>(
      [this](const pasillo::msg::NavTelemetry& m, const eprosima::fastdds::dds::SampleInfo&) {
        navigator_seen_.store(true);
        if (m.situation() != static_cast<uint8_t>(core::Situation::kBlocked)) return;
        std::lock_guard<std::mutex> lock(nav_mutex_);
        if (!blocked_pending_) {
          blocked_pending_ = true;
          blocked_yaw_rad_ = m.yaw_rad();
        }
      });

  link_sci_ = std::make_unique<firmware::host::FdSciPort>(link_pty_.master_fd());
  firmware::hal::SciPort* link_port = link_sci_.get();
  if (chaos()) {
    chaos_epoch_ = std::chrono::steady_clock::now();
    ChaosMonitorConfig monitor_config;
    monitor_config.neutral_us = firmware_config_.pwm.neutral_us;
    monitor_ = std::make_unique<ChaosMonitor>(monitor_config);
    faulty_link_ = std::make_unique<FaultyLinkPort>(
        *link_sci_, options_.seed * 7919u + 17u,
        [this](const core::link::Message& m) {
          const bool navigator =
              m.yaw_setpoint.situation != static_cast<uint8_t>(core::Situation::kNoValidData);
          // The stamp is the scan's, on this host's wall clock (low 32 bits of epoch ms).
          const uint32_t wall_ms =
              static_cast<uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
          const double age_s =
              static_cast<double>(static_cast<int32_t>(wall_ms - m.yaw_setpoint.stamp_ms)) / 1e3;
          monitor_->on_setpoint(
              since_start_s(), m.yaw_setpoint.stamp_ms, navigator,
              firmware::yaw_to_pulse_us(firmware_config_.pwm, m.yaw_setpoint.yaw_rad), age_s);
        },
        firmware_config_.signing);
    link_port = faulty_link_.get();
    if (!options_.chaos_fifo.empty() && !control_.open(options_.chaos_fifo, &error)) {
      throw SetupError("--chaos-fifo " + options_.chaos_fifo + ": " + error);
    }
  }
  firmware::PwmTiming timing{};
  if (firmware::compute_pwm_timing(firmware_config_.pwm.sysclkout_hz,
                                   firmware_config_.pwm.frequency_hz,
                                   &timing) != core::Status::kOk) {
    throw SetupError("--config: pwm: no ePWM time base fits");
  }
  pwm_ = std::make_unique<sim::PulseEpwm>(timing, firmware_config_.pwm.neutral_us);

  start_emulator();
  if (options_.standalone) {
    // The firmware's laser SCI is the emulator's pty, as on the vehicle.
    const int flags =
        laser_port_.open(emulator_->client_path(), firmware_config_.laser.baud, &error)
            ? ::fcntl(laser_port_.fd(), F_GETFL, 0)
            : -1;
    if (flags < 0 || ::fcntl(laser_port_.fd(), F_SETFL, flags | O_NONBLOCK) != 0) {
      throw SetupError("standalone: cannot open the laser pty " + emulator_->client_path() + ": " +
                       error);
    }
    laser_sci_ = std::make_unique<firmware::host::FdSciPort>(laser_port_.fd());
  }
  firmware::hal::Hal hal{&clock_, link_port, laser_sci_.get(), pwm_.get(),
                         &gate_,  nullptr,   nullptr};
  app_ = std::make_unique<firmware::App>(firmware_config_, hal);
  if (!options_.external_firmware_log.empty()) {
    if (options_.standalone) throw SetupError("--external-firmware-log: companion mode only");
    external_ = std::make_unique<ExternalFirmwarePulse>(options_.external_firmware_log,
                                                        firmware_config_.pwm.neutral_us);
  }
  const core::ConfigCheck started = app_->start();
  if (!started.is_ok()) {
    throw SetupError(std::string("--config: ") + started.field + ": " + started.reason);
  }
  log_->info("ready scenario={} seed={} laser={} link={} speed_m_s={} time_limit_s={}",
             options_.label, options_.seed, emulator_->client_path(), link_pty_.client_path(),
             vehicle_config_.speed_m_s, judge_.time_limit_s());
}

void SimFlight::start_emulator() {
  std::string error;
  auto source = std::make_unique<SimScanSource>(std::make_shared<const sim::World>(scenario_.world),
                                                scenario_.sensor, options_.seed, pose_);
  scan_source_ = source.get();
  urg::UrgEmulatorOptions emulator_options;
  emulator_options.pty_link = options_.laser_link;
  const long period_ms = std::lround(scenario_.sensor.scan_period_s * 1000.0);
  emulator_options.scan_period_ms =
      static_cast<int>(std::clamp(period_ms, 1L, static_cast<long>(urg::kMaxScanPeriodMs)));
  emulator_ = std::make_unique<urg::UrgEmulator>(emulator_options, std::move(source));
  if (!emulator_->open(&error))
    throw SetupError("--laser-link " + options_.laser_link + ": " + error);
  if (emulator_stop_fd_ < 0) emulator_stop_fd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (emulator_stop_fd_ < 0) throw SetupError("cannot create an eventfd");
  emulator_done_.store(false);
  emulator_thread_ = std::thread([this] {
    emulator_code_.store(emulator_->run(emulator_stop_fd_));
    emulator_done_.store(true);
  });
}

void SimFlight::stop_emulator() {
  // The device goes away: the emulator closes its pty (the laser driver sees a hang-up).
  const uint64_t one = 1;
  (void)!::write(emulator_stop_fd_, &one, sizeof one);
  emulator_thread_.join();
  uint64_t drained = 0;
  (void)!::read(emulator_stop_fd_, &drained, sizeof drained);
  scans_before_ += scan_source_ != nullptr ? scan_source_->scans() : 0;
  scan_source_ = nullptr;
  emulator_.reset();
  emulator_done_.store(false);
}

void SimFlight::start_param_server() {
  params::ParamServerOptions options;
  options.node = "sim";
  options.table = &kSimLiveParams;
  options.read_only = sim_read_only(options_.pilot);
  params::ParamHooks<SimLiveParams> hooks;
  hooks.validate = [](const SimLiveParams& p) { return p.validate(); };
  hooks.apply = [this](const SimLiveParams& next) { apply_live_params(next); };
  const SimLiveParams initial{vehicle_config_, scenario_.sensor, options_.pilot_config};
  try {
    params_ = std::make_unique<params::ParamServer>(*node_, options, initial, hooks, log_);
  } catch (const dds::DdsError& e) {  // e.g. permissions issued before rt/param_*
    log_->warn("params_unavailable error={}", e.what());
  }
}

void SimFlight::apply_live_params(const SimLiveParams& next) {
  // On a DDS thread: the flight loop takes it within a pass; before run() or after the
  // flight it stays pending (taken when the loop runs).
  std::unique_lock<std::mutex> lock(live_mutex_);
  live_pending_ = next;
  if (!live_cv_.wait_for(lock, std::chrono::milliseconds(500), [&] { return !live_pending_; })) {
    log_->info("params_pending (the flight loop is not running)");
  }
}

void SimFlight::take_live_params() {
  std::lock_guard<std::mutex> lock(live_mutex_);
  if (!live_pending_) return;
  const SimLiveParams& p = *live_pending_;
  vehicle_config_.speed_m_s = p.vehicle.speed_m_s;
  if (!pilot_) vehicle_.set_speed(p.vehicle.speed_m_s);  // with --pilot: read only
  scenario_.sensor = p.sensor;                           // a restarted emulator keeps it
  if (scan_source_ != nullptr) scan_source_->set_noise(p.sensor);
  log_->info(
      "params_applied speed_m_s={} sigma_near_m={} sigma_relative={} spurious_rate={} "
      "error_rate={}",
      p.vehicle.speed_m_s, p.sensor.sigma_near_m, p.sensor.sigma_relative, p.sensor.spurious_rate,
      p.sensor.error_rate);
  live_pending_.reset();
  live_cv_.notify_all();
}

double SimFlight::since_start_s() const {
  return seconds(SteadyClock::now() - chaos_epoch_);
}

void SimFlight::apply_chaos(const ChaosCommand& c, double t_s) {
  monitor_->on_fault(c.id, c.kind, t_s, c.duration_s);
  log_->info("chaos fault id={} kind={} duration_ms={:.0f} t_s={:.3f}", c.id, c.kind,
             c.duration_s * 1e3, t_s);
  if (c.kind == "laser_hangup" && !laser_down_ && !options_.standalone) {
    stop_emulator();
    laser_down_ = true;
    laser_back_s_ = t_s + c.duration_s;
  } else if (c.kind == "laser_noise" && emulator_) {
    emulator_->set_line_noise(true);
    noise_end_s_ = t_s + c.duration_s;
  } else if (c.kind.compare(0, 5, "link_") == 0) {
    LinkFault f = LinkFault::kNone;
    if (c.kind == "link_corrupt") f = LinkFault::kCorrupt;
    if (c.kind == "link_drop") f = LinkFault::kDrop;
    if (c.kind == "link_duplicate") f = LinkFault::kDuplicate;
    if (c.kind == "link_silence") f = LinkFault::kSilence;
    if (c.kind == "link_replay") f = LinkFault::kReplay;
    faulty_link_->set_fault(f);
    link_fault_end_s_ = t_s + c.duration_s;
  }
}

void SimFlight::lift_chaos(double t_s) {
  if (laser_down_ && t_s >= laser_back_s_) {
    start_emulator();
    laser_down_ = false;
    log_->info("chaos laser pty back t_s={:.3f}", t_s);
  }
  if (noise_end_s_ >= 0.0 && t_s >= noise_end_s_) {
    if (emulator_) emulator_->set_line_noise(false);
    noise_end_s_ = -1.0;
  }
  if (link_fault_end_s_ >= 0.0 && t_s >= link_fault_end_s_) {
    faulty_link_->set_fault(LinkFault::kNone);
    link_fault_end_s_ = -1.0;
  }
}

void SimFlight::write_chaos_report(const FlightReport& report) const {
  if (options_.chaos_report.empty()) return;
  std::FILE* f = std::fopen(options_.chaos_report.c_str(), "w");
  if (f == nullptr) {
    log_->error("--chaos-report {}: cannot be written", options_.chaos_report);
    return;
  }
  const ChaosFindings& c = monitor_->findings();
  const LinkFaultStats& l = faulty_link_->stats();
  std::fprintf(
      f,
      "findings fresh=%u old=%u stale=%u foreign=%u outages=%u late_neutral=%u "
      "already_neutral=%u stalls=%u late_skips=%llu "
      "pilot_takeovers=%u pilot_s=%.2f corrupted=%llu dropped=%llu duplicated=%llu "
      "silenced=%llu replayed=%llu refused=%llu\n",
      c.fresh_commands, c.old_commands, c.stale_commands, c.foreign_pulses, c.outages,
      c.late_neutral, c.already_neutral, c.stalls,
      static_cast<unsigned long long>(report.late_skips), report.pilot_takeovers, report.pilot_s,
      static_cast<unsigned long long>(l.corrupted), static_cast<unsigned long long>(l.dropped),
      static_cast<unsigned long long>(l.duplicated), static_cast<unsigned long long>(l.silenced),
      static_cast<unsigned long long>(l.replayed),
      static_cast<unsigned long long>(l.setpoints_refused));
  for (double v : c.neutral_latency_s) std::fprintf(f, "neutral %.4f\n", v);
  for (double v : c.command_age_s) std::fprintf(f, "age %.4f\n", v);
  for (double v : c.stale_age_s) std::fprintf(f, "stale_age %.4f\n", v);
  for (double v : c.stalled_latency_s) std::fprintf(f, "stalled_neutral %.4f\n", v);
  for (const FaultOutcome& o : c.faults) {
    std::fprintf(f, "fault %u %s %.3f %.3f %d %d %.4f\n", o.id, o.kind.c_str(), o.start_s, o.end_s,
                 o.outage ? 1 : 0, o.recovered ? 1 : 0, o.recovery_s);
  }
  std::fclose(f);
}

double SimFlight::flown_pulse_us() const {
  return external_ ? static_cast<double>(external_->pulse_us()) : pwm_->pulse_us();
}

bool SimFlight::firmware_failsafe() const {
  if (external_) return external_->failsafe();
  return (app_->status().flags & core::link::kTelemetryFailsafe) != 0;
}

void SimFlight::publish_state(bool flying) {
  fill_state_message(options_.label, options_.seed, vehicle_.state(),
                     flying ? vehicle_config_.speed_m_s : 0.0, flown_pulse_us(), judge_.status(),
                     &state_msg_);
  state_writer_->write(state_msg_);
}

void SimFlight::write_row() {
  if (trajectory_ == nullptr) return;
  const sim::VehicleState& v = vehicle_.state();
  const FlightStatus& s = judge_.status();
  const firmware::AppStatus a = app_->status();
  std::fprintf(trajectory_, "%.3f,%.4f,%.4f,%.4f,%.4f,%.1f,%.4f,%.4f,%.4f,%.4f,%d\n", s.time_s,
               v.pose.x, v.pose.y, v.pose.yaw, v.yaw_rate_rad_s, flown_pulse_us(),
               static_cast<double>(a.yaw_rad), s.clearance_m, s.min_clearance_m, s.progress,
               firmware_failsafe() ? 1 : 0);
}

void SimFlight::take_navigation() {
  bool blocked = false;
  double yaw = 0.0;
  if (options_.standalone) {
    // The firmware's own navigator: its last result, once per navigated scan.
    const uint32_t navigated = app_->status().scans_navigated;
    if (navigated == navigated_seen_) return;
    navigated_seen_ = navigated;
    const core::NavResult& r = app_->last_navigation();
    if (r.situation != core::Situation::kBlocked) return;
    const sim::Pose p = vehicle_.state().pose;
    judge_.on_navigation(static_cast<uint8_t>(core::Situation::kBlocked), r.yaw_rad,
                         sim::Vec2{p.x, p.y});
    return;
  }
  {
    std::lock_guard<std::mutex> lock(nav_mutex_);
    blocked = blocked_pending_;
    yaw = blocked_yaw_rad_;
    blocked_pending_ = false;
  }
  if (!blocked) return;
  const sim::Pose p = vehicle_.state().pose;
  judge_.on_navigation(static_cast<uint8_t>(core::Situation::kBlocked), yaw, sim::Vec2{p.x, p.y});
}

FlightReport SimFlight::run(int stop_fd) {
  FlightReport report;
  const auto step = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(options_.step_s));
  const auto publish_period = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(options_.publish_period_s));
  const auto wall_start = SteadyClock::now();
  bool flying = !(options_.wait_for_link_s > 0.0);
  SteadyClock::time_point run_start = wall_start;
  SteadyClock::time_point next_step = wall_start + step;
  SteadyClock::time_point next_publish = wall_start;
  sim::PwmDrivenVehicle driven(*pwm_, vehicle_);
  if (options_.pilot && monitor_) {
    pilot_ = std::make_unique<PilotModel>(options_.pilot_config, vehicle_config_.speed_m_s);
  }
  if (!flying) {
    log_->info("holding still until the first set-point (at most {} s)", options_.wait_for_link_s);
  }

  while (!judge_.status().finished) {
    pollfd fds[3] = {pollfd{link_pty_.master_fd(), POLLIN, 0}, pollfd{stop_fd, POLLIN, 0},
                     pollfd{control_.fd(), POLLIN, 0}};
    ::poll(fds, control_.fd() >= 0 ? 3 : 2, 2);
    if ((fds[1].revents & POLLIN) != 0) {
      report.interrupted = true;
      break;
    }
    take_live_params();
    app_->step();
    if (external_) external_->poll();
    const auto now = SteadyClock::now();
    if (monitor_) {
      const double t = seconds(now - chaos_epoch_);
      monitor_->tick(t, app_->status().pulse_us);
      for (const ChaosCommand& c : control_.take()) apply_chaos(c, t);
      lift_chaos(t);
    }
    if (!flying) {
      // The gateway sends neutral set-points before any rt/yaw_cmd: the flight starts once the
      // firmware drives its output and a navigator is steering.
      if (!firmware_failsafe() && (options_.standalone || navigator_seen_.load())) {
        flying = true;
        flying_ = true;
        run_start = now;
        next_step = now + step;
        report.wait_s = seconds(now - wall_start);
        log_->info("first set-point after {:.2f} s: the flight starts", report.wait_s);
      } else if (seconds(now - wall_start) > options_.wait_for_link_s) {
        judge_.fail("no_setpoint");
        log_->error("no valid set-point within --wait-for-link-s {}", options_.wait_for_link_s);
      }
    } else {
      int caught_up = 0;
      while (next_step <= now && !judge_.status().finished) {
        if (pilot_) {
          // The pilot watches the ground station's alarms; in control, it brakes and holds
          // the heading (the firmware's pulse no longer reaches the autopilot).
          pilot_->step(static_cast<double>(report.steps) * options_.step_s, options_.step_s,
                       !monitor_->steering());
          vehicle_.set_speed(pilot_->speed_m_s(), pilot_->in_control() ? 0.0 : 1.0);
          vehicle_.step(pilot_->in_control() ? firmware_config_.pwm.neutral_us : flown_pulse_us(),
                        options_.step_s);
        } else if (external_) {
          vehicle_.step(external_->pulse_us(), options_.step_s);
        } else {
          driven.step(options_.step_s);
        }
        ++report.steps;
        ++steps_flown_;
        const sim::Pose p = vehicle_.state().pose;
        pose_->set(p);
        judge_.observe(sim::Vec2{p.x, p.y}, static_cast<double>(report.steps) * options_.step_s);
        next_step += step;
        if (++caught_up > 50) {  // more than 0.5 s behind: do not race to catch up
          ++report.late_skips;
          next_step = now + step;
          break;
        }
      }
      take_navigation();
    }
    if (!laser_down_ && emulator_done_.load() && !judge_.status().finished) {
      judge_.fail("laser_emulator_failed");
      log_->error("the emulated URG-04LX stopped with status {}", emulator_code_.load());
    }
    if (now >= next_publish || judge_.status().finished) {
      publish_state(flying);
      if (flying) write_row();
      next_publish += publish_period;
      if (next_publish < now) next_publish = now + publish_period;
    }
  }
  const auto end = SteadyClock::now();
  if (judge_.status().finished) {
    // The last state is best effort: repeat it so that a reader does not miss "finished".
    for (int i = 0; i < 5; ++i) {
      publish_state(flying);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  report.status = judge_.status();
  report.wall_s = flying ? seconds(end - run_start) : 0.0;
  report.realtime_factor = report.wall_s > 0.0
                               ? static_cast<double>(report.steps) * options_.step_s / report.wall_s
                               : 0.0;
  report.scans = scans_before_ + (scan_source_ != nullptr ? scan_source_->scans() : 0);
  if (pilot_) {
    report.pilot_takeovers = pilot_->takeovers();
    report.pilot_s = pilot_->control_s();
  }
  if (monitor_) {
    monitor_->finish(seconds(end - chaos_epoch_));
    write_chaos_report(report);
  }
  report.pwm_writes = pwm_->writes();
  report.setpoints = app_->link_stats().messages_good;
  report.watchdog_trips = app_->status().watchdog_trips;
  if (external_) {  // the firmware that flew: its pulse reports and failsafe entries
    report.pwm_writes = external_->reports();
    report.watchdog_trips = static_cast<uint16_t>(external_->trips());
  }
  if (trajectory_ != nullptr) std::fflush(trajectory_);
  return report;
}

}  // namespace simproc
}  // namespace pasillo
