// The launch supervisor: fork/exec, prefixed output, restarts with back-off,
// ordered shutdown on a signal, /dev/shm clean-up.
#include "components/cli/launch/supervisor.hpp"

#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "components/cli/launch/shm_cleanup.hpp"

namespace pasillo {
namespace launch {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Child {
  const ProcessSpec* spec = nullptr;
  pid_t pid = -1;             ///< running process (and its group), -1 when not running
  int out_fd = -1;            ///< read end of its stdout+stderr pipe
  std::string partial;        ///< output after the last newline
  Clock::time_point started;  ///< when the running process was started
  int restarts = 0;           ///< restarts so far
  int consecutive = 0;        ///< restarts since it last ran for backoff.reset_after_s
  bool restart_pending = false;
  Clock::time_point restart_at;
  bool ended = false;  ///< exited and will not be restarted
  int status = 0;      ///< exit status of the last run (128 + signal)
};

class Supervisor {
 public:
  Supervisor(const LaunchFile& launch, const SupervisorOptions& options) : options_(options) {
    for (const ProcessSpec& spec : launch.processes) {
      Child child;
      child.spec = &spec;
      children_.push_back(child);
    }
  }

  int run() {
    shm_before_ = fastdds_shm_files();
    // Orphaned grandchildren come back to us, so none outlives the launch.
    ::prctl(PR_SET_CHILD_SUBREAPER, 1);
    sigset_t mask;
    sigemptyset(&mask);
    sigaddset(&mask, SIGINT);
    sigaddset(&mask, SIGTERM);
    sigaddset(&mask, SIGCHLD);
    sigprocmask(SIG_BLOCK, &mask, &old_mask_);
    signal_fd_ = ::signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
    if (signal_fd_ < 0) {
      log("cannot create a signalfd: " + std::string(std::strerror(errno)));
      return 1;
    }
    int result = start_all();
    if (result < 0) result = loop();
    stop_all();
    ::close(signal_fd_);
    sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
    const int removed = remove_orphan_shm_files(shm_before_);
    if (removed > 0) log("removed " + std::to_string(removed) + " Fast DDS file(s) from /dev/shm");
    log("stopped; exit status " + std::to_string(result));
    return result;
  }

 private:
  void log(const std::string& line) {
    std::fprintf(options_.out, "[launch] %s\n", line.c_str());
    std::fflush(options_.out);
  }

  // Starts every process in order, each once the previous one is ready.
  // Returns -1 when all run, else the launch's exit status.
  int start_all() {
    for (Child& child : children_) {
      if (!spawn(child)) return 1;
      if (child.spec->ready_path.empty()) continue;
      const Clock::time_point begin = Clock::now();
      struct stat st;
      while (::stat(child.spec->ready_path.c_str(), &st) != 0) {
        if (stopping_) return 0;
        if (child.pid < 0 || seconds_since(begin) > child.spec->ready_timeout_s) {
          log(child.spec->name + " did not create " + child.spec->ready_path + " within " +
              std::to_string(child.spec->ready_timeout_s) + " s");
          return 1;
        }
        wait_events(20);
      }
    }
    log("all " + std::to_string(children_.size()) + " processes started");
    return -1;
  }

  int loop() {
    while (!stopping_) {
      int timeout_ms = -1;
      for (Child& child : children_) {
        if (!child.restart_pending) continue;
        const double wait_s = -seconds_since(child.restart_at);
        if (wait_s <= 0) {
          child.restart_pending = false;
          ++child.restarts;
          if (!spawn(child)) return 1;
          continue;
        }
        const int ms = static_cast<int>(std::ceil(wait_s * 1000.0));
        timeout_ms = timeout_ms < 0 ? ms : std::min(timeout_ms, ms);
      }
      wait_events(timeout_ms);
    }
    return exit_status_;
  }

  bool spawn(Child& child) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
      log("cannot create a pipe for " + child.spec->name + ": " + std::strerror(errno));
      return false;
    }
    // Everything the child needs is built before fork (no allocation after it).
    std::vector<std::string> env_entries;
    for (char** e = environ; *e != nullptr; ++e) {
      const std::string entry(*e);
      const std::string key = entry.substr(0, entry.find('='));
      if (child.spec->env.count(key) == 0 && key != "PATH") env_entries.push_back(entry);
    }
    for (const auto& kv : child.spec->env) {
      if (kv.first != "PATH") env_entries.push_back(kv.first + "=" + kv.second);
    }
    std::string path = child.spec->env.count("PATH")
                           ? child.spec->env.at("PATH")
                           : (std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
    if (!options_.program_dir.empty()) path = options_.program_dir + ":" + path;
    env_entries.push_back("PATH=" + path);
    std::vector<char*> envp;
    for (std::string& e : env_entries) envp.push_back(&e[0]);
    envp.push_back(nullptr);
    std::vector<std::string> argv_copy = child.spec->argv;
    std::vector<char*> argv;
    for (std::string& a : argv_copy) argv.push_back(&a[0]);
    argv.push_back(nullptr);
    const std::string program = resolve(child.spec->argv[0], path);
    if (::access(program.c_str(), X_OK) != 0) {
      log(child.spec->name + ": cannot run '" + child.spec->argv[0] + "' (not found in " + path +
          ")");
      ::close(fds[0]);
      ::close(fds[1]);
      return false;
    }
    const std::string not_found = "cannot run '" + child.spec->argv[0] + "'\n";
    const pid_t parent = ::getpid();

    const pid_t pid = ::fork();
    if (pid < 0) {
      log("cannot fork for " + child.spec->name + ": " + std::strerror(errno));
      ::close(fds[0]);
      ::close(fds[1]);
      return false;
    }
    if (pid == 0) {
      ::setpgid(0, 0);
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent) ::_exit(127);
      ::dup2(fds[1], STDOUT_FILENO);
      ::dup2(fds[1], STDERR_FILENO);
      ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
      ::execve(program.c_str(), argv.data(), envp.data());
      if (::write(STDERR_FILENO, not_found.data(), not_found.size()) < 0) {
      }
      ::_exit(127);
    }
    ::setpgid(pid, pid);  // also from the parent, so kill(-pid) works at once
    ::close(fds[1]);
    ::fcntl(fds[0], F_SETFL, O_NONBLOCK);
    if (child.out_fd >= 0) drain(child, true);
    child.out_fd = fds[0];
    child.pid = pid;
    child.started = Clock::now();
    log("started " + child.spec->name + " (pid " + std::to_string(pid) +
        "): " + join(child.spec->argv));
    return true;
  }

  static std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
    return out;
  }

  // The file a program name runs: as given if it has a '/', else the first
  // executable match in `path` (the pasillo folder comes first).
  static std::string resolve(const std::string& name, const std::string& path) {
    if (name.find('/') != std::string::npos) return name;
    std::size_t begin = 0;
    while (begin <= path.size()) {
      const std::size_t end = std::min(path.find(':', begin), path.size());
      const std::string dir = path.substr(begin, end - begin);
      const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
      begin = end + 1;
    }
    return name;
  }

  // Waits up to timeout_ms for output or a signal and handles what came.
  void wait_events(int timeout_ms) {
    std::vector<pollfd> fds;
    fds.push_back({signal_fd_, POLLIN, 0});
    std::vector<Child*> owners;
    for (Child& child : children_) {
      if (child.out_fd < 0) continue;
      fds.push_back({child.out_fd, POLLIN, 0});
      owners.push_back(&child);
    }
    const int n = ::poll(fds.data(), fds.size(), timeout_ms);
    if (n <= 0) return;
    for (std::size_t i = 1; i < fds.size(); ++i) {
      if (fds[i].revents != 0) drain(*owners[i - 1], false);
    }
    if (fds[0].revents != 0) handle_signals();
  }

  // Prints complete lines of a child's output; `all` also the rest and closes.
  void drain(Child& child, bool all) {
    char buffer[4096];
    for (;;) {
      const ssize_t n = ::read(child.out_fd, buffer, sizeof(buffer));
      if (n > 0) {
        child.partial.append(buffer, static_cast<std::size_t>(n));
        std::size_t nl;
        while ((nl = child.partial.find('\n')) != std::string::npos) {
          std::fprintf(options_.out, "[%s] %s\n", child.spec->name.c_str(),
                       child.partial.substr(0, nl).c_str());
          child.partial.erase(0, nl + 1);
        }
        continue;
      }
      if (n == 0 || all || (errno != EAGAIN && errno != EINTR)) {
        if (!child.partial.empty()) {
          std::fprintf(options_.out, "[%s] %s\n", child.spec->name.c_str(), child.partial.c_str());
          child.partial.clear();
        }
        ::close(child.out_fd);
        child.out_fd = -1;
      }
      break;
    }
    std::fflush(options_.out);
  }

  void handle_signals() {
    signalfd_siginfo info;
    while (::read(signal_fd_, &info, sizeof(info)) == static_cast<ssize_t>(sizeof(info))) {
      if (info.ssi_signo == SIGCHLD) {
        reap();
      } else if (!stopping_) {
        log(std::string("received ") + (info.ssi_signo == SIGINT ? "SIGINT" : "SIGTERM") +
            ": stopping every process");
        stopping_ = true;
        exit_status_ = 0;
      }
    }
  }

  void reap() {
    int wstatus = 0;
    pid_t pid;
    while ((pid = ::waitpid(-1, &wstatus, WNOHANG)) > 0) {
      for (Child& child : children_) {
        if (child.pid != pid) continue;
        child.pid = -1;
        child.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
        const std::string how = WIFEXITED(wstatus)
                                    ? "exited with status " + std::to_string(WEXITSTATUS(wstatus))
                                    : "was killed by signal " + std::to_string(WTERMSIG(wstatus));
        // Members of its group (its own children) go with it.
        ::kill(-pid, SIGTERM);
        if (stopping_) {
          log(child.spec->name + " " + how);
          break;
        }
        handle_exit(child, how);
        break;
      }
    }
  }

  void handle_exit(Child& child, const std::string& how) {
    const ProcessSpec& spec = *child.spec;
    const bool failed = child.status != 0;
    const bool wants = spec.restart == RestartPolicy::kAlways ||
                       (spec.restart == RestartPolicy::kOnFailure && failed);
    const bool allowed = spec.max_restarts < 0 || child.restarts < spec.max_restarts;
    if (wants && allowed) {
      if (seconds_since(child.started) >= options_.backoff.reset_after_s) child.consecutive = 0;
      ++child.consecutive;
      const double delay = options_.backoff.delay_s(child.consecutive);
      child.restart_pending = true;
      child.restart_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(delay));
      char text[64];
      std::snprintf(text, sizeof(text), "%.1f", delay);
      log(spec.name + " " + how + "; restart " + std::to_string(child.restarts + 1) + " in " +
          text + " s");
      return;
    }
    child.ended = true;
    log(spec.name + " " + how + (wants ? "; no restarts left" : ""));
    if (spec.required) {
      log(spec.name + " is required: stopping the launch");
      stopping_ = true;
      exit_status_ = child.status;
    }
  }

  // Stops the running processes in reverse start order.
  void stop_all() {
    stopping_ = true;
    for (auto it = children_.rbegin(); it != children_.rend(); ++it) {
      Child& child = *it;
      child.restart_pending = false;
      if (child.pid < 0) continue;
      const pid_t group = child.pid;
      ::kill(-group, SIGTERM);
      const Clock::time_point begin = Clock::now();
      while (child.pid >= 0 && seconds_since(begin) < child.spec->stop_timeout_s) wait_events(20);
      if (child.pid >= 0) {
        log(child.spec->name + " ignored SIGTERM for " +
            std::to_string(child.spec->stop_timeout_s) + " s: SIGKILL");
        ::kill(-group, SIGKILL);
        while (child.pid >= 0) wait_events(20);
      }
      // Give what is left of its group a moment to follow, then SIGKILL it.
      const Clock::time_point left = Clock::now();
      while (::kill(-group, 0) == 0 && seconds_since(left) < 1.0) wait_events(20);
      ::kill(-group, SIGKILL);
    }
    wait_events(0);  // reap what SIGKILL ended
    for (Child& child : children_) {
      if (child.out_fd >= 0) drain(child, true);
    }
  }

  SupervisorOptions options_;
  std::vector<Child> children_;
  std::set<std::string> shm_before_;
  sigset_t old_mask_{};
  int signal_fd_ = -1;
  bool stopping_ = false;
  int exit_status_ = 0;
};

}  // namespace

double Backoff::delay_s(int consecutive) const {
  double delay = initial_s;
  for (int i = 1; i < consecutive && delay < max_s; ++i) delay *= 2.0;
  return std::min(delay, max_s);
}

int supervise(const LaunchFile& launch, const SupervisorOptions& options) {
  Supervisor supervisor(launch, options);
  return supervisor.run();
}

std::string executable_dir() {
  char buffer[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof(buffer) - 1);
  if (n <= 0) return "";
  const std::string exe(buffer, static_cast<std::size_t>(n));
  return exe.substr(0, exe.find_last_of('/'));
}

}  // namespace launch
}  // namespace pasillo
