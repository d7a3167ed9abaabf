// The two-host deployment test. This process runs in the network namespace
// "pasillo-companion" (CTest starts it with `ip netns exec`, after
// two_host_net.sh made the namespaces and their veth pair). It takes each
// host's environment from deploy/companion/pasillo.env and
// deploy/ground/pasillo.env, runs deploy/ground/launch/ground.yaml (standby
// navigator + headless viewer, and the Discovery Server under the discovery
// profile) in "pasillo-ground" and deploy/companion/launch/sim_flight.yaml
// (simulator, laser, filter, navigator, gateway) here, then:
//   1. the companion's navigator owns rt/yaw_cmd at the gateway;
//   2. kill -9 of that navigator hands rt/yaw_cmd to the ground navigator
//      (time measured at a reader beside the gateway and at the gateway);
//   3. with 10 % loss on both ends of the veth, the ground navigator's
//      commands keep reaching the gateway (gaps, latency and the gateway's
//      deadline alarms measured);
//   4. the flight reaches its goal.
// The profile (lan, discovery, or secure: DDS Security on the veth, with
// material made for the run by deploy/security/make_security.sh) is the
// test's argument --profile.
#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/node.hpp"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

std::string g_profile = "lan";  // set from --profile in main()

using Clock = std::chrono::steady_clock;

using kit::source_path;

// KEY=VALUE lines of an environment file (comments and blanks skipped).
std::map<std::string, std::string> read_env_file(const std::string& path) {
  std::map<std::string, std::string> vars;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    vars[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return vars;
}

// A host's environment for this run: its env file, on this test's domain,
// profile, profiles folder and (secure) security material.
std::map<std::string, std::string> host_env(const std::string& host, int domain,
                                            const std::string& security_dir) {
  auto vars = read_env_file(source_path("deploy/" + host + "/pasillo.env"));
  vars["PASILLO_DDS_PROFILE"] = g_profile;
  vars["ROS_DOMAIN_ID"] = std::to_string(domain);
  vars["PASILLO_PROFILES_DIR"] = source_path("deploy/profiles");
  vars["PASILLO_CONFIG_DIR"] = source_path("deploy/config");
  vars["PASILLO_SECURITY_DIR"] = security_dir;
  if (security_dir.empty()) vars.erase("PASILLO_SECURITY_DIR");
  vars.erase("DISPLAY");
  return vars;
}

// The secure profile's material for this run, made by the real script in a
// temporary folder (removed at the end); empty for the other profiles.
class SecurityMaterial {
 public:
  SecurityMaterial() {
    if (g_profile != "secure") return;
    char dir[] = "/tmp/pasillo-two-host-security.XXXXXX";
    if (::mkdtemp(dir) == nullptr) return;
    root_ = dir;
    const std::string cmd = source_path("deploy/security/make_security.sh") + " " + root_ +
                            "/material > " + root_ + "/make_security.log 2>&1";
    if (std::system(cmd.c_str()) == 0) path_ = root_ + "/material";
  }
  ~SecurityMaterial() {
    if (!root_.empty()) std::system(("rm -rf '" + root_ + "'").c_str());
  }
  bool ok() const { return g_profile != "secure" || !path_.empty(); }
  const std::string& path() const { return path_; }

 private:
  std::string root_;
  std::string path_;
};

std::vector<std::string> as_entries(const std::map<std::string, std::string>& vars) {
  std::vector<std::string> entries;
  for (const auto& kv : vars) entries.push_back(kv.first + "=" + kv.second);
  return entries;
}

// argv run in the ground namespace with the ground host's environment.
std::vector<std::string> on_ground(const std::map<std::string, std::string>& env,
                                   std::vector<std::string> argv) {
  std::vector<std::string> out = {IP_PROGRAM, "netns", "exec",   "pasillo-ground",
                                  "env",      "-u",    "DISPLAY"};
  for (const std::string& e : as_entries(env)) out.push_back(e);
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

int net(const std::string& args) {
  const std::string cmd = source_path("tests/deploy/two_host_net.sh") + " " + args;
  return std::system(cmd.c_str());
}

// The pid the launcher printed for process `name` ("started name (pid N)").
pid_t launched_pid(const std::string& launch_out, const std::string& name) {
  const std::regex re("started " + name + " \\(pid ([0-9]+)\\)");
  std::smatch m;
  pid_t pid = -1;
  for (auto it = std::sregex_iterator(launch_out.begin(), launch_out.end(), re);
       it != std::sregex_iterator(); ++it) {
    pid = static_cast<pid_t>(std::stol((*it)[1]));
  }
  return pid;
}

// One received rt/yaw_cmd sample: who sent it, when it arrived, how old it was.
struct YawArrival {
  std::string source;
  uint32_t sequence;
  Clock::time_point at;
  double age_ms;  // arrival wall time - the command's stamp (the scan's time) [ms]
};

// Live processes whose command line holds both `program` and `argument`.
int processes_matching(const std::string& program, const std::string& argument) {
  int n = 0;
  DIR* proc = ::opendir("/proc");
  if (proc == nullptr) return -1;
  while (dirent* entry = ::readdir(proc)) {
    if (entry->d_name[0] < '0' || entry->d_name[0] > '9') continue;
    std::ifstream in(std::string("/proc/") + entry->d_name + "/cmdline");
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find(program) != std::string::npos && cmdline.find(argument) != std::string::npos) {
      ++n;
    }
  }
  ::closedir(proc);
  return n;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())));
  return v[i];
}

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

TEST(TwoHost, FlightFailoverToTheGroundAndLossyLink) {
  kit::ShmGuard shm;
  ASSERT_EQ(net("loss 0"), 0);
  const int domain = kit::fresh_domain_id();
  SecurityMaterial security;
  ASSERT_TRUE(security.ok()) << "deploy/security/make_security.sh failed";
  const auto companion = host_env("companion", domain, security.path());
  const auto ground = host_env("ground", domain, security.path());
  // This process is the companion's test participant: same host environment.
  for (const auto& kv : companion) ::setenv(kv.first.c_str(), kv.second.c_str(), 1);

  std::vector<std::unique_ptr<kit::ChildProcess>> ground_procs;
  if (g_profile == "discovery") {
    ground_procs.push_back(std::make_unique<kit::ChildProcess>(on_ground(
        ground,
        {PASILLO_CLI, "launch", source_path("deploy/ground/launch/discovery_server.yaml")})));
  }
  ground_procs.push_back(std::make_unique<kit::ChildProcess>(
      on_ground(ground, {PASILLO_CLI, "launch", source_path("deploy/ground/launch/ground.yaml")})));

  dds::NodeOptions options;
  options.name = "two-host-test";
  options.identity = "observer";  // secure: reads everything, may write nothing
  dds::Node node(options);
  std::mutex mutex;
  std::vector<YawArrival> arrivals;
  std::vector<pasillo::msg::LinkStatus> statuses;
  std::atomic<int> ground_telemetry{0};
  node.make_reader<pasillo::msg::YawCommandPubSubType>(
      "rt/yaw_cmd", "yaw_cmd", [&](const pasillo::msg::YawCommand& m, const auto&) {
        const double now_s =
            std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                .count();
        const double stamp_s = m.stamp().sec() + m.stamp().nanosec() * 1e-9;
        std::lock_guard<std::mutex> lock(mutex);
        arrivals.push_back(
            {m.source(), m.sequence_number(), Clock::now(), (now_s - stamp_s) * 1e3});
      });
  node.make_reader<pasillo::msg::LinkStatusPubSubType>(
      "rt/link_status", "telemetry", [&](const pasillo::msg::LinkStatus& s, const auto&) {
        std::lock_guard<std::mutex> lock(mutex);
        statuses.push_back(s);
      });
  node.make_reader<pasillo::msg::NavTelemetryPubSubType>(
      "rt/nav_telemetry", "telemetry", [&](const pasillo::msg::NavTelemetry& t, const auto&) {
        if (t.source() == "nav_ground") ground_telemetry.fetch_add(1);
      });
  auto last_status = [&]() {
    std::lock_guard<std::mutex> lock(mutex);
    return statuses.empty() ? pasillo::msg::LinkStatus() : statuses.back();
  };

  kit::ChildProcess flight({PASILLO_CLI, "launch",
                            source_path("deploy/companion/launch/sim_flight.yaml"), "--arg",
                            "scenario=" + source_path("sim/scenarios/gallery.yaml"), "--arg",
                            "seed=3", "--arg", "navigator_restart=never"});
  auto logs = [&]() {
    std::string text = "--- companion launch\n" + flight.stdout_text() + flight.stderr_text();
    for (auto& p : ground_procs) text += "--- ground\n" + p->stdout_text() + p->stderr_text();
    return text;
  };

  // 1. The companion's navigator drives the gateway; the ground navigator is heard across.
  ASSERT_TRUE(kit::wait_until([&] { return last_status().yaw_owner_source() == "nav_main"; }, 60))
      << logs();
  ASSERT_TRUE(kit::wait_until([&] { return ground_telemetry.load() > 10; }, 20))
      << "no rt/nav_telemetry from the ground navigator across the veth\n"
      << logs();
  std::this_thread::sleep_for(std::chrono::seconds(3));

  // 2. kill -9 of the companion's navigator: rt/yaw_cmd goes to nav_ground.
  const pid_t navigator = launched_pid(flight.stdout_text(), "navigator");
  ASSERT_GT(navigator, 0) << logs();
  const Clock::time_point killed_at = Clock::now();
  ASSERT_EQ(::kill(navigator, SIGKILL), 0);
  auto first_from = [&](const std::string& source, Clock::time_point after) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& a : arrivals)
      if (a.source == source && a.at > after) return a.at;
    return Clock::time_point();
  };
  ASSERT_TRUE(kit::wait_until(
      [&] { return first_from("nav_ground", killed_at) != Clock::time_point(); }, 15))
      << "rt/yaw_cmd never passed to the ground navigator\n"
      << logs();
  const double handover_reader_ms = ms_between(killed_at, first_from("nav_ground", killed_at));
  ASSERT_TRUE(kit::wait_until([&] { return last_status().yaw_owner_source() == "nav_ground"; }, 15))
      << logs();
  const double handover_gateway_ms = ms_between(killed_at, Clock::now());

  // 3. 10 % loss on the veth while the ground navigator flies.
  ASSERT_EQ(net("loss 10"), 0);
  const Clock::time_point loss_from = Clock::now();
  const pasillo::msg::LinkStatus before_loss = last_status();

  const auto status = flight.wait_exit(120.0);
  const Clock::time_point loss_to = Clock::now();
  const pasillo::msg::LinkStatus after_loss = last_status();
  std::printf("veth loss counters: ");
  std::fflush(stdout);
  net("counters");
  ASSERT_EQ(net("loss 0"), 0);

  // 4. The flight reached its goal (pasillo-sim is required: its status is the launch's).
  ASSERT_TRUE(status.has_value()) << "the flight did not end\n" << logs();
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << logs();
  std::smatch m;
  const std::string out = flight.stdout_text();
  EXPECT_TRUE(std::regex_search(
      out, m, std::regex("summary outcome=goal success=true time_s=([0-9.]+) .*collisions=0")))
      << logs();

  // Gaps between commands; ages of the fresh ones (a held re-send repeats the sequence).
  std::vector<double> gaps_ms, ages_ms;
  size_t held = 0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    Clock::time_point previous = loss_from;
    int64_t previous_sequence = -1;
    for (const auto& a : arrivals) {
      if (a.source != "nav_ground" || a.at < loss_from || a.at > loss_to) continue;
      gaps_ms.push_back(ms_between(previous, a.at));
      if (static_cast<int64_t>(a.sequence) == previous_sequence) {
        ++held;
      } else {
        ages_ms.push_back(a.age_ms);
      }
      previous = a.at;
      previous_sequence = a.sequence;
    }
  }
  const double loss_s = ms_between(loss_from, loss_to) / 1e3;
  const uint32_t alarms = after_loss.deadline_alarms() - before_loss.deadline_alarms();
  const uint32_t accepted = after_loss.commands_received() - before_loss.commands_received();
  std::printf(
      "profile %s: handover after kill -9 of nav_main: first nav_ground command %.0f ms, "
      "gateway owner nav_ground %.0f ms\n"
      "10%% loss for %.1f s: %zu commands from nav_ground (%.1f Hz, %zu of them held "
      "re-sends), gaps p50 %.0f p99 %.0f max %.0f ms, age of the fresh ones p50 %.1f p99 %.1f "
      "max %.1f ms; gateway accepted %u, deadline alarms %u\n"
      "flight: %s s to the goal\n",
      g_profile.c_str(), handover_reader_ms, handover_gateway_ms, loss_s, gaps_ms.size(),
      static_cast<double>(gaps_ms.size()) / loss_s, held, percentile(gaps_ms, 0.5),
      percentile(gaps_ms, 0.99), percentile(gaps_ms, 1.0), percentile(ages_ms, 0.5),
      percentile(ages_ms, 0.99), percentile(ages_ms, 1.0), accepted, alarms,
      m.size() > 1 ? m[1].str().c_str() : "?");
  EXPECT_LT(handover_reader_ms, 5000.0);
  EXPECT_GT(gaps_ms.size(), static_cast<size_t>(3.0 * loss_s)) << "commands stopped under loss";
  EXPECT_LT(percentile(gaps_ms, 1.0), 300.0) << "a gap longer than the gateway's deadline";
  EXPECT_EQ(alarms, 0u) << "the gateway fell back to neutral under 10 % loss";

  for (auto& p : ground_procs) {
    const auto code = p->terminate(10.0);
    EXPECT_TRUE(code.has_value() && *code == 0) << logs();
  }
  // The Discovery Server's child (fast-discovery-server) ended with its launch.
  EXPECT_EQ(processes_matching("fast-discovery-server", "10.77.0.2"), 0);
  EXPECT_TRUE(shm.new_files().empty());
}

}  // namespace
}  // namespace pasillo

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--profile") pasillo::g_profile = argv[i + 1];
  }
  return RUN_ALL_TESTS();
}
