// Child processes and /dev/shm hygiene for component tests.
#include "tests/kit/child_process.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>
#include <utility>

#include "tests/kit/foreign_program.hpp"
#include "tests/kit/time_scale.hpp"

extern char** environ;

namespace pasillo {
namespace kit {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> fastdds_shm_files() {
  std::vector<std::string> names;
  DIR* dir = opendir("/dev/shm");
  if (dir == nullptr) return names;
  while (dirent* e = readdir(dir)) {
    const std::string name = e->d_name;
    if (name.rfind("fastrtps_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0) {
      names.push_back(name);
    }
  }
  closedir(dir);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, std::vector<std::string> env,
                           std::string log_dir) {
  if (log_dir.empty()) {
    std::string templ = ::testing::TempDir() + "pasillo-child-XXXXXX";
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    if (mkdtemp(buf.data()) == nullptr) {
      ADD_FAILURE() << "mkdtemp failed: " << std::strerror(errno);
      return;
    }
    log_dir = buf.data();
    own_log_dir_ = log_dir;
  }
  static std::atomic<int> serial{0};
  const std::string base = log_dir + "/" + std::to_string(serial++);
  out_path_ = base + ".out";
  err_path_ = base + ".err";

  // Everything the child needs is built before fork: after it, in a process
  // with DDS threads, only async-signal-safe calls are allowed.
  argv = with_emulator(std::move(argv));  // an arm64 program of the cross build: under qemu
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  std::vector<std::string> environment;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    bool overridden = false;
    for (const std::string& add : env) overridden = overridden || add.rfind(name + "=", 0) == 0;
    if (!overridden) environment.push_back(entry);
  }
  environment.insert(environment.end(), env.begin(), env.end());
  std::vector<char*> envp;
  for (std::string& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    ADD_FAILURE() << "fork failed: " << std::strerror(errno);
    return;
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // an aborted test leaves no child running
    if (getppid() != parent) _exit(127);
    const int out = open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    if (out < 0 || err < 0 || in < 0) _exit(126);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    execve(args[0], args.data(), envp.data());
    _exit(127);
  }
  pid_ = pid;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !reaped_ && !terminate(5.0).has_value() && !reaped_) {
    ::kill(pid_, SIGKILL);
    wait_exit(5.0);
  }
  if (!own_log_dir_.empty()) {
    ::unlink(out_path_.c_str());
    ::unlink(err_path_.c_str());
    ::rmdir(own_log_dir_.c_str());
  }
}

void ChildProcess::signal(int signal_number) {
  if (pid_ > 0 && !reaped_) ::kill(pid_, signal_number);
}

std::optional<int> ChildProcess::wait_exit(double timeout_s) {
  if (pid_ <= 0) return std::nullopt;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(scaled(timeout_s));
  while (!reaped_) {
    const pid_t r = waitpid(pid_, &status_, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      break;
    }
    if (r < 0) return std::nullopt;
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status_;
}

std::optional<int> ChildProcess::terminate(double timeout_s) {
  signal(SIGTERM);
  const std::optional<int> status = wait_exit(timeout_s);
  if (!status.has_value()) {
    ::kill(pid_, SIGKILL);
    wait_exit(5.0);
    return std::nullopt;
  }
  if (!WIFEXITED(*status)) return std::nullopt;
  return WEXITSTATUS(*status);
}

bool ChildProcess::running() {
  return pid_ > 0 && !wait_exit(0.0).has_value();
}

std::string ChildProcess::stdout_text() const {
  return read_file(out_path_);
}
std::string ChildProcess::stderr_text() const {
  return read_file(err_path_);
}

ShmGuard::ShmGuard() : before_(fastdds_shm_files()) {}

ShmGuard::~ShmGuard() {
  for (const std::string& name : new_files()) ::unlink(("/dev/shm/" + name).c_str());
}

std::vector<std::string> ShmGuard::new_files() const {
  std::vector<std::string> now = fastdds_shm_files();
  std::vector<std::string> added;
  std::set_difference(now.begin(), now.end(), before_.begin(), before_.end(),
                      std::back_inserter(added));
  return added;
}

std::vector<std::string> component_env(int domain_id, const std::string& profiles_dir) {
  return {"ROS_DOMAIN_ID=" + std::to_string(domain_id), "PASILLO_PROFILES_DIR=" + profiles_dir};
}

void expect_refused(const std::vector<BadInvocation>& cases) {
  for (const BadInvocation& c : cases) {
    ChildProcess p(c.argv);
    const auto status = p.wait_exit(20.0);
    ASSERT_TRUE(status.has_value()) << c.argv[0] << " did not exit (" << c.expect << ")";
    EXPECT_TRUE(WIFEXITED(*status)) << c.expect;
    EXPECT_EQ(WEXITSTATUS(*status), 2) << c.expect;
    const std::string err = p.stderr_text();
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find(c.expect), std::string::npos) << err;
  }
}

bool wait_until(const std::function<bool()>& condition, double timeout_s) {
  const auto end =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(scaled(timeout_s));
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= end) return condition();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

int fresh_domain_id() {
  // Reserve the id for this process by binding the abstract unix socket
  // "pasillo-domain-<id>" (no file; freed when the process exits), so that
  // test processes running in parallel never share a domain.
  static std::atomic<int> next{static_cast<int>(getpid() % 200)};
  for (int tries = 0; tries < 200; ++tries) {
    const int id = 1 + next++ % 200;
    const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd < 0) break;
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    const std::string name = "pasillo-domain-" + std::to_string(id);
    std::memcpy(addr.sun_path + 1, name.data(), name.size());  // sun_path[0] = 0: abstract
    const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + name.size());
    if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), len) == 0) return id;  // fd kept open
    ::close(fd);
  }
  ADD_FAILURE() << "no free DDS domain id in 1..200";
  return 1;
}

}  // namespace kit
}  // namespace pasillo
