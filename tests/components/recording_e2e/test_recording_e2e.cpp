// The flight recorder end to end, real processes on a loopback test domain: the
// URG emulator replaying a real log -> pasillo-laser -> pasillo-filter ->
// pasillo-navigator, recorded by `pasillo record --all --attach navigator.yaml
// --attach filter.yaml`. Then: `pasillo bag check` exit 0; `bag info --format json`
// counts equal to the recorder's summary (its stdout and its Metadata record);
// the recorded /scan played to a fresh filter + navigator (recorded again) gives
// the same yaw commands for the scans both runs saw; `pasillo nav replay` without
// --config (the recorded navigator.yaml) reproduces every recorded command bit
// for bit; a copy cut mid-chunk recovers to a file `bag check` passes; @mcap/core
// reads the original and the recovered file and decodes the ranges this test
// received live from the laser.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "components/common/mcap/reader.hpp"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

using ScanType = sensor_msgs::msg::LaserScanPubSubType;
using YawType = pasillo::msg::YawCommandPubSubType;
const std::string kLog = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";
const std::string kNavigatorYaml = kit::source_path("deploy/config/navigator.yaml");
const std::string kFilterYaml = kit::source_path("deploy/config/filter.yaml");
constexpr const char* kNavigatorId = "nav_e2e";

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

template <class PubSubType>
typename PubSubType::type decode(const mcap::RecordedMessage& m) {
  typename PubSubType::type out;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(m.data.size()));
  std::copy(m.data.begin(), m.data.end(), payload.data);
  payload.length = static_cast<uint32_t>(m.data.size());
  PubSubType type;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

int64_t stamp_ns(const builtin_interfaces::msg::Time& t) {
  return static_cast<int64_t>(t.sec()) * 1000000000 + t.nanosec();
}

std::vector<mcap::RecordedMessage> on_topic(mcap::McapReader& reader, const std::string& topic) {
  std::vector<mcap::RecordedMessage> out;
  uint16_t id = 0;
  for (const auto& [cid, channel] : reader.channels()) {
    if (channel.topic == topic) id = cid;
  }
  for (mcap::RecordedMessage& m : reader.messages(mcap::MessageOrder::kLogTime)) {
    if (m.channel_id == id && id != 0) out.push_back(std::move(m));
  }
  return out;
}

// The recorder's stdout summary: topic -> written.
std::map<std::string, uint64_t> summary_written(const std::string& out) {
  std::map<std::string, uint64_t> written;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string topic, type;
    uint64_t received = 0, w = 0;
    if (words >> topic >> type >> received >> w && topic[0] == '/') written[topic] = w;
  }
  return written;
}

class RecordingE2e : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "recording-e2e-" + std::to_string(getpid());
    ASSERT_EQ(std::system(("rm -rf '" + dir_ + "' && mkdir -p '" + dir_ + "'").c_str()), 0);
    domain_ = std::make_unique<kit::LoopbackDomain>("recording-e2e");
  }
  void TearDown() override {
    domain_.reset();
    for (auto& p : children_) {
      if (p->running()) p->terminate();
    }
    children_.clear();
    EXPECT_TRUE(shm_.new_files().empty()) << "Fast DDS files left in /dev/shm";
    if (!HasFailure()) std::system(("rm -rf '" + dir_ + "'").c_str());
  }

  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  kit::ChildProcess& start(std::vector<std::string> argv) {
    children_.push_back(std::make_unique<kit::ChildProcess>(argv, domain_->env()));
    return *children_.back();
  }
  kit::ChildProcess& pasillo(std::vector<std::string> args) {
    args.insert(args.begin(), PASILLO_CLI);
    return start(args);
  }
  // `pasillo ARGS...` to its end.
  CliRun run(std::vector<std::string> args, double timeout_s = 120.0) {
    kit::ChildProcess& p = pasillo(std::move(args));
    CliRun r;
    const auto status = p.wait_exit(timeout_s);
    if (status && WIFEXITED(*status)) r.status = WEXITSTATUS(*status);
    if (!status) p.terminate();
    r.out = p.stdout_text();
    r.err = p.stderr_text();
    return r;
  }
  static bool subscribed(kit::ChildProcess& rec, const std::vector<std::string>& topics) {
    const std::string err = rec.stderr_text();
    for (const std::string& t : topics) {
      if (err.find("subscribed topic=" + t + " ") == std::string::npos) return false;
    }
    return true;
  }
  // @mcap/core's reading of `file` against the scans received live; "" when npm is not
  // reachable (the check is then skipped), else the script's line.
  std::string read_with_mcap_core(const std::string& file, const std::string& manifest,
                                  int* status) {
    const std::string npm = std::string(PASILLO_BINARY_DIR) + "/npm";
    const int installed =
        std::system((kit::source_path("tests/components/mcap/install_mcap_core.sh") + " '" + npm +
                     "' > '" + dir_ + "/npm.log' 2>&1")
                        .c_str());
    if (WIFEXITED(installed) && WEXITSTATUS(installed) == 77) return "";
    EXPECT_EQ(installed, 0) << "install_mcap_core.sh failed, see " << dir_ << "/npm.log";
    const std::string log = dir_ + "/node.log";
    *status = std::system(
        ("node '" +
         kit::source_path("tests/components/recording_e2e/read_scans_with_mcap_core.mjs") + "' '" +
         npm + "' '" + file + "' '" + manifest + "' > '" + log + "' 2>&1")
            .c_str());
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  kit::ShmGuard shm_;
  std::string dir_;
  std::unique_ptr<kit::LoopbackDomain> domain_;
  std::vector<std::unique_ptr<kit::ChildProcess>> children_;
};

TEST_F(RecordingE2e, RecordCheckPlayReplayRecoverRead) {
  // ---- first run: the chain on the log, recorded with its configuration --------------
  const std::string first = path("first.mcap");
  kit::ChildProcess& rec = pasillo({"record", "--all", "-o", first, "--flush-s", "0.25", "--attach",
                                    kNavigatorYaml, "--attach", kFilterYaml, "--min-free-mb", "0"});
  const std::string link = path("urg");
  start({PASILLO_URG_EMULATOR, "--log", kLog, "--pty-link", link});
  ASSERT_TRUE(kit::wait_until([&] { return ::access(link.c_str(), F_OK) == 0; }, 10.0));
  kit::ChildProcess& laser = start({PASILLO_LASER, "--port", link, "--wait-for-commands"});
  kit::ChildProcess& filter = start({PASILLO_FILTER, "--config", kFilterYaml});
  kit::ChildProcess& nav = start(
      {PASILLO_NAVIGATOR, "--id", kNavigatorId, "--method", "nd", "--config", kNavigatorYaml});
  auto witness = domain_->sample<ScanType>("rt/scan", "sensor_data");
  ASSERT_TRUE(kit::wait_until(
      [&] {
        return subscribed(rec, {"rt/scan", "rt/scan_filtered", "rt/yaw_cmd"});
      },
      30.0))
      << rec.stderr_text();
  // One command each, no retry: the recorder's reader of rt/laser_cmd is not the laser's.
  for (const char* command : {"init", "start"}) {
    const CliRun r = run({"laser", command, "--timeout-s", "20"}, 40.0);
    ASSERT_EQ(r.status, 0) << command << ": " << r.err;
    std::printf("laser %s: %s", command, r.out.c_str());
  }
  ASSERT_TRUE(witness->wait_for(1, 10.0)) << "no scan after one START\n" << laser.stderr_text();
  std::this_thread::sleep_for(std::chrono::seconds(10));  // ~10 scans/s (the log's rate)
  ASSERT_EQ(run({"laser", "stop", "--timeout-s", "20"}, 40.0).status, 0);
  EXPECT_EQ(laser.terminate(10.0), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the last commands
  const std::vector<sensor_msgs::msg::LaserScan> received = witness->samples();
  ASSERT_EQ(rec.terminate(10.0), 0) << rec.stderr_text();
  const std::string summary = rec.stdout_text();
  EXPECT_EQ(filter.terminate(10.0), 0);
  EXPECT_EQ(nav.terminate(10.0), 0);
  std::printf("%s", summary.c_str());
  {
    std::istringstream log(rec.stderr_text());  // what the recorder said about the commands
    for (std::string line; std::getline(log, line);) {
      if (line.find("laser_cmd") != std::string::npos) std::printf("record: %s\n", line.c_str());
    }
  }

  // ---- bag check, bag info against the recorder's summary --------------------------------
  const CliRun check = run({"bag", "check", first});
  EXPECT_EQ(check.status, 0) << check.out << check.err;
  const CliRun info = run({"bag", "info", first, "--format", "json"});
  ASSERT_EQ(info.status, 0) << info.err;
  const nlohmann::json j = nlohmann::json::parse(info.out);
  std::map<std::string, uint64_t> info_counts;
  for (const auto& t : j["topics"]) info_counts[t["topic"]] = t["count"];
  std::map<std::string, std::string> recorded_summary;
  for (const auto& m : j["metadata"]) {
    if (m["name"] == "pasillo.record.summary") {
      for (auto it = m["metadata"].begin(); it != m["metadata"].end(); ++it) {
        recorded_summary[it.key()] = it.value();
      }
    }
  }
  ASSERT_FALSE(recorded_summary.empty()) << info.out;
  const std::map<std::string, uint64_t> written = summary_written(summary);
  for (const char* topic : {"/scan", "/scan_filtered", "/yaw_cmd"}) {
    ASSERT_EQ(info_counts.count(topic), 1u) << topic << "\n" << info.out;
    EXPECT_EQ(info_counts[topic], written.at(topic)) << topic;
    EXPECT_EQ(std::to_string(info_counts[topic]), recorded_summary[std::string(topic) + ".written"])
        << topic;
    EXPECT_EQ(recorded_summary[std::string(topic) + ".written"],
              recorded_summary[std::string(topic) + ".received"])
        << topic;
  }
  // The laser commands: printed, not judged. Each `pasillo laser` is a new volatile writer,
  // and a reader that has not matched it yet when it writes skips the sample (the CLI gives
  // the readers 300 ms after the laser's reader matched): a recorder can miss one on a loaded
  // machine (2 of 3 in one fresh-clone CI run), and no one-shot writer can guarantee it.
  std::printf(
      "laser commands recorded: %llu of 3\n",
      static_cast<unsigned long long>(written.count("/laser_cmd") ? written.at("/laser_cmd") : 0u));
  std::vector<std::string> attachments;
  for (const auto& a : j["attachments"]) attachments.push_back(a["name"]);
  EXPECT_EQ(attachments, (std::vector<std::string>{"navigator.yaml", "filter.yaml"}));

  mcap::McapReader reader;
  ASSERT_TRUE(reader.open(first)) << reader.error();
  const auto scans = on_topic(reader, "/scan");
  const auto commands = on_topic(reader, "/yaw_cmd");
  ASSERT_GE(scans.size(), 60u);
  ASSERT_GE(commands.size() + 5, scans.size());

  // ---- the recorded /scan played to a fresh filter + navigator, recorded again ----------
  kit::ChildProcess& filter2 = start({PASILLO_FILTER, "--config", kFilterYaml});
  kit::ChildProcess& nav2 = start(
      {PASILLO_NAVIGATOR, "--id", kNavigatorId, "--method", "nd", "--config", kNavigatorYaml});
  const std::string second = path("second.mcap");
  kit::ChildProcess& rec2 = pasillo({"record", "--all", "-o", second, "--min-free-mb", "0"});
  ASSERT_TRUE(kit::wait_until(
      [&] {
        return subscribed(rec2, {"rt/scan_filtered", "rt/yaw_cmd"});
      },
      30.0))
      << rec2.stderr_text();
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the writers' side of the matches
  const CliRun play = run({"play", first, "--topics", "/scan", "--wait-s", "20", "--min-readers",
                           "3"});  // filter2, rec2, the witness
  EXPECT_EQ(play.status, 0) << play.err;
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(rec2.terminate(10.0), 0) << rec2.stderr_text();
  EXPECT_EQ(filter2.terminate(10.0), 0);
  EXPECT_EQ(nav2.terminate(10.0), 0);
  mcap::McapReader reader2;
  ASSERT_TRUE(reader2.open(second)) << reader2.error();
  const auto commands2 = on_topic(reader2, "/yaw_cmd");
  std::map<int64_t, pasillo::msg::YawCommand> by_stamp;
  for (const auto& m : commands) {
    const auto c = decode<YawType>(m);
    by_stamp[stamp_ns(c.stamp())] = c;
  }
  std::size_t both = 0;
  for (const auto& m : commands2) {
    const auto b = decode<YawType>(m);
    auto it = by_stamp.find(stamp_ns(b.stamp()));
    if (it == by_stamp.end()) continue;
    ++both;
    const auto& a = it->second;
    const float ya = a.yaw_rad(), yb = b.yaw_rad();
    EXPECT_EQ(std::memcmp(&ya, &yb, sizeof ya), 0)
        << "stamp " << stamp_ns(b.stamp()) << ": " << ya << " then " << yb;
    EXPECT_EQ(a.situation(), b.situation());
    EXPECT_EQ(a.method(), b.method());
  }
  std::printf("second run: %zu commands, %zu with a first-run command of the same stamp (of %zu)\n",
              commands2.size(), both, commands.size());
  EXPECT_GE(both + 3, commands.size());  // best-effort hops may drop a scan or two

  // ---- nav replay with the recorded configuration ------------------------------------
  const CliRun replay = run({"nav", "replay", first, "--format", "json"});
  EXPECT_EQ(replay.status, 0) << replay.out << replay.err;
  const nlohmann::json r = nlohmann::json::parse(replay.out);
  EXPECT_EQ(r["config"], "recorded with the flight (attachment navigator.yaml)");
  EXPECT_EQ(r["source"], kNavigatorId);
  EXPECT_GT(r["paired"].get<int>(), 0);
  EXPECT_EQ(r["exact"], r["paired"]);
  std::printf("nav replay: paired %d exact %d of %d commands\n", r["paired"].get<int>(),
              r["exact"].get<int>(), r["commands"].get<int>());

  // ---- a copy cut mid-chunk, recovered --------------------------------------------------
  const std::vector<mcap::ChunkIndex>& chunks = reader.chunk_indexes();
  ASSERT_GE(chunks.size(), 3u);
  const mcap::ChunkIndex& middle = chunks[chunks.size() / 2];
  const uint64_t cut_at = middle.chunk_start_offset + middle.chunk_length / 2;
  const std::string cut = path("cut.mcap");
  std::filesystem::copy_file(first, cut);
  std::filesystem::resize_file(cut, cut_at);
  EXPECT_NE(run({"bag", "check", cut}).status, 0);
  const std::string recovered = path("recovered.mcap");
  const CliRun recover = run({"bag", "recover", cut, "-o", recovered});
  EXPECT_EQ(recover.status, 0) << recover.out << recover.err;
  const CliRun check2 = run({"bag", "check", recovered});
  EXPECT_EQ(check2.status, 0) << check2.out << check2.err;
  std::printf("cut at byte %llu (chunk %zu of %zu): %s", static_cast<unsigned long long>(cut_at),
              chunks.size() / 2, chunks.size(), recover.out.c_str());

  // ---- @mcap/core on the original and the recovered file ------------------------------
  const std::string manifest = path("received.json");
  {
    std::ofstream out(manifest);
    out << "{";
    for (std::size_t i = 0; i < received.size(); ++i) {
      out << (i ? "," : "") << "\"" << received[i].header().stamp().sec() << "."
          << received[i].header().stamp().nanosec() << "\":[";
      for (std::size_t k = 0; k < received[i].ranges().size(); ++k) {
        const float x = received[i].ranges()[k];
        char buf[32];
        if (std::isnan(x)) {
          std::snprintf(buf, sizeof buf, "null");
        } else if (std::isinf(x)) {
          std::snprintf(buf, sizeof buf, x > 0 ? "1e39" : "-1e39");
        } else {
          std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(x));
        }
        out << (k ? "," : "") << buf;
      }
      out << "]";
    }
    out << "}\n";
  }
  for (const std::string& file : {first, recovered}) {
    int status = -1;
    const std::string line = read_with_mcap_core(file, manifest, &status);
    if (line.empty()) GTEST_SKIP() << "npm registry not reachable: @mcap/core not installed";
    EXPECT_EQ(status, 0) << line;
    std::printf("%s", line.c_str());
  }
  std::printf("first run: %zu scans recorded, %zu received by the test\n", scans.size(),
              received.size());
  EXPECT_GE(received.size() + 2, scans.size());
}

}  // namespace
}  // namespace pasillo
