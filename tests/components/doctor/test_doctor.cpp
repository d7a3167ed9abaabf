// `pasillo doctor` against this test's own participants on a fresh loopback domain:
// a clean system exits 0; each fault (incompatible QoS, unmatched topics, a WARN
// status, stale diagnostics, a component without diagnostics, a host's clock offset,
// shared-memory leftovers) is named with its exit status. Runs that do not look at
// /dev/shm scan an empty folder of their own, so other processes' files do not count.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/node.hpp"
#include "components/common/dds/topics.hpp"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "tests/components/doctor/doctor_run.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

using CommandType = pasillo::msg::LaserCommandPubSubType;
using DiagnosticsWriter = dds::Writer<diagnostic_msgs::msg::DiagnosticArrayPubSubType>;
namespace levels = diagnostic_msgs::msg::DiagnosticStatus_Constants;
using doctortest::DoctorChild;
using doctortest::DoctorRun;

// Calls f every period on its own thread until destroyed.
class Ticker {
 public:
  Ticker(std::chrono::milliseconds period, std::function<void()> f)
      : thread_([this, period, f] {
          while (!stop_) {
            f();
            std::this_thread::sleep_for(period);
          }
        }) {}
  ~Ticker() {
    stop_ = true;
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

diagnostic_msgs::msg::DiagnosticArray array_of(
    uint8_t level, const std::string& name, const std::string& message,
    std::vector<std::pair<std::string, std::string>> values = {}) {
  diagnostic_msgs::msg::DiagnosticStatus status;
  status.level(level);
  status.name(name);
  status.message(message);
  status.hardware_id("test");
  for (const auto& kv : values) {
    diagnostic_msgs::msg::KeyValue pair;
    pair.key(kv.first);
    pair.value(kv.second);
    status.values().push_back(pair);
  }
  diagnostic_msgs::msg::DiagnosticArray array;
  array.status().push_back(status);
  return array;
}

class Doctor : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = kit::fresh_domain_id();
    std::string templ = ::testing::TempDir() + "doctor-shm-XXXXXX";
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    ASSERT_NE(mkdtemp(buf.data()), nullptr);
    empty_shm_ = buf.data();
  }
  void TearDown() override {
    nodes_.clear();
    ::rmdir(empty_shm_.c_str());
  }

  // A participant of this test named `name`.
  dds::Node& participant(const std::string& name) {
    dds::NodeOptions options;
    options.name = name;
    options.profiles_dir = kit::source_path("deploy/profiles");
    options.domain_id = domain_;
    nodes_.push_back(std::make_unique<dds::Node>(options));
    return *nodes_.back();
  }

  std::vector<std::string> env() const {
    return kit::component_env(domain_, kit::source_path("deploy/profiles"));
  }

  // Doctor on this domain with an empty shared-memory folder, listening `duration` s.
  DoctorChild start_doctor(const std::string& duration = "3", std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"--duration", duration, "--shm-dir", empty_shm_};
    args.insert(args.end(), extra.begin(), extra.end());
    return DoctorChild(args, env());
  }

  int domain_ = 0;
  std::string empty_shm_;
  kit::ShmGuard shm_guard_;
  std::vector<std::unique_ptr<dds::Node>> nodes_;
};

TEST_F(Doctor, CleanSystemExitsZeroAndListsWhoIsThere) {
  dds::Node& a = participant("test-clean-writer");
  dds::Node& b = participant("test-clean-reader");
  auto* writer = a.make_writer<CommandType>("rt/doctor_clean", "command");
  b.make_reader<CommandType>(
      "rt/doctor_clean", "command",
      [](const pasillo::msg::LaserCommand&, const eprosima::fastdds::dds::SampleInfo&) {});
  DiagnosticsWriter* diagnostics = a.make_writer<dds::DiagnosticsTopic>();
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(writer, 1, 30.0));
  Ticker tick(std::chrono::milliseconds(200),
              [&] { diagnostics->write(array_of(levels::OK, "clean: all", "fine")); });
  DoctorRun run = start_doctor().finish();
  EXPECT_EQ(run.status, 0) << run.text();
  ASSERT_TRUE(run.json.is_object()) << run.err;
  for (const auto& f : run.json["findings"]) EXPECT_EQ(f["severity"], "info") << run.text();
  int mine = 0;
  for (const auto& p : run.json["participants"]) {
    if (p["pid"] != std::to_string(getpid())) continue;
    ++mine;
    EXPECT_FALSE(p["host"].get<std::string>().empty());
    EXPECT_EQ(p["profile"], "loopback");
    EXPECT_TRUE(p["component"] == "test-clean-writer" || p["component"] == "test-clean-reader");
  }
  EXPECT_EQ(mine, 2) << run.text();
  bool seen_writer = false;
  for (const auto& e : run.json["endpoints"]) {
    if (e["topic"] == "rt/doctor_clean" && e["kind"] == "writer") {
      seen_writer = true;
      EXPECT_EQ(e["qos"]["reliability"], "RELIABLE");
    }
  }
  EXPECT_TRUE(seen_writer) << run.text();
}

TEST_F(Doctor, NamesTheReliabilityOfABestEffortWriterAndAReliableReader) {
  participant("test-qos-writer").make_writer<CommandType>("rt/doctor_qos", "sensor_data");
  participant("test-qos-reader")
      .make_reader<CommandType>(
          "rt/doctor_qos", "command",
          [](const pasillo::msg::LaserCommand&, const eprosima::fastdds::dds::SampleInfo&) {});
  DoctorRun run = start_doctor().finish();
  EXPECT_EQ(run.status, 2) << run.text();
  const auto f = run.finding("qos_incompatible", "rt/doctor_qos");
  ASSERT_FALSE(f.is_null()) << run.text();
  EXPECT_EQ(f["severity"], "error");
  const std::string message = f["message"];
  EXPECT_NE(message.find("reliability"), std::string::npos) << message;
  EXPECT_NE(message.find("test-qos-writer"), std::string::npos) << message;
  EXPECT_NE(message.find("test-qos-reader"), std::string::npos) << message;
}

TEST_F(Doctor, NamesTopicsWithoutReadersAndWithoutWriters) {
  dds::Node& node = participant("test-lonely");
  node.make_writer<CommandType>("rt/doctor_unread", "command");
  node.make_reader<CommandType>(
      "rt/doctor_unwritten", "command",
      [](const pasillo::msg::LaserCommand&, const eprosima::fastdds::dds::SampleInfo&) {});
  DoctorRun run = start_doctor().finish();
  EXPECT_EQ(run.status, 1) << run.text();
  EXPECT_FALSE(run.finding("no_readers", "rt/doctor_unread").is_null()) << run.text();
  EXPECT_FALSE(run.finding("no_writers", "rt/doctor_unwritten").is_null()) << run.text();
}

TEST_F(Doctor, ReportsAWarnStatusOfDiagnostics) {
  DiagnosticsWriter* diagnostics =
      participant("test-slow-laser").make_writer<dds::DiagnosticsTopic>();
  Ticker tick(std::chrono::milliseconds(200), [&] {
    diagnostics->write(array_of(levels::WARN, "laser: scan rate", "7.9 Hz, expected 10 Hz",
                                {{"rate_hz", "7.9"}, {"expected_hz", "10"}}));
  });
  DoctorRun run = start_doctor().finish();
  EXPECT_EQ(run.status, 1) << run.text();
  const auto f = run.finding("diagnostics_warn", "laser: scan rate");
  ASSERT_FALSE(f.is_null()) << run.text();
  const std::string message = f["message"];
  EXPECT_NE(message.find("expected 10 Hz"), std::string::npos) << message;
  EXPECT_NE(message.find("rate_hz=7.9"), std::string::npos) << message;
  EXPECT_NE(message.find("test-slow-laser"), std::string::npos) << message;
}

TEST_F(Doctor, NamesAComponentWhoseDiagnosticsStopped) {
  DiagnosticsWriter* diagnostics = participant("test-stale").make_writer<dds::DiagnosticsTopic>();
  DoctorChild doctor = start_doctor("5", {"--stale-s", "1.5"});
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(diagnostics, 1, 30.0));
  for (int i = 0; i < 3; ++i) {
    diagnostics->write(array_of(levels::OK, "stale: all", "fine"));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  DoctorRun run = doctor.finish();
  EXPECT_EQ(run.status, 2) << run.text();
  const auto f = run.finding("stale", "test-stale");
  ASSERT_FALSE(f.is_null()) << run.text();
  EXPECT_NE(f["message"].get<std::string>().find("stopped"), std::string::npos);
}

TEST_F(Doctor, NamesAComponentThatSendsNoDiagnostics) {
  // A participant called as a component that publishes rt/diagnostics, sending none.
  participant("pasillo-filter").make_writer<CommandType>("rt/doctor_silent", "command");
  participant("test-silent-reader")
      .make_reader<CommandType>(
          "rt/doctor_silent", "command",
          [](const pasillo::msg::LaserCommand&, const eprosima::fastdds::dds::SampleInfo&) {});
  DoctorRun run = start_doctor("4").finish();
  EXPECT_EQ(run.status, 1) << run.text();
  EXPECT_FALSE(run.finding("no_diagnostics", "pasillo-filter").is_null()) << run.text();
}

TEST_F(Doctor, NamesAHostWhoseClockIsOff) {
  // A participant that says it runs on another host, stamping its samples 2 s early.
  ::setenv("PASILLO_HOST", "doctor-test-far-host", 1);
  dds::Node& far = participant("test-far");
  ::unsetenv("PASILLO_HOST");
  DiagnosticsWriter* diagnostics = far.make_writer<dds::DiagnosticsTopic>();
  Ticker tick(std::chrono::milliseconds(200), [&] {
    eprosima::fastrtps::Time_t now;
    eprosima::fastrtps::Time_t::now(now);
    const eprosima::fastrtps::Time_t stamp(now.seconds - 2, now.nanosec);
    auto array = array_of(levels::OK, "far: all", "fine");
    diagnostics->get()->write_w_timestamp(&array, eprosima::fastdds::dds::HANDLE_NIL, stamp);
  });
  DoctorRun run = start_doctor().finish();
  EXPECT_EQ(run.status, 2) << run.text();
  const auto f = run.finding("clock_offset", "doctor-test-far-host");
  ASSERT_FALSE(f.is_null()) << run.text();
  EXPECT_EQ(f["severity"], "error");
  EXPECT_NE(f["message"].get<std::string>().find("behind"), std::string::npos) << f;
  bool announced = false;
  for (const auto& p : run.json["participants"]) announced |= p["host"] == "doctor-test-far-host";
  EXPECT_TRUE(announced) << run.text();
}

// A file in `dir` of `size` bytes; mapped (and kept open) when `keep` is not null.
void make_file(const std::string& path, int* keep) {
  const int fd = ::open(path.c_str(), O_CREAT | O_RDWR | O_EXCL, 0600);
  ASSERT_GE(fd, 0) << path;
  ASSERT_EQ(::ftruncate(fd, 4096), 0);
  if (keep == nullptr) {
    ::close(fd);
    return;
  }
  void* map = ::mmap(nullptr, 4096, PROT_READ, MAP_SHARED, fd, 0);
  ASSERT_NE(map, MAP_FAILED);
  *keep = fd;
}

TEST_F(Doctor, NamesSharedMemoryLeftoversAndNotTheFilesInUse) {
  // Names only this test makes, removed at the end; doctor here only reports. Data-sharing
  // names: kit::ShmGuard of a test running beside this one removes new fastrtps_* files.
  const std::string tag = "fast_datasharing_doctortest_" + std::to_string(getpid());
  const std::string dead = "/dev/shm/" + tag;
  const std::string dead_sem = "/dev/shm/sem." + tag + "_mutex";
  const std::string live = "/dev/shm/" + tag + "_live";
  int live_fd = -1;
  make_file(dead, nullptr);
  make_file(dead_sem, nullptr);
  make_file(live, &live_fd);
  DoctorRun run = DoctorChild({"--duration", "1"}, env()).finish();
  ::unlink(dead.c_str());
  ::unlink(dead_sem.c_str());
  ::unlink(live.c_str());
  ::close(live_fd);
  EXPECT_EQ(run.status, 1) << run.text();
  EXPECT_FALSE(run.finding("shm_leftover", dead).is_null()) << run.text();
  EXPECT_FALSE(run.finding("shm_leftover", dead_sem).is_null()) << run.text();
  EXPECT_TRUE(run.finding("shm_leftover", live).is_null()) << run.text();
}

TEST_F(Doctor, CleanRemovesOnlyTheUnusedFilesOfItsFolder) {
  const std::string dead = empty_shm_ + "/fastrtps_port7777";
  const std::string live = empty_shm_ + "/fastrtps_port7778";
  const std::string other = empty_shm_ + "/not_fastdds";
  int live_fd = -1;
  make_file(dead, nullptr);
  make_file(live, &live_fd);
  make_file(other, nullptr);
  DoctorRun run = start_doctor("1", {"--clean"}).finish();
  EXPECT_EQ(::access(dead.c_str(), F_OK), -1);
  EXPECT_EQ(::access(live.c_str(), F_OK), 0);
  EXPECT_EQ(::access(other.c_str(), F_OK), 0);
  ::unlink(dead.c_str());
  ::unlink(live.c_str());
  ::unlink(other.c_str());
  ::close(live_fd);
  EXPECT_EQ(run.status, 0) << run.text();
  EXPECT_FALSE(run.finding("shm_removed", dead).is_null()) << run.text();
}

TEST_F(Doctor, HumanOutputPutsTheSeverityFirst) {
  participant("test-human").make_writer<CommandType>("rt/doctor_human", "command");
  kit::ChildProcess doctor({PASILLO_CLI, "doctor", "--duration", "3", "--shm-dir", empty_shm_},
                           env());
  const auto status = doctor.wait_exit(60.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(WEXITSTATUS(*status), 1);
  const std::string out = doctor.stdout_text();
  EXPECT_NE(out.find("\n  warning no_readers"), std::string::npos) << out;
  EXPECT_NE(out.find("rt/doctor_human has writers but no readers"), std::string::npos) << out;
  EXPECT_NE(out.find("result: 0 errors, 1 warnings (exit 1)"), std::string::npos) << out;
}

}  // namespace
}  // namespace pasillo
