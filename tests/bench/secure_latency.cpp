// secure_latency: the latency cost of the secure profile (issue 7, section 2;
// docs/SECURITY.md), printed, never asserted. For each topic and each profile
// (loopback, secure) it starts itself as an echo process and measures round
// trips through it between two processes, with the identities and permissions
// of the deployment:
//   yaw:  rt/yaw_cmd (reliable, ~60 B) written as "navigator", echoed by a
//         "gateway" as rt/nav_telemetry, read back as "observer";
//   scan: rt/scan (best effort, 682 readings, ~2.8 kB) written as "laser", echoed
//         by a "filter" as rt/scan_filtered, read back as "observer".
// One way is about half a round trip (two identical hops). Also printed: the
// time from participant creation to the first match (discovery + authentication).
//   secure_latency [--samples N] [--rate-hz R] [--topic yaw|scan|both]
//                  [--security-dir DIR]  (default: material made by make_security.sh)
#include <stdlib.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/node.hpp"
#include "components/common/dds/shutdown_signal.hpp"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/kit/child_process.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
using ScanPubSub = sensor_msgs::msg::LaserScanPubSubType;
using YawPubSub = pasillo::msg::YawCommandPubSubType;
using TelemetryPubSub = pasillo::msg::NavTelemetryPubSubType;

const std::string kProfilesDir = std::string(PASILLO_SOURCE_DIR) + "/deploy/profiles";
constexpr int kScanReadings = 682;

int64_t mono_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return NAN;
  const size_t i = static_cast<size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::min(i == 0 ? 0 : i - 1, sorted.size() - 1)];
}

std::unique_ptr<pasillo::dds::Node> make_node(const std::string& profile,
                                              const std::string& identity, int domain) {
  pasillo::dds::NodeOptions options;
  options.name = "secure-latency-" + identity;
  options.identity = identity;
  options.profile = profile;
  options.profiles_dir = kProfilesDir;
  options.domain_id = domain;
  return std::make_unique<pasillo::dds::Node>(options);
}

// The echo process: every sample of the forward topic goes straight back.
int run_echo(const std::string& topic, const std::string& profile, int domain) {
  pasillo::dds::ShutdownSignal shutdown;
  if (topic == "yaw") {
    auto node = make_node(profile, "gateway", domain);
    auto* back = node->make_writer<TelemetryPubSub>("rt/nav_telemetry", "telemetry");
    pasillo::msg::NavTelemetry reply;
    node->make_reader<YawPubSub>("rt/yaw_cmd", "yaw_cmd",
                                 [&](const pasillo::msg::YawCommand& m, const fdds::SampleInfo&) {
                                   reply.stamp(m.stamp());
                                   reply.sequence_number(m.sequence_number());
                                   back->write(reply);
                                 });
    shutdown.wait();
  } else {
    auto node = make_node(profile, "filter", domain);
    auto* back = node->make_writer<ScanPubSub>("rt/scan_filtered", "sensor_data");
    node->make_reader<ScanPubSub>(
        "rt/scan", "sensor_data",
        [&](const sensor_msgs::msg::LaserScan& m, const fdds::SampleInfo&) { back->write(m); });
    shutdown.wait();
  }
  return 0;
}

struct Result {
  std::string topic, profile;
  size_t sent = 0;
  std::vector<double> rtt_us;
  double match_s = NAN;
};

// Round-trip times by sequence number, filled from the reader's thread.
class RoundTrips {
 public:
  void sent(uint32_t seq) {
    std::lock_guard<std::mutex> lock(mutex_);
    sent_ns_[seq] = mono_ns();
  }
  void received(uint32_t seq) {
    const int64_t now = mono_ns();
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = sent_ns_.find(seq);
    if (it == sent_ns_.end()) return;
    if (seq >= first_measured_) rtt_us_.push_back(static_cast<double>(now - it->second) * 1e-3);
    sent_ns_.erase(it);
    ++received_;
  }
  void measure_from(uint32_t seq) { first_measured_ = seq; }
  size_t received_count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_;
  }
  std::vector<double> rtt_us() {
    std::lock_guard<std::mutex> lock(mutex_);
    return rtt_us_;
  }

 private:
  std::mutex mutex_;
  std::map<uint32_t, int64_t> sent_ns_;
  std::vector<double> rtt_us_;
  size_t received_ = 0;
  std::atomic<uint32_t> first_measured_{0};
};

// One topic on one profile: the echo child, the two participants of this process, N samples.
template <class Forward, class Back>
Result measure(const std::string& topic, const std::string& profile,
               const std::string& security_dir, const std::string& writer_identity,
               const std::string& forward_topic, const std::string& forward_qos,
               const std::string& back_topic, const std::string& back_qos, int samples,
               double rate_hz, const std::function<void(typename Forward::type&, uint32_t)>& stamp,
               const std::function<uint32_t(const typename Back::type&)>& sequence_of) {
  Result result{topic, profile, 0, {}, NAN};
  const int domain = pasillo::kit::fresh_domain_id();
  std::vector<std::string> env = pasillo::kit::component_env(domain, kProfilesDir);
  env.push_back("PASILLO_SECURITY_DIR=" + security_dir);
  pasillo::kit::ChildProcess echo(
      {"/proc/self/exe", "--echo", topic, "--profile", profile, "--domain", std::to_string(domain)},
      env);
  ::setenv("PASILLO_SECURITY_DIR", security_dir.c_str(), 1);
  RoundTrips trips;
  const int64_t t0 = mono_ns();
  auto writer_node = make_node(profile, writer_identity, domain);
  auto reader_node = make_node(profile, "observer", domain);
  auto* writer = writer_node->template make_writer<Forward>(forward_topic, forward_qos);
  auto* reader = reader_node->template make_reader<Back>(
      back_topic, back_qos, [&](const typename Back::type& m, const fdds::SampleInfo&) {
        trips.received(sequence_of(m));
      });
  if (!pasillo::kit::wait_until([&] { return writer->matched() >= 1 && reader->matched() >= 1; },
                                60.0)) {
    std::fprintf(stderr, "secure_latency: %s on %s: the echo never matched\n%s", topic.c_str(),
                 profile.c_str(), echo.stderr_text().c_str());
    return result;
  }
  result.match_s = static_cast<double>(mono_ns() - t0) * 1e-9;
  typename Forward::type message;
  const int warmup = 20;
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  auto next = std::chrono::steady_clock::now();
  trips.measure_from(static_cast<uint32_t>(warmup));
  for (int i = 0; i < warmup + samples; ++i) {
    const uint32_t seq = static_cast<uint32_t>(i);
    stamp(message, seq);
    trips.sent(seq);
    writer->write(message);
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  result.sent = static_cast<size_t>(samples);
  pasillo::kit::wait_until(
      [&] { return trips.received_count() >= static_cast<size_t>(warmup + samples); }, 2.0);
  result.rtt_us = trips.rtt_us();
  std::sort(result.rtt_us.begin(), result.rtt_us.end());
  reader_node.reset();
  writer_node.reset();
  echo.terminate(10.0);
  return result;
}

Result measure_yaw(const std::string& profile, const std::string& dir, int samples, double rate) {
  return measure<YawPubSub, TelemetryPubSub>(
      "yaw", profile, dir, "navigator", "rt/yaw_cmd", "yaw_cmd", "rt/nav_telemetry", "telemetry",
      samples, rate,
      [](pasillo::msg::YawCommand& m, uint32_t seq) {
        m.yaw_rad(0.1f);
        m.source("secure-latency");
        m.sequence_number(seq);
      },
      [](const pasillo::msg::NavTelemetry& m) { return m.sequence_number(); });
}

Result measure_scan(const std::string& profile, const std::string& dir, int samples, double rate) {
  return measure<ScanPubSub, ScanPubSub>(
      "scan", profile, dir, "laser", "rt/scan", "sensor_data", "rt/scan_filtered", "sensor_data",
      samples, rate,
      [](sensor_msgs::msg::LaserScan& m, uint32_t seq) {
        if (m.ranges().empty()) {
          m.header().frame_id("laser");
          m.ranges().assign(kScanReadings, 2.0f);
        }
        m.header().stamp().nanosec(seq);
      },
      [](const sensor_msgs::msg::LaserScan& m) { return m.header().stamp().nanosec(); });
}

void print_machine() {
  utsname u{};
  ::uname(&u);
  std::string cpu = "unknown";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);) {
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  double load[3] = {0, 0, 0};
  ::getloadavg(load, 3);
  std::printf("machine: %s, %ld cores, %s %s, load average %.2f\n", cpu.c_str(),
              ::sysconf(_SC_NPROCESSORS_ONLN), u.sysname, u.release, load[0]);
}

void print(const Result& r) {
  const auto& v = r.rtt_us;
  std::printf(
      "%-5s %-8s matched %.2f s  n %4zu lost %3zu  round trip [us]: median %7.0f p90 %7.0f p99 "
      "%7.0f max %7.0f  (one way ~ median/2 = %.0f)\n",
      r.topic.c_str(), r.profile.c_str(), r.match_s, v.size(),
      r.sent >= v.size() ? r.sent - v.size() : 0, percentile(v, 0.5), percentile(v, 0.9),
      percentile(v, 0.99), v.empty() ? NAN : v.back(), percentile(v, 0.5) / 2.0);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Round-trip latency of rt/yaw_cmd and rt/scan, loopback vs secure profile"};
  int samples = 500;
  double rate_hz = 50.0;
  std::string topic = "both";
  std::string security_dir;
  std::string echo_topic, echo_profile;
  int echo_domain = -1;
  app.add_option("--samples", samples, "measured samples per topic and profile")
      ->check(CLI::Range(10, 100000));
  app.add_option("--rate-hz", rate_hz, "samples per second")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--topic", topic, "yaw | scan | both")
      ->check(CLI::IsMember({"yaw", "scan", "both"}));
  app.add_option("--security-dir", security_dir,
                 "material of make_security.sh (default: made now in a temporary folder)");
  app.add_option("--echo", echo_topic, "internal: run as the echo process of this topic");
  app.add_option("--profile", echo_profile, "internal: the echo's profile");
  app.add_option("--domain", echo_domain, "internal: the echo's domain");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (!echo_topic.empty()) return run_echo(echo_topic, echo_profile, echo_domain);

    std::string made;
    if (security_dir.empty()) {
      char pattern[] = "/tmp/pasillo-secure-latency-XXXXXX";
      if (::mkdtemp(pattern) == nullptr) throw std::runtime_error("cannot make a temporary folder");
      made = pattern;
      security_dir = made + "/material";
      const std::string command = "'" + std::string(PASILLO_SOURCE_DIR) +
                                  "/deploy/security/make_security.sh' '" + security_dir +
                                  "' >/dev/null";
      if (std::system(command.c_str()) != 0) throw std::runtime_error("make_security.sh failed");
    }
    print_machine();
    std::printf("%d samples per run at %.0f Hz after 20 warm-up samples\n", samples, rate_hz);
    for (const char* profile : {"loopback", "secure"}) {
      if (topic != "scan") print(measure_yaw(profile, security_dir, samples, rate_hz));
      if (topic != "yaw") print(measure_scan(profile, security_dir, samples, rate_hz));
    }
    if (!made.empty()) (void)!std::system(("rm -rf '" + made + "'").c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "secure_latency: %s\n", e.what());
    return 2;
  }
  return 0;
}
