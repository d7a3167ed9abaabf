// `pasillo-urg-emulator`: a virtual Hokuyo URG-04LX on a pseudo-terminal,
// replaying a recorded log over SCIP 2.0.
#include <CLI/CLI.hpp>

#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "components/common/cli_checks.hpp"
#include "components/common/serial/serial_port.hpp"
#include "components/urg_emulator/log_scan_source.hpp"
#include "components/urg_emulator/urg_emulator.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

int bad_input(const std::string& message) {
  std::fprintf(stderr, "pasillo-urg-emulator: error: %s (see --help)\n", message.c_str());
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  using pasillo::urg::UrgEmulatorOptions;
  CLI::App app{"pasillo-urg-emulator: a virtual Hokuyo URG-04LX (SCIP 2.0) on a pseudo-terminal"};
  UrgEmulatorOptions options;
  std::string log_path;
  app.add_option("--log", log_path,
                 "recorded log to replay in a loop (BreezySLAM .dat, CARMEN, CSV)")
      ->required();
  app.add_option("--device", options.device, "serve this serial device instead of a new pty");
  app.add_option("--pty-link", options.pty_link, "make this path a symlink to the pty");
  app.add_option("--baud", options.baud, "power-on bit rate [bit/s] (default 19200)");
  app.add_flag("--realtime-wire", options.realtime_wire,
               "pace output at the wire time of the current bit rate (10 bits per byte)");
  app.add_option("--corrupt-rate", options.corrupt_rate,
                 "probability per scan reply of one wrong data-line checksum")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--garbage-rate", options.garbage_rate,
                 "probability per reply of random bytes before it")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--drop-rate", options.drop_rate, "probability per byte of it being dropped")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--hangup-after-s", options.hangup_after_s,
                 "close the device after this many seconds (device loss) [s]")
      ->check(pasillo::cli_checks::non_negative());
  app.add_option("--seed", options.seed, "seed of the fault injection")
      ->check(pasillo::cli_checks::unsigned_integer());
  app.add_flag("--verbose", options.verbose, "one debug line per client command on stderr");
  app.add_option("--scan-period-ms", options.scan_period_ms,
                 "time between scans [ms] (default 100, the URG-04LX; faster for benchmarks)")
      ->check(CLI::Range(1, pasillo::urg::kMaxScanPeriodMs));
  app.add_option("--timing-log", options.timing_log,
                 "write one line per scan reply: 'sensor_timestamp_ms monotonic_ns' (the "
                 "CLOCK_MONOTONIC time after its last byte was written)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return bad_input(e.what());
  }
  if (!pasillo::serial::is_supported_baud(options.baud)) {
    return bad_input("--baud " + std::to_string(options.baud) + " is not a supported rate");
  }
  if (!options.device.empty() && !options.pty_link.empty()) {
    return bad_input("--pty-link needs a pty, not --device");
  }

  std::string error;
  std::unique_ptr<pasillo::urg::LogScanSource> source =
      pasillo::urg::LogScanSource::open(log_path, &error);
  if (!source) return bad_input(error);
  const std::size_t scans = source->size();
  const char* format = pasillo::logs::log_format_name(source->format());

  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigaddset(&mask, SIGHUP);
  if (sigprocmask(SIG_BLOCK, &mask, nullptr) != 0) {
    std::fprintf(stderr, "pasillo-urg-emulator: error: cannot block signals\n");
    return kExitFailure;
  }
  signal(SIGPIPE, SIG_IGN);
  const int stop_fd = signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
  if (stop_fd < 0) {
    std::fprintf(stderr, "pasillo-urg-emulator: error: cannot create a signalfd\n");
    return kExitFailure;
  }

  int code = kExitOk;
  {
    pasillo::urg::UrgEmulator emulator(options, std::move(source));
    if (!emulator.open(&error)) {
      std::fprintf(stderr, "pasillo-urg-emulator: error: %s\n", error.c_str());
      close(stop_fd);
      return kExitFailure;
    }
    std::printf("pasillo-urg-emulator: URG-04LX on %s at %u baud, replaying %s (%zu scans, %s)\n",
                emulator.client_path().c_str(), options.baud, log_path.c_str(), scans, format);
    std::fflush(stdout);
    code = emulator.run(stop_fd);
  }
  close(stop_fd);
  return code;
}
