// Starts a component process for a test, and makes sure it ends: by SIGTERM
// when asked, by SIGKILL of its pid if it is still running at destruction.
#ifndef PASILLO_TESTS_KIT_CHILD_PROCESS_HPP
#define PASILLO_TESTS_KIT_CHILD_PROCESS_HPP

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace pasillo {
namespace kit {

/// One child process with its stdout and stderr captured in files.
class ChildProcess {
 public:
  /// Starts argv[0] (a path) with argv; `env` entries "NAME=value" are added
  /// to the environment. Output goes to files under `log_dir` (default: a
  /// fresh temporary folder). Fails the calling test with a message when
  /// the program cannot be started.
  explicit ChildProcess(std::vector<std::string> argv, std::vector<std::string> env = {},
                        std::string log_dir = "");
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// The child's pid, or -1 when it could not be started.
  pid_t pid() const { return pid_; }
  /// Sends `signal` to the child's pid (only while it runs).
  void signal(int signal_number);
  /// Waits up to `timeout_s` (times time_scale()) for the child to end; its wait status if it did
  /// [s].
  std::optional<int> wait_exit(double timeout_s);
  /// SIGTERM, then up to `timeout_s` for a clean exit; the exit code, or
  /// nullopt if it had to be killed or died by a signal [s].
  std::optional<int> terminate(double timeout_s = 5.0);
  /// True while the child has not ended.
  bool running();
  /// What the child wrote so far.
  std::string stdout_text() const;
  std::string stderr_text() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::string out_path_;
  std::string err_path_;
  std::string own_log_dir_;  // removed at destruction when this process made it
};

/// Remembers the Fast DDS shared-memory files present at construction and
/// removes, at destruction, those that appeared since (left by processes
/// that did not shut down cleanly).
class ShmGuard {
 public:
  ShmGuard();
  ~ShmGuard();
  /// Fast DDS files in /dev/shm that appeared since construction.
  std::vector<std::string> new_files() const;

 private:
  std::vector<std::string> before_;
};

/// The environment entries that put a child component on `domain_id` with the
/// Fast DDS profiles of `profiles_dir` (ROS_DOMAIN_ID, PASILLO_PROFILES_DIR).
std::vector<std::string> component_env(int domain_id, const std::string& profiles_dir);

/// A command line that must be refused: exit status 2 with one line on stderr
/// that contains `expect`.
struct BadInvocation {
  std::vector<std::string> argv;
  std::string expect;
};
/// Runs every invocation and checks it (GoogleTest expectations naming the case).
void expect_refused(const std::vector<BadInvocation>& cases);

/// Polls `condition` every 5 ms until it holds or `timeout_s` (times time_scale()) passes;
/// its last value [s].
bool wait_until(const std::function<bool()>& condition, double timeout_s);

/// A DDS domain id in 1..200 that no other process of this machine holds:
/// reserved for this process's lifetime (an abstract unix socket); each call
/// gives a new one.
int fresh_domain_id();

}  // namespace kit
}  // namespace pasillo

#endif  // PASILLO_TESTS_KIT_CHILD_PROCESS_HPP
