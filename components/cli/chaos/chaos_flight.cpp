// fly(): start the world and the chain, inject the faults on the wall clock,
// wait for the sim's verdict, stop everything, collect findings and leftovers.
#include "components/cli/chaos/chaos_flight.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "components/cli/chaos/chaos_process.hpp"
#include "components/cli/launch/shm_cleanup.hpp"

namespace pasillo {
namespace cli {
namespace chaos {

namespace {

using Clock = std::chrono::steady_clock;

volatile sig_atomic_t g_stop = 0;

// A fresh per-flight link key: 32 bytes of /dev/urandom as 64 hex digits, mode 0600.
bool write_link_key(const std::string& path, std::string* error) {
  unsigned char key[32];
  std::ifstream random("/dev/urandom", std::ios::binary);
  if (!random.read(reinterpret_cast<char*>(key), sizeof(key))) {
    *error = "/dev/urandom: cannot be read";
    return false;
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    *error = path + ": " + std::strerror(errno);
    return false;
  }
  char hex[65];
  for (size_t i = 0; i < sizeof(key); ++i) std::snprintf(hex + 2 * i, 3, "%02x", key[i]);
  hex[64] = '\n';
  const bool ok = ::write(fd, hex, sizeof(hex)) == static_cast<ssize_t>(sizeof(hex));
  ::close(fd);
  if (!ok) *error = path + ": short write";
  return ok;
}

bool exists(const std::string& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0;
}

std::string read_all(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// key=value of the last "summary outcome=" line of the sim's log.
std::map<std::string, std::string> sim_summary(const std::string& log) {
  std::map<std::string, std::string> kv;
  const size_t at = log.rfind("summary outcome=");
  if (at == std::string::npos) return kv;
  std::istringstream line(log.substr(at + 8, log.find('\n', at) - at - 8));
  std::string word;
  while (line >> word) {
    const size_t eq = word.find('=');
    if (eq != std::string::npos) kv[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return kv;
}

struct TargetProgram {
  const char* program;
  const char* arg;
};

TargetProgram target_of(const std::string& target) {
  if (target == "laser") return {"pasillo-laser", ""};
  if (target == "filter") return {"pasillo-filter", ""};
  if (target == "nav_active") return {"pasillo-navigator", "nav_active"};
  if (target == "nav_standby") return {"pasillo-navigator", "nav_standby"};
  if (target == "gateway") return {"pasillo-gateway", ""};
  return {"pasillo-viewer", ""};
}

// A flight in progress.
class Flight {
 public:
  Flight(const FlightPlan& plan, const FlightEnvironment& env, FlightResult* result)
      : plan_(plan), env_(env), r_(*result) {}

  void run();

 private:
  struct Event {
    Clock::time_point at;
    std::function<void()> action;
  };

  bool setup();
  bool start_launch();
  void inject(size_t index);
  void announce(const PlannedFault& f);
  void tidy_up();
  void collect();
  void error(const std::string& e) { r_.errors.push_back(e); }

  const FlightPlan& plan_;
  const FlightEnvironment& env_;
  FlightResult& r_;
  std::string run_dir_;
  std::set<std::string> shm_before_;
  pid_t sim_pid_ = -1;
  pid_t launch_pid_ = -1;
  int fifo_fd_ = -1;
  bool sim_ended_ = false;
  int sim_status_ = 0;
  std::vector<Event> events_;
  std::set<pid_t> stopped_;
  Clock::time_point start_;
};

bool Flight::setup() {
  char dir[] = "/tmp/pasillo-chaos-XXXXXX";
  if (::mkdtemp(dir) == nullptr) {
    error(std::string("mkdtemp: ") + std::strerror(errno));
    return false;
  }
  run_dir_ = dir;
  shm_before_ = launch::fastdds_shm_files();
  const std::string fifo = run_dir_ + "/chaos.fifo";
  if (::mkfifo(fifo.c_str(), 0600) != 0) {
    error("mkfifo " + fifo + ": " + std::strerror(errno));
    return false;
  }
  std::vector<std::string> argv = {env_.bin_dir + "/pasillo-sim",
                                   "--scenario",
                                   env_.source_dir + "/sim/scenarios/" + plan_.family + ".yaml",
                                   "--seed",
                                   std::to_string(plan_.variant_seed),
                                   "--laser-link",
                                   run_dir_ + "/urg",
                                   "--link",
                                   run_dir_ + "/link",
                                   "--trajectory",
                                   run_dir_ + "/trajectory.csv",
                                   "--config",
                                   env_.source_dir + "/deploy/config/firmware.yaml",
                                   "--wait-for-link-s",
                                   std::to_string(env_.wait_for_link_s),
                                   "--chaos-fifo",
                                   fifo,
                                   "--chaos-report",
                                   run_dir_ + "/report.txt",
                                   "--pilot",
                                   "--pilot-reaction-s",
                                   std::to_string(env_.pilot_reaction_s)};
  if (env_.signed_link) {
    std::string e;
    if (!write_link_key(run_dir_ + "/link.key", &e)) {
      error("link key: " + e);
      return false;
    }
    argv.push_back("--link-key");
    argv.push_back(run_dir_ + "/link.key");
  }
  if (env_.time_limit_s > 0.0) {
    argv.push_back("--time-limit-s");
    argv.push_back(std::to_string(env_.time_limit_s));
  }
  std::string e;
  sim_pid_ = spawn(argv, run_dir_ + "/sim.log", &e);
  if (sim_pid_ < 0) {
    error("pasillo-sim: " + e);
    return false;
  }
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (!exists(run_dir_ + "/urg")) {
    if (wait_for(sim_pid_, 0.0, &sim_status_)) {
      sim_ended_ = true;
      error("pasillo-sim ended before its ptys were up: " + read_all(run_dir_ + "/sim.log"));
      return false;
    }
    if (Clock::now() > deadline) {
      error("pasillo-sim's URG pty did not appear within 30 s");
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  fifo_fd_ = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  if (fifo_fd_ < 0) {
    error("open " + fifo + ": " + std::strerror(errno));
    return false;
  }
  return start_launch();
}

bool Flight::start_launch() {
  std::vector<std::string> argv = {env_.bin_dir + "/pasillo",
                                   "launch",
                                   env_.source_dir + "/deploy/launch/chaos_chain.yaml",
                                   "--arg",
                                   "urg=" + run_dir_ + "/urg",
                                   "--arg",
                                   "link=" + run_dir_ + "/link"};
  if (env_.signed_link) {
    // The gateway keeps its signing timestamps across restarts, as under systemd.
    for (const std::string& a : {"link_key=" + run_dir_ + "/link.key",
                                 "signing_state=" + run_dir_ + "/gateway-signing.state"}) {
      argv.push_back("--arg");
      argv.push_back(a);
    }
  }
  if (!env_.viewer) {
    for (const char* a : {"viewer_program=true", "viewer_restart=never"}) {
      argv.push_back("--arg");
      argv.push_back(a);
    }
  }
  std::string e;
  launch_pid_ = spawn(argv, run_dir_ + "/launch.log", &e);
  if (launch_pid_ < 0) error("pasillo launch: " + e);
  return launch_pid_ > 0;
}

void Flight::announce(const PlannedFault& f) {
  char line[128];
  const int n = std::snprintf(line, sizeof line, "fault %u %s %.0f\n", f.id, f.kind.c_str(),
                              f.duration_s * 1e3);
  errno = 0;
  const bool written = fifo_fd_ >= 0 && ::write(fifo_fd_, line, static_cast<size_t>(n)) == n;
  // EPIPE: the sim closed its end, it is ending (the goal came just before the fault; run
  // 2029 flight 68): the fault is "not injected (flight over)", not a harness problem.
  const bool sim_ending = !written && errno == EPIPE;
  if (!written && !sim_ending && !wait_for(sim_pid_, 0.0, &sim_status_)) {
    error("fault " + std::to_string(f.id) + ": the sim's FIFO did not take the line");
  }
}

void Flight::inject(size_t index) {
  FaultResult& fr = r_.faults[index];
  const PlannedFault& f = fr.planned;
  if (wait_for(sim_pid_, 0.0, &sim_status_)) {  // the flight ended a moment ago
    sim_ended_ = true;
    return;
  }
  const std::string family = fault_family(f.kind);
  const auto lift_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(f.duration_s));
  if (family == "process") {
    const std::string action = f.kind.substr(0, f.kind.find(':'));
    const std::string target = f.kind.substr(f.kind.find(':') + 1);
    if (target == "viewer" && !env_.viewer) {
      fr.skipped = "no viewer in this run";
      return;
    }
    const TargetProgram t = target_of(target);
    const pid_t pid = find_child(launch_pid_, t.program, t.arg);
    if (pid <= 0) {
      fr.skipped = target + " was not running (restarting)";
      return;
    }
    announce(f);
    if (action == "kill9") {
      ::kill(pid, SIGKILL);
    } else if (action == "restart") {
      ::kill(pid, SIGTERM);
    } else {
      ::kill(pid, SIGSTOP);
      stopped_.insert(pid);
      events_.push_back(Event{lift_at, [this, pid] {
                                ::kill(pid, SIGCONT);
                                stopped_.erase(pid);
                              }});
    }
  } else if (family == "dds") {
    const bool nft_kind = f.kind == "dds_loss" || f.kind == "dds_blackout";
    if (!env_.net.namespace_ok || (nft_kind && !env_.net.nft) ||
        (!nft_kind && !env_.net.can_delay())) {
      fr.skipped = env_.net.why.empty() ? "no network namespace" : env_.net.why;
      return;
    }
    std::string e;
    // Same run seed, same fault ids and variant seeds: the same delays.
    if (!start_net_fault(f.kind, (plan_.variant_seed << 32) ^ f.id, &e)) {
      fr.skipped = e;
      return;
    }
    announce(f);
    events_.push_back(Event{lift_at, [f] {
                              const DelayerStats d = clear_net_faults();
                              if (d.queued == 0) return;
                              std::fprintf(stderr,
                                           "pasillo chaos: fault %u %s by the NFQUEUE delayer: "
                                           "%llu datagrams, %llu at once, %llu dropped, "
                                           "at most %zu held\n",
                                           f.id, f.kind.c_str(),
                                           static_cast<unsigned long long>(d.queued),
                                           static_cast<unsigned long long>(d.immediate),
                                           static_cast<unsigned long long>(d.dropped), d.max_held);
                            }});
  } else if (family == "supervisor") {
    announce(f);
    if (f.kind == "supervisor_kill") {
      ::kill(launch_pid_, SIGKILL);
      int status = 0;
      (void)wait_for(launch_pid_, 5.0, &status);
    } else {
      stop_process(launch_pid_, 30.0);  // systemctl restart: a clean stop, then a start
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // systemd's RestartSec
    start_launch();
  } else {
    announce(f);  // the simulator performs it
  }
  fr.injected = true;
}

void Flight::run() {
  r_.plan = plan_;
  for (const PlannedFault& f : plan_.faults) {
    FaultResult fr;
    fr.planned = f;
    r_.faults.push_back(fr);
  }
  r_.outcome = "error";
  if (setup()) {
    // The flight clock starts when the sim says so (the chain is steering).
    const auto wait_end = Clock::now() + std::chrono::duration<double>(env_.wait_for_link_s + 10.0);
    bool started = false;
    while (!started && Clock::now() < wait_end && !stop_requested()) {
      if (wait_for(sim_pid_, 0.0, &sim_status_)) {
        sim_ended_ = true;
        break;
      }
      started = read_all(run_dir_ + "/sim.log").find("the flight starts") != std::string::npos;
      if (!started) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    start_ = Clock::now();
    if (!started && !sim_ended_) error("the flight did not start within --wait-for-link-s");
    for (size_t i = 0; started && i < r_.faults.size(); ++i) {
      const auto at = start_ + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(r_.faults[i].planned.at_s));
      events_.push_back(Event{at, [this, i] { inject(i); }});
    }
    const auto hard_end = Clock::now() + std::chrono::seconds(600);
    while (started && !sim_ended_ && !stop_requested()) {
      std::sort(events_.begin(), events_.end(),
                [](const Event& a, const Event& b) { return a.at < b.at; });
      while (!events_.empty() && events_.front().at <= Clock::now()) {
        const Event e = events_.front();
        events_.erase(events_.begin());
        e.action();
      }
      if (launch_pid_ > 0 && wait_for(launch_pid_, 0.0, nullptr)) {
        error("pasillo launch ended by itself; restarted");
        start_launch();
      }
      if (wait_for(sim_pid_, 0.0, &sim_status_)) sim_ended_ = true;
      if (Clock::now() > hard_end) {
        error("the flight did not end within 600 s");
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  if (stop_requested()) error("interrupted");
  tidy_up();
  collect();
}

void Flight::tidy_up() {
  clear_net_faults();
  for (pid_t pid : stopped_) ::kill(pid, SIGCONT);
  stopped_.clear();
  if (launch_pid_ > 0) stop_process(launch_pid_, 30.0);
  if (sim_pid_ > 0 && !sim_ended_) stop_process(sim_pid_, 10.0);
  if (fifo_fd_ >= 0) ::close(fifo_fd_);
  // Orphans of a killed supervisor come to us (child subreaper): any still alive is a leftover.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (const ProcInfo& p : children_of(::getpid())) {
    r_.leftovers.push_back("process " + std::to_string(p.pid) + " " +
                           (p.argv.empty() ? std::string("?") : p.argv[0]));
    ::kill(p.pid, SIGKILL);
  }
  int status = 0;
  while (::waitpid(-1, &status, WNOHANG) > 0) {
  }
  for (const std::string& f : launch::fastdds_shm_files()) {
    if (shm_before_.count(f) == 0) r_.leftovers.push_back("/dev/shm/" + f);
  }
  for (const char* link : {"/urg", "/link"}) {
    if (!run_dir_.empty() && exists(run_dir_ + link)) {
      r_.leftovers.push_back(run_dir_ + link + " (pty link)");
    }
  }
}

void Flight::collect() {
  if (run_dir_.empty()) return;
  r_.log_dir = run_dir_;
  const std::map<std::string, std::string> s = sim_summary(read_all(run_dir_ + "/sim.log"));
  if (!s.empty()) {
    r_.outcome = s.at("outcome");
    r_.success = s.count("success") != 0 && s.at("success") == "true";
    r_.collisions = s.count("collisions") != 0 ? std::atoi(s.at("collisions").c_str()) : 0;
    r_.time_s = s.count("time_s") != 0 ? std::atof(s.at("time_s").c_str()) : 0.0;
    r_.min_clearance_m =
        s.count("min_clearance_m") != 0 ? std::atof(s.at("min_clearance_m").c_str()) : 0.0;
  }
  std::ifstream report(run_dir_ + "/report.txt");
  std::string line;
  std::map<uint32_t, size_t> by_id;
  std::set<size_t> reported;
  for (size_t i = 0; i < r_.faults.size(); ++i) by_id[r_.faults[i].planned.id] = i;
  while (std::getline(report, line)) {
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (word == "findings") {
      while (in >> word) {
        const size_t eq = word.find('=');
        if (eq == std::string::npos) continue;
        const std::string k = word.substr(0, eq);
        const double v = std::atof(word.substr(eq + 1).c_str());
        if (k == "foreign") r_.foreign_pulses = static_cast<uint32_t>(v);
        if (k == "old") r_.old_commands = static_cast<uint32_t>(v);
        if (k == "stale") r_.stale_commands = static_cast<uint32_t>(v);
        if (k == "stalls") r_.stalls = static_cast<uint32_t>(v);
        if (k == "late_skips") r_.late_skips = static_cast<uint32_t>(v);
        if (k == "outages") r_.outages = static_cast<uint32_t>(v);
        if (k == "late_neutral") r_.late_neutral = static_cast<uint32_t>(v);
        if (k == "pilot_takeovers") r_.pilot_takeovers = static_cast<uint32_t>(v);
        if (k == "pilot_s") r_.pilot_s = v;
        if (k == "refused") r_.refused_setpoints = static_cast<uint32_t>(v);
        if (k == "replayed") r_.replayed_bytes = static_cast<uint64_t>(v);
      }
    } else if (word == "neutral") {
      double v = 0.0;
      if (in >> v) r_.neutral_latency_s.push_back(v);
    } else if (word == "stalled_neutral") {
      double v = 0.0;
      if (in >> v) r_.stalled_latency_s.push_back(v);
    } else if (word == "age") {
      double v = 0.0;
      if (in >> v) r_.command_age_s.push_back(v);
    } else if (word == "stale_age") {
      double v = 0.0;
      if (in >> v) r_.stale_age_s.push_back(v);
    } else if (word == "fault") {
      uint32_t id = 0;
      std::string kind;
      double start = 0.0, end = 0.0, recovery = 0.0;
      int outage = 0, recovered = 0;
      if (!(in >> id >> kind >> start >> end >> outage >> recovered >> recovery)) continue;
      if (by_id.count(id) == 0) continue;
      FaultResult& fr = r_.faults[by_id[id]];
      reported.insert(by_id[id]);
      fr.outage = outage != 0;
      fr.recovered = recovered != 0;
      fr.cut_short = recovery < 0.0;
      fr.recovery_s = fr.cut_short ? 0.0 : recovery;
    }
  }
  for (size_t i = 0; i < r_.faults.size(); ++i) {
    if (r_.faults[i].injected && reported.count(i) == 0) {
      r_.faults[i].injected = false;  // the sim ended before it read the line: flight over
    }
  }
  if (!r_.outcome.empty() && r_.outcome != "error" && !exists(run_dir_ + "/report.txt")) {
    error("pasillo-sim wrote no chaos report");
  }
}

}  // namespace

void request_stop() {
  g_stop = 1;
}

bool stop_requested() {
  return g_stop != 0;
}

FlightResult fly(const FlightPlan& plan, const FlightEnvironment& env, const Bounds& bounds) {
  FlightResult result;
  Flight flight(plan, env, &result);
  flight.run();
  settle_cut_short(&result, bounds);
  // The run folder goes unless the flight failed (its logs are kept for the report).
  if (result.log_dir.empty()) return result;
  std::error_code ec;
  if (violations(result, bounds).empty() && !env.keep_logs) {
    std::filesystem::remove_all(result.log_dir, ec);
    result.log_dir.clear();
  } else if (!env.logs_dir.empty()) {
    const std::string kept = env.logs_dir + "/flight-" + std::to_string(plan.index);
    std::filesystem::create_directories(env.logs_dir, ec);
    std::filesystem::remove_all(kept, ec);
    std::filesystem::rename(result.log_dir, kept, ec);
    if (!ec) result.log_dir = kept;
  }
  return result;
}

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo
