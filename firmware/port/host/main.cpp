// pasillo-firmware-host: the firmware app on Linux, its SCI ports on serial
// devices or ptys, its yaw PWM written as CSV. One thread runs the tasks in
// priority order after every poll() wake-up (at least every 2 ms).
#include <fcntl.h>
#include <poll.h>
#include <signal.h>

#include <cstdio>
#include <memory>
#include <string>

#include "components/common/link_key_file.hpp"
#include "components/common/serial/serial_port.hpp"
#include "firmware/app/app.hpp"
#include "firmware/port/host/firmware_config_loader.hpp"
#include "firmware/port/host/host_hal.hpp"
#include "firmware/port/host/host_options.hpp"

namespace {

volatile sig_atomic_t g_stop = 0;

void on_signal(int) {
  g_stop = 1;
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "pasillo-firmware-host: %s\n", message.c_str());
  return 2;
}

/// "unsigned=0 unknown_link=0 bad_tag=3 replay=1 crc=0 ..." of the message rejections.
std::string reject_counts(const pasillo::firmware::LinkStats& ls) {
  std::string out;
  for (size_t i = 0; i < pasillo::core::link::kMessageRejectCount; ++i) {
    if (!out.empty()) out += ' ';
    out += pasillo::core::link::message_reject_name(
        static_cast<pasillo::core::link::MessageReject>(i));
    out += '=' + std::to_string(ls.message_rejects[i]);
  }
  return out;
}

bool make_non_blocking(int fd) {
  const int flags = fcntl(fd, F_GETFL, 0);
  return flags >= 0 && fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pasillo;
  using namespace pasillo::firmware;
  host::HostOptions options;
  std::string error;
  if (!host::parse_host_options(argc, argv, &options, &error)) return usage_error(error);
  if (options.help) {
    std::fputs(host::host_usage(), stdout);
    return 0;
  }
  FirmwareConfig config;
  if (!options.config_file.empty()) {
    try {
      config = host::load_firmware_config(options.config_file);
    } catch (const host::FirmwareConfigError& e) {
      return usage_error(e.what());
    }
  }
  if (options.mode_given) config.mode = options.mode;
  if (!options.link_key.empty()) {
    if (!pasillo::load_link_key(options.link_key, config.signing.key, &error)) {
      return usage_error("option --link-key: " + error);
    }
    config.signing.enabled = true;
  }
  const bool standalone = config.mode == core::link::FirmwareMode::kStandalone;
  if (standalone && options.laser_device.empty()) {
    return usage_error("standalone mode needs --laser DEVICE");
  }
  const core::ConfigCheck check = config.validate();
  if (!check.is_ok()) return usage_error(std::string(check.field) + ": " + check.reason);

  serial::SerialPort link_port;
  if (!link_port.open(options.link_device, options.baud, &error)) return usage_error(error);
  serial::SerialPort laser_port;
  if (standalone && !laser_port.open(options.laser_device, options.baud, &error)) {
    return usage_error(error);
  }
  if (!make_non_blocking(link_port.fd()) || (standalone && !make_non_blocking(laser_port.fd()))) {
    return usage_error("cannot make the serial devices non-blocking");
  }
  host::CsvPwm pwm;
  if (!pwm.open(options.pwm_log, &error)) return usage_error(error);

  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  signal(SIGPIPE, SIG_IGN);

  host::MonotonicClock clock;
  host::FdSciPort link_sci(link_port.fd());
  host::FdSciPort laser_sci(standalone ? laser_port.fd() : -1);
  host::NoGate gate;
  hal::Hal hal{&clock, &link_sci, standalone ? &laser_sci : nullptr, &pwm, &gate, nullptr, nullptr};
  std::unique_ptr<App> app(new App(config, hal));
  const core::ConfigCheck started = app->start();
  if (!started.is_ok()) return usage_error(std::string(started.field) + ": " + started.reason);
  const PwmTiming& t = app->pwm_timing();
  std::printf(
      "pasillo-firmware-host: mode %s, link %s%s%s, ePWM HSPCLKDIV=%u CLKDIV=%u "
      "TBPRD=%u (%.4f Hz)\n",
      standalone ? "standalone" : "companion", options.link_device.c_str(),
      standalone ? ", laser " : "", standalone ? options.laser_device.c_str() : "",
      kHspClkDivValues[t.hspclkdiv_code], 1u << t.clkdiv_code, t.tbprd, t.actual_frequency_hz);
  if (config.signing.enabled) {
    std::printf("pasillo-firmware-host: link signing on (link id %u, accepts link id %u only)\n",
                config.signing.link_id, config.signing.peer_link_id);
  } else {
    std::printf("pasillo-firmware-host: link signing off\n");
  }
  for (uint8_t& b : config.signing.key) b = 0;  // the app keeps only the HMAC pad states
  std::fflush(stdout);

  bool link_lost_reported = false;
  uint32_t logged_rejects = 0;
  uint32_t last_reject_log_ms = clock.now_ms();
  bool laser_lost_reported = false;
  while (g_stop == 0) {
    pollfd fds[2];
    nfds_t n = 0;
    if (!link_sci.failed()) fds[n++] = pollfd{link_sci.fd(), POLLIN, 0};
    if (standalone && !laser_sci.failed()) fds[n++] = pollfd{laser_sci.fd(), POLLIN, 0};
    poll(fds, n, 2);
    app->step();
    if (link_sci.failed() && !link_lost_reported) {
      std::fprintf(stderr, "pasillo-firmware-host: link device %s lost\n",
                   options.link_device.c_str());
      link_lost_reported = true;
    }
    // Rejected messages (a rogue radio, noise): at most one line a second.
    const LinkStats& live = app->link_stats();
    uint32_t rejects = 0;
    for (uint32_t c : live.message_rejects) rejects += c;
    const uint32_t now_ms = clock.now_ms();
    if (rejects != logged_rejects && now_ms - last_reject_log_ms >= 1000u) {
      std::fprintf(stderr, "pasillo-firmware-host: messages rejected %u (last %s): %s\n", rejects,
                   core::link::message_reject_name(app->last_message_reject()),
                   reject_counts(live).c_str());
      logged_rejects = rejects;
      last_reject_log_ms = now_ms;
    }
    if (laser_sci.failed() && !laser_lost_reported) {
      std::fprintf(stderr, "pasillo-firmware-host: laser device %s lost\n",
                   options.laser_device.c_str());
      laser_lost_reported = true;
    }
  }
  const AppStatus s = app->status();
  const LinkStats& ls = app->link_stats();
  std::fprintf(stderr,
               "pasillo-firmware-host: stopped; messages good %u bad %u (frames %u), "
               "watchdog trips %u, scans %u navigated %u, pwm rows %llu\n",
               ls.messages_good, ls.bad(), ls.frame_rejects, s.watchdog_trips, s.scans_received,
               s.scans_navigated, static_cast<unsigned long long>(pwm.rows()));
  std::fprintf(stderr, "pasillo-firmware-host: messages rejected by reason: %s\n",
               reject_counts(ls).c_str());
  return 0;
}
