// The chaos harness's control channel into pasillo-sim: a FIFO of lines
// "fault ID KIND DURATION_MS". Kinds the simulator performs itself (the laser's
// pty hang-up and line noise, the link's corruption, loss, duplication and
// silence) start at once and end after the duration; any other kind (a process
// the harness signals) is only marked, so that the monitor times its recovery.
#ifndef PASILLO_COMPONENTS_SIM_CHAOS_CONTROL_HPP
#define PASILLO_COMPONENTS_SIM_CHAOS_CONTROL_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace pasillo {
namespace simproc {

/// One fault announced by the harness.
struct ChaosCommand {
  uint32_t id = 0;
  std::string kind;
  double duration_s = 0.0;  ///< [s]
};

/// Parses one line; false (out untouched) for anything else than "fault ID KIND DURATION_MS".
bool parse_chaos_line(const std::string& line, ChaosCommand* out);

/// The FIFO's reading end, non-blocking (opened read-write so that it never sees end of file).
class ChaosControl {
 public:
  ChaosControl() = default;
  ~ChaosControl();
  ChaosControl(const ChaosControl&) = delete;
  ChaosControl& operator=(const ChaosControl&) = delete;

  /// Opens the FIFO at path (it must exist); one-line *error.
  bool open(const std::string& path, std::string* error);
  /// The file descriptor to poll, -1 when closed.
  int fd() const { return fd_; }
  /// Reads what is there; complete lines parsed into commands (bad lines skipped).
  std::vector<ChaosCommand> take();

 private:
  int fd_ = -1;
  std::string pending_;
};

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_CHAOS_CONTROL_HPP
