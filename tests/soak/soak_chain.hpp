// The processes of a soak: pasillo-firmware-host (companion) and
// pasillo-gateway (uart) on the two ends of a serial line made of two ptys
// joined in this process (tests/gateway/line_tap.hpp), pasillo-viewer
// --headless, pasillo-filter and pasillo-navigator (nd) on domain A, whose
// rt/scan the soak publishes itself; optionally pasillo-urg-emulator ->
// pasillo-laser on domain B. Started in that order, each once its
// predecessor is ready; stopped in the order that lets every counter be
// compared (navigator first, gateway before the firmware).
#ifndef PASILLO_TESTS_SOAK_SOAK_CHAIN_HPP
#define PASILLO_TESTS_SOAK_SOAK_CHAIN_HPP

#include <sys/types.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tests/gateway/line_tap.hpp"
#include "tests/kit/child_process.hpp"

namespace pasillo {
namespace soak {

struct ChainOptions {
  std::string run_dir;     ///< links, the PWM log and every child's log (under logs/NAME)
  std::string config_dir;  ///< deploy/config
  std::string urg_log;     ///< the emulator's log (exp1.dat)
  int domain = 0;          ///< the chain's DDS domain
  int laser_domain = -1;   ///< < 0: no laser driver and emulator
  std::string profiles_dir;
  std::string navigator_id = "nav_main";
};

/// What the children said at exit.
struct ChainFigures {
  std::map<std::string, std::string> stop_lines;  ///< name -> its counters line
  std::map<std::string, int> exit_codes;          ///< name -> exit code, -1 killed or a signal
  std::string recorder_log;  ///< pasillo record's log: its per-topic "summary topic=" lines
};

class SoakChain {
 public:
  explicit SoakChain(ChainOptions options);
  ~SoakChain();
  /// Starts every process; false with *error when one did not come up.
  bool start(std::string* error);
  /// Names and pids, in start order.
  std::vector<std::pair<std::string, pid_t>> processes() const;
  /// The first child that is no longer running, with how it ended; nullopt when all run.
  std::optional<std::string> ended();
  /// Stops every child (SIGTERM, then SIGKILL after 5 s) and collects what they said.
  ChainFigures stop();

 private:
  struct Child {
    std::string name;
    std::unique_ptr<kit::ChildProcess> process;
  };
  Child* find(const std::string& name);
  bool launch(const std::string& name, std::vector<std::string> argv, std::vector<std::string> env,
              std::string* error);

  ChainOptions o_;
  std::unique_ptr<test::LineTap> tap_;
  std::vector<Child> children_;
};

/// The integer after `key` (e.g. "commands=" or "messages good ") in the last line of `text`
/// holding `marker`; -1 when absent.
int64_t counter_in(const std::string& text, const std::string& marker, const std::string& key);

}  // namespace soak
}  // namespace pasillo

#endif  // PASILLO_TESTS_SOAK_SOAK_CHAIN_HPP
