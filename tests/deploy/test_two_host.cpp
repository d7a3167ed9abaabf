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
//      commands keep reaching the gateway: no gap of 300 ms (the deadline) at
//      a reader beside the gateway, no deadline alarm at the gateway; printed
//      with it, for each long gap, which way the scans and commands were lost
//      (every write has its RTPS sequence number, every fresh command its scan's
//      stamp), and the loss rules' counters for IP fragments and datagrams;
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
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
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
  uint32_t sequence;  // the navigator's command number (a held re-send repeats it)
  int64_t writes;     // the writer's RTPS sequence number: +1 per write, copies included
  int64_t stamp_ns;   // the scan's stamp [ns]
  int64_t write_ns;   // when it was written (the sample's source time stamp; one clock) [ns]
  Clock::time_point at;
  double age_ms;      // arrival wall time - the command's stamp (the scan's time) [ms]
  double transit_ms;  // arrival wall time - write time (a repaired write arrives late) [ms]
};

int64_t stamp_ns(const builtin_interfaces::msg::Time& t) {
  return static_cast<int64_t>(t.sec()) * 1000000000 + static_cast<int64_t>(t.nanosec());
}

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

// What the lossy link did to one navigator's commands at the reader beside the
// gateway, between `from` and `to`: gaps between arrivals, and for the commands
// that did not arrive, which way they were lost. Every write (fresh or held)
// has its own RTPS sequence number; each fresh command its own command number
// and its scan's stamp; the filter's scans are seen on this host without loss.
struct LossReport {
  std::vector<double> gaps_ms;         // between arrivals (the first from `from`) [ms]
  std::vector<double> ages_ms;         // of the fresh commands [ms]
  size_t held = 0;                     // copies: arrivals repeating the previous command number
  int64_t writes = 0;                  // writes spanned by the arrivals (RTPS sequence numbers)
  int64_t copies_lost = 0;             // of them never received (lost, superseded unrepaired)
  double longest_write_step_ms = 0.0;  // writer's time between consecutive writes (both arrived)
  std::vector<double> transits_ms;     // write to arrival [ms]
  size_t scans = 0;                    // scans published between the first and last command
  int64_t scans_lost_out = 0;          // of them, no command made (lost on the way out)
  int64_t fresh_lost_back = 0;         // fresh commands made but not received
  std::vector<std::string> long_gaps;  // one line per gap over 200 ms

  void print() const {
    std::printf(
        "  writes %lld, copies lost %lld (%.1f %%); scans %zu, lost on the way to the ground "
        "%lld (%.1f %%), fresh commands lost on the way back %lld; longest time between two "
        "consecutive writes at the writer %.1f ms; write to arrival p50 %.1f p99 %.1f max %.1f "
        "ms\n",
        static_cast<long long>(writes), static_cast<long long>(copies_lost),
        writes > 0 ? 100.0 * static_cast<double>(copies_lost) / static_cast<double>(writes) : 0.0,
        scans, static_cast<long long>(scans_lost_out),
        scans > 0 ? 100.0 * static_cast<double>(scans_lost_out) / static_cast<double>(scans) : 0.0,
        static_cast<long long>(fresh_lost_back), longest_write_step_ms,
        percentile(transits_ms, 0.5), percentile(transits_ms, 0.99), percentile(transits_ms, 1.0));
    for (const std::string& line : long_gaps) std::printf("  %s\n", line.c_str());
  }
};

LossReport analyse_loss(const std::vector<YawArrival>& arrivals,
                        std::vector<int64_t> scan_stamps_ns, const std::string& source,
                        Clock::time_point from, Clock::time_point to) {
  std::sort(scan_stamps_ns.begin(), scan_stamps_ns.end());
  scan_stamps_ns.erase(std::unique(scan_stamps_ns.begin(), scan_stamps_ns.end()),
                       scan_stamps_ns.end());
  auto scans_between = [&](int64_t after_ns, int64_t before_ns) {  // exclusive
    return std::lower_bound(scan_stamps_ns.begin(), scan_stamps_ns.end(), before_ns) -
           std::upper_bound(scan_stamps_ns.begin(), scan_stamps_ns.end(), after_ns);
  };
  LossReport r;
  const YawArrival* previous = nullptr;
  for (const YawArrival& a : arrivals) {
    if (a.source != source || a.at < from || a.at > to) continue;
    const double gap = ms_between(previous != nullptr ? previous->at : from, a.at);
    r.gaps_ms.push_back(gap);
    r.transits_ms.push_back(a.transit_ms);
    const bool held = previous != nullptr && a.sequence == previous->sequence;
    if (held) {
      ++r.held;
    } else {
      r.ages_ms.push_back(a.age_ms);
    }
    if (previous == nullptr) {
      r.writes = 1;
      previous = &a;
      continue;
    }
    int64_t copies_lost = 0, fresh_lost = 0, scans_lost = 0;
    if (a.writes > previous->writes) {  // else a new writer (a swap): its own numbers
      r.writes += a.writes - previous->writes;
      copies_lost = a.writes - previous->writes - 1;
      if (copies_lost == 0) {
        r.longest_write_step_ms = std::max(
            r.longest_write_step_ms, static_cast<double>(a.write_ns - previous->write_ns) / 1e6);
      }
    }
    if (a.sequence > previous->sequence && a.stamp_ns > previous->stamp_ns) {
      fresh_lost = static_cast<int64_t>(a.sequence - previous->sequence) - 1;
      const int64_t missing = scans_between(previous->stamp_ns, a.stamp_ns);
      scans_lost = std::max<int64_t>(0, missing - fresh_lost);
      r.scans += static_cast<size_t>(missing) + 1;
    }
    r.copies_lost += copies_lost;
    r.fresh_lost_back += fresh_lost;
    r.scans_lost_out += scans_lost;
    if (gap > 200.0) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "gap %.0f ms before command %u (%s, age %.0f ms): %lld writes lost on the way "
                    "back (%lld of them fresh), %lld scans lost on the way to the ground",
                    gap, a.sequence, held ? "a copy" : "fresh", a.age_ms,
                    static_cast<long long>(copies_lost), static_cast<long long>(fresh_lost),
                    static_cast<long long>(scans_lost));
      r.long_gaps.push_back(line);
    }
    previous = &a;
  }
  return r;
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
  std::vector<int64_t> scan_stamps_ns;  // every rt/scan_filtered sample (same host: no loss)
  std::vector<std::pair<Clock::time_point, pasillo::msg::LinkStatus>> timed_statuses;
  node.make_reader<pasillo::msg::YawCommandPubSubType>(
      "rt/yaw_cmd", "yaw_cmd",
      [&](const pasillo::msg::YawCommand& m, const eprosima::fastdds::dds::SampleInfo& info) {
        const double now_s =
            std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                .count();
        const double stamp_s = m.stamp().sec() + m.stamp().nanosec() * 1e-9;
        std::lock_guard<std::mutex> lock(mutex);
        const auto write_ns = static_cast<int64_t>(info.source_timestamp.to_ns());
        arrivals.push_back({m.source(), m.sequence_number(),
                            static_cast<int64_t>(info.sample_identity.sequence_number().to64long()),
                            stamp_ns(m.stamp()), write_ns, Clock::now(), (now_s - stamp_s) * 1e3,
                            now_s * 1e3 - static_cast<double>(write_ns) / 1e6});
      });
  node.make_reader<pasillo::msg::LinkStatusPubSubType>(
      "rt/link_status", "telemetry", [&](const pasillo::msg::LinkStatus& s, const auto&) {
        std::lock_guard<std::mutex> lock(mutex);
        statuses.push_back(s);
        timed_statuses.emplace_back(Clock::now(), s);
      });
  node.make_reader<sensor_msgs::msg::LaserScanPubSubType>(
      "rt/scan_filtered", "sensor_data", [&](const sensor_msgs::msg::LaserScan& s, const auto&) {
        std::lock_guard<std::mutex> lock(mutex);
        scan_stamps_ns.push_back(stamp_ns(s.header().stamp()));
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

  LossReport report;
  double gateway_age_max_ms = 0.0;  // the gateway's own age of its last command (5 Hz status)
  {
    std::lock_guard<std::mutex> lock(mutex);
    report = analyse_loss(arrivals, scan_stamps_ns, "nav_ground", loss_from, loss_to);
    for (const auto& ts : timed_statuses) {
      if (ts.first < loss_from || ts.first > loss_to) continue;
      gateway_age_max_ms =
          std::max(gateway_age_max_ms, static_cast<double>(ts.second.last_command_age_ms()));
    }
  }
  const std::vector<double>& gaps_ms = report.gaps_ms;
  const double loss_s = ms_between(loss_from, loss_to) / 1e3;
  const uint32_t alarms = after_loss.deadline_alarms() - before_loss.deadline_alarms();
  const uint32_t accepted = after_loss.commands_received() - before_loss.commands_received();
  std::printf(
      "profile %s: handover after kill -9 of nav_main: first nav_ground command %.0f ms, "
      "gateway owner nav_ground %.0f ms\n"
      "10%% loss for %.1f s: %zu commands from nav_ground (%.1f Hz, %zu of them copies "
      "of the previous one), gaps p50 %.0f p99 %.0f max %.0f ms, age of the fresh ones p50 %.1f "
      "p99 %.1f "
      "max %.1f ms; gateway accepted %u, deadline alarms %u, its last command's age up to "
      "%.0f ms (5 Hz status)\n"
      "flight: %s s to the goal\n",
      g_profile.c_str(), handover_reader_ms, handover_gateway_ms, loss_s, gaps_ms.size(),
      static_cast<double>(gaps_ms.size()) / loss_s, report.held, percentile(gaps_ms, 0.5),
      percentile(gaps_ms, 0.99), percentile(gaps_ms, 1.0), percentile(report.ages_ms, 0.5),
      percentile(report.ages_ms, 0.99), percentile(report.ages_ms, 1.0), accepted, alarms,
      gateway_age_max_ms, m.size() > 1 ? m[1].str().c_str() : "?");
  report.print();
  std::printf(
      "two_host_result profile=%s max_gap_ms=%.0f p99_gap_ms=%.0f alarms=%u "
      "gateway_age_max_ms=%.0f writes=%lld copies_lost=%lld scans=%zu scans_lost_out=%lld "
      "fresh_lost_back=%lld write_step_max_ms=%.1f transit_max_ms=%.1f\n",
      g_profile.c_str(), percentile(gaps_ms, 1.0), percentile(gaps_ms, 0.99), alarms,
      gateway_age_max_ms, static_cast<long long>(report.writes),
      static_cast<long long>(report.copies_lost), report.scans,
      static_cast<long long>(report.scans_lost_out), static_cast<long long>(report.fresh_lost_back),
      report.longest_write_step_ms, percentile(report.transits_ms, 1.0));
  EXPECT_LT(handover_reader_ms, 5000.0);
  EXPECT_GT(gaps_ms.size(), static_cast<size_t>(3.0 * loss_s)) << "commands stopped under loss";
  EXPECT_LT(percentile(gaps_ms, 1.0), 300.0) << "a gap longer than the gateway's deadline\n"
                                             << logs();
  EXPECT_EQ(alarms, 0u) << "the gateway fell back to neutral under 10 % loss";
  EXPECT_LT(gateway_age_max_ms, 300.0) << "the gateway's last command grew older than its deadline";

  for (auto& p : ground_procs) {
    const auto code = p->terminate(10.0);
    EXPECT_TRUE(code.has_value() && *code == 0) << logs();
  }
  // The ground navigator's own counters (scans it got, fresh commands, held re-sends).
  std::smatch stopped;
  const std::string ground_out = logs();
  if (std::regex_search(ground_out, stopped, std::regex("stopped id=nav_ground[^\n]*"))) {
    std::printf("%s\n", stopped[0].str().c_str());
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
