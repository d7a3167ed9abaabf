// fork/exec, waitpid with a deadline, and /proc scans.
#include "components/cli/chaos/chaos_process.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace pasillo {
namespace cli {
namespace chaos {

namespace {

std::vector<char*> c_argv(const std::vector<std::string>& argv) {
  std::vector<char*> out;
  for (const std::string& a : argv) out.push_back(const_cast<char*>(a.c_str()));
  out.push_back(nullptr);
  return out;
}

}  // namespace

pid_t spawn(const std::vector<std::string>& argv, const std::string& log_path, std::string* error) {
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) {
    *error = log_path + ": " + std::strerror(errno);
    return -1;
  }
  std::vector<char*> args = c_argv(argv);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // A harness that dies (even by kill -9) takes the flight's processes with it.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    ::setpgid(0, 0);
    ::dup2(log, 1);
    ::dup2(log, 2);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, 0);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execv(args[0], args.data());
    std::fprintf(stderr, "cannot run %s: %s\n", args[0], std::strerror(errno));
    ::_exit(127);
  }
  ::close(log);
  if (pid < 0) {
    *error = std::string("fork: ") + std::strerror(errno);
    return -1;
  }
  ::setpgid(pid, pid);
  return pid;
}

int run_command(const std::vector<std::string>& argv, const std::string& input) {
  int in[2];
  if (::pipe2(in, O_CLOEXEC) != 0) return -1;
  std::vector<char*> args = c_argv(argv);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(in[0], 0);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, 1);
      ::dup2(null, 2);
    }
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  ::close(in[0]);
  if (pid < 0) {
    ::close(in[1]);
    return -1;
  }
  if (!input.empty()) (void)!::write(in[1], input.data(), input.size());
  ::close(in[1]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool wait_for(pid_t pid, double timeout_s, int* status) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    const pid_t r = ::waitpid(pid, status, WNOHANG);
    if (r == pid) return true;
    if (r < 0 && errno != EINTR) return true;  // not ours any more
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void stop_process(pid_t pid, double timeout_s) {
  if (pid <= 0) return;
  int status = 0;
  ::kill(-pid, SIGCONT);
  ::kill(-pid, SIGTERM);
  if (wait_for(pid, timeout_s, &status)) return;
  ::kill(-pid, SIGKILL);
  (void)wait_for(pid, 5.0, &status);
}

std::vector<ProcInfo> children_of(pid_t ppid) {
  std::vector<ProcInfo> out;
  DIR* d = ::opendir("/proc");
  if (d == nullptr) return out;
  while (dirent* e = ::readdir(d)) {
    char* end = nullptr;
    const long pid = std::strtol(e->d_name, &end, 10);
    if (end == e->d_name || *end != '\0') continue;
    std::ifstream stat("/proc/" + std::string(e->d_name) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 1));
    std::string state;
    long parent = 0;
    if (!(rest >> state >> parent) || parent != ppid || state == "Z") continue;
    ProcInfo p;
    p.pid = static_cast<pid_t>(pid);
    p.ppid = static_cast<pid_t>(parent);
    std::ifstream cmd("/proc/" + std::string(e->d_name) + "/cmdline");
    std::string arg;
    while (std::getline(cmd, arg, '\0')) p.argv.push_back(arg);
    out.push_back(p);
  }
  ::closedir(d);
  return out;
}

pid_t find_child(pid_t ppid, const std::string& program, const std::string& arg) {
  for (const ProcInfo& p : children_of(ppid)) {
    if (p.argv.empty()) continue;
    const std::string& a0 = p.argv[0];
    if (a0.size() < program.size() ||
        a0.compare(a0.size() - program.size(), program.size(), program) != 0) {
      continue;
    }
    if (arg.empty()) return p.pid;
    for (const std::string& a : p.argv) {
      if (a == arg) return p.pid;
    }
  }
  return 0;
}

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo
