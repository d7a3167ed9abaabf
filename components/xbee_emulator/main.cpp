// pasillo-xbee-emulator: a pair of virtual XBee radios in API mode on two
// pseudo-terminals, joined by a lossy virtual RF channel, until SIGINT/SIGTERM.
// Exit status: 0 after a signal, 2 for a bad option, 1 for an I/O error.
#include <CLI/CLI.hpp>

#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "components/common/serial/serial_port.hpp"
#include "components/xbee_emulator/xbee_emulator.hpp"

namespace {

constexpr const char* kName = "pasillo-xbee-emulator";

int bad_input(const std::string& message) {
  std::fprintf(stderr, "%s: %s (see --help)\n", kName, message.c_str());
  return 2;
}

bool parse_address(const std::string& text, uint64_t* out) {
  if (text.empty() || text.size() > 18 || text[0] == '-') return false;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 16);
  if (*end != '\0') return false;
  *out = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "A pair of virtual XBee radios (API mode 1/2) on two ptys joined by a lossy RF "
      "channel: Transmit Request 0x10 -> Receive Packet 0x90 + Transmit Status 0x8B; "
      "AT commands AP, SH, SL, MY, ID, CH answered with 0x88.",
      kName};
  pasillo::xbee::XbeeEmulatorOptions options;
  options.b.address64 = 0x0013A20040000002ull;
  options.b.address16 = 0x0002u;
  std::string a_addr;
  std::string b_addr;
  std::string r_addr;
  options.r.address64 = 0x0013A200400000EEull;
  options.r.address16 = 0x00EEu;
  int api_mode = 2;
  app.add_option("--a-link", options.a_link, "make this path a symlink to radio A's pty");
  app.add_option("--b-link", options.b_link, "make this path a symlink to radio B's pty");
  app.add_option("--a-addr", a_addr, "radio A's 64-bit address, hex (default 0013A20040000001)");
  app.add_option("--b-addr", b_addr, "radio B's 64-bit address, hex (default 0013A20040000002)");
  app.add_option("--rogue-link", options.rogue_link,
                 "add a third radio R, a promiscuous sniffer and injector on the same channel, "
                 "and make this path a symlink to its pty (tests of link signing)");
  app.add_option("--rogue-addr", r_addr,
                 "radio R's 64-bit address, hex (default 0013A200400000EE)");
  app.add_option("--api-mode", api_mode, "AP of both radios at power-on: 1 or 2 (default 2)")
      ->check(CLI::Range(1, 2));
  app.add_option("--baud", options.baud, "pty rate [bit/s] (default 115200)");
  app.add_option("--loss", options.loss, "probability that an RF packet is lost, 0..1")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--seed", options.seed, "seed of the loss draws (default 1)");
  app.add_flag("--verbose", options.verbose, "one line per RF packet on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return bad_input(e.what());
  }
  if (!a_addr.empty() && !parse_address(a_addr, &options.a.address64)) {
    return bad_input("--a-addr " + a_addr + ": not a 64-bit hex address");
  }
  if (!b_addr.empty() && !parse_address(b_addr, &options.b.address64)) {
    return bad_input("--b-addr " + b_addr + ": not a 64-bit hex address");
  }
  if (!r_addr.empty() && !parse_address(r_addr, &options.r.address64)) {
    return bad_input("--rogue-addr " + r_addr + ": not a 64-bit hex address");
  }
  options.rogue = !options.rogue_link.empty();
  if (options.rogue &&
      (options.r.address64 == options.a.address64 || options.r.address64 == options.b.address64)) {
    return bad_input("--rogue-addr must differ from --a-addr and --b-addr");
  }
  if (options.a.address64 == options.b.address64) {
    return bad_input("--a-addr and --b-addr must differ");
  }
  if (!pasillo::serial::is_supported_baud(options.baud)) {
    return bad_input("--baud " + std::to_string(options.baud) + " is not a supported rate");
  }
  const auto mode = static_cast<pasillo::core::link::ApiMode>(api_mode);
  options.a.api_mode = mode;
  options.b.api_mode = mode;
  options.r.api_mode = mode;

  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigaddset(&mask, SIGHUP);
  if (sigprocmask(SIG_BLOCK, &mask, nullptr) != 0) {
    std::fprintf(stderr, "%s: error: cannot block signals\n", kName);
    return 1;
  }
  signal(SIGPIPE, SIG_IGN);
  const int stop_fd = signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
  if (stop_fd < 0) {
    std::fprintf(stderr, "%s: error: cannot create a signalfd\n", kName);
    return 1;
  }
  int code = 0;
  {
    pasillo::xbee::XbeeEmulator emulator(options);
    std::string error;
    if (!emulator.open(&error)) {
      std::fprintf(stderr, "%s: error: %s\n", kName, error.c_str());
      close(stop_fd);
      return 1;
    }
    std::printf("%s: radio A %016llX on %s, radio B %016llX on %s, API mode %d, loss %.3f\n", kName,
                static_cast<unsigned long long>(options.a.address64),
                emulator.client_path(0).c_str(),
                static_cast<unsigned long long>(options.b.address64),
                emulator.client_path(1).c_str(), api_mode, options.loss);
    if (options.rogue) {
      std::printf("%s: rogue radio R %016llX (promiscuous) on %s\n", kName,
                  static_cast<unsigned long long>(options.r.address64),
                  emulator.client_path(2).c_str());
    }
    std::fflush(stdout);
    code = emulator.run(stop_fd);
    std::fprintf(stderr, "%s: stopped %s\n", kName, emulator.stats_line().c_str());
  }
  close(stop_fd);
  return code;
}
