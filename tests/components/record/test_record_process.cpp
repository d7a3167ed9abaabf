// `pasillo record` as a process on a loopback domain, fed by this test's
// writers: every sample kept byte for byte with its counts, the file sound for
// McapReader::check() and for the MCAP project's own reader (@mcap/core, which
// also decodes the LaserScan ranges), a topic that starts later and a type the
// table does not know picked up with --all, splitting by duration and by size,
// the free-space floor, and kill -9 leaving every flushed chunk readable.
#include <signal.h>
#include <sys/statvfs.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "components/common/dds/raw_cdr_type.hpp"
#include "pasillo/msg/LaserStatePubSubTypes.h"
#include "tests/components/record/recording_test.hpp"

namespace pasillo {
namespace {

using recording_test::make_scan;
using ScanType = sensor_msgs::msg::LaserScanPubSubType;
using StateType = pasillo::msg::LaserStatePubSubType;

class Record : public recording_test::RecordingTest {};

std::vector<std::string> files_named(const std::string& dir, const std::string& prefix) {
  std::vector<std::string> out;
  for (int i = 1; i < 100; ++i) {
    const std::string p = dir + "/" + prefix + "_" + std::to_string(i) + ".mcap";
    if (!std::ifstream(p).good()) break;
    out.push_back(p);
  }
  return out;
}

// The @mcap/core check: manifest of what was published, then the node script.
void check_with_mcap_core(const std::string& file, const std::string& dir, std::size_t scans) {
  const std::string npm = std::string(PASILLO_BINARY_DIR) + "/npm";
  const std::string install = std::string(PASILLO_SOURCE_DIR) +
                              "/tests/components/mcap/install_mcap_core.sh '" + npm + "' > '" +
                              dir + "/npm.log' 2>&1";
  const int status = std::system(install.c_str());
  if (WIFEXITED(status) && WEXITSTATUS(status) == 77) {
    GTEST_SKIP() << "npm registry not reachable: @mcap/core not installed";
  }
  ASSERT_EQ(status, 0) << "install_mcap_core.sh failed, see " << dir << "/npm.log";
  std::ofstream manifest(dir + "/manifest.json");
  manifest << "{\"scan_topic\":\"/scan\",\"scans\":[";
  for (uint32_t i = 0; i < scans; ++i) {
    const auto scan = make_scan(i);
    manifest << (i ? "," : "") << "[";
    for (std::size_t j = 0; j < scan.ranges().size(); ++j) {
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.9g", static_cast<double>(scan.ranges()[j]));
      manifest << (j ? "," : "") << buf;
    }
    manifest << "]";
  }
  manifest << "]}\n";
  manifest.close();
  const std::string node = "node '" + std::string(PASILLO_SOURCE_DIR) +
                           "/tests/components/record/read_recording.mjs' '" + npm + "' '" + file +
                           "' '" + dir + "/manifest.json' > '" + dir + "/node.log' 2>&1";
  const int read = std::system(node.c_str());
  std::ifstream log(dir + "/node.log");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_EQ(read, 0) << text.str();
  std::printf("%s", text.str().c_str());
}

TEST_F(Record, KeepsEverySampleAsPublished) {
  const std::string file = path("flight.mcap");
  kit::ChildProcess& rec = pasillo({"record", "--topics", "/scan", "rt/laser_state", "-o", file});
  auto* scans = domain_->writer<ScanType>("rt/scan", "sensor_data");
  auto* states = domain_->writer<StateType>("rt/laser_state", "state");
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(scans, 1, 15.0)) << rec.stderr_text();
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(states, 1, 15.0)) << rec.stderr_text();
  for (uint32_t i = 0; i < 3; ++i) {
    pasillo::msg::LaserState state;
    state.state(2);
    state.frames_good(i);
    state.device("emulator");
    ASSERT_TRUE(states->write(state));
  }
  const auto sent = publish_scans(scans, 0, 120, 40.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(rec.terminate(10.0), 0) << rec.stderr_text();

  mcap::McapReader reader;
  ASSERT_TRUE(reader.open(file)) << reader.error();
  EXPECT_TRUE(reader.check().empty()) << reader.check().front();
  ASSERT_TRUE(reader.has_summary());
  EXPECT_EQ(reader.header().profile, "ros2");
  const mcap::Channel* scan_channel = channel(reader, "/scan");
  ASSERT_NE(scan_channel, nullptr);
  EXPECT_EQ(scan_channel->message_encoding, "cdr");
  const mcap::Schema& schema = reader.schemas().at(scan_channel->schema_id);
  EXPECT_EQ(schema.name, "sensor_msgs/msg/LaserScan");
  EXPECT_EQ(schema.encoding, "ros2msg");
  const std::string text(schema.data.begin(), schema.data.end());
  EXPECT_NE(text.find("MSG: std_msgs/Header"), std::string::npos) << text;
  const std::string qos = scan_channel->metadata.at("offered_qos_profiles");
  EXPECT_NE(qos.find("reliability: 2"), std::string::npos) << qos;  // best effort
  EXPECT_NE(qos.find("durability: 2"), std::string::npos) << qos;   // volatile
  const std::string state_qos =
      channel(reader, "/laser_state")->metadata.at("offered_qos_profiles");
  EXPECT_NE(state_qos.find("reliability: 1"), std::string::npos) << state_qos;
  EXPECT_NE(state_qos.find("durability: 1"), std::string::npos) << state_qos;

  const auto got = on_topic(reader, "/scan");
  ASSERT_EQ(got.size(), sent.size()) << rec.stdout_text();
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_TRUE(got[i].data == sent[i]) << "scan " << i;
    EXPECT_GT(got[i].publish_time, 0u);
    EXPECT_GE(got[i].log_time + 5000000u, got[i].publish_time) << "receive after publish";
  }
  const auto got_states = on_topic(reader, "/laser_state");
  ASSERT_EQ(got_states.size(), 3u);
  for (std::size_t i = 0; i < got_states.size(); ++i) {
    // Compared decoded: the writer's CDR padding bytes are not defined.
    pasillo::msg::LaserState state;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(
        static_cast<uint32_t>(got_states[i].data.size()));
    std::copy(got_states[i].data.begin(), got_states[i].data.end(), payload.data);
    payload.length = static_cast<uint32_t>(got_states[i].data.size());
    StateType type;
    ASSERT_TRUE(type.deserialize(&payload, &state));
    EXPECT_EQ(state.frames_good(), i);
    EXPECT_EQ(state.device(), "emulator");
  }
  // The summary names every topic with its counts.
  const std::string out = rec.stdout_text();
  EXPECT_NE(out.find("/scan"), std::string::npos) << out;
  EXPECT_NE(out.find(" 120       120      0"), std::string::npos) << out;
  EXPECT_NE(rec.stderr_text().find("summary topic=rt/scan"), std::string::npos);

  check_with_mcap_core(file, dir_, sent.size());
}

TEST_F(Record, AllPicksUpLateTopicsAndUnknownTypes) {
  const std::string file = path("all.mcap");
  kit::ChildProcess& rec = pasillo({"record", "--all", "--exclude", "/scan_filtered", "-o", file});
  auto* scans = domain_->writer<ScanType>("rt/scan", "sensor_data");
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(scans, 1, 15.0)) << rec.stderr_text();
  publish_scans(scans, 0, 20, 40.0);
  auto* excluded = domain_->writer<ScanType>("rt/scan_filtered", "sensor_data");
  // Started after the recorder: a topic the table does not know, of a known type...
  auto* late = domain_->writer<ScanType>("rt/late_scan", "sensor_data");
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(late, 1, 15.0)) << rec.stderr_text();
  publish_scans(late, 100, 10, 40.0);
  publish_scans(excluded, 0, 5, 40.0);
  // ... and a type nobody knows, written as raw bytes.
  namespace fdds = eprosima::fastdds::dds;
  fdds::DomainParticipant* participant = domain_->node().participant();
  fdds::TypeSupport raw(new dds::RawCdrType("acme::Thing"));
  ASSERT_EQ(raw.register_type(participant), ReturnCode_t::RETCODE_OK);
  fdds::Topic* topic =
      participant->create_topic("acme_things", "acme::Thing", fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataWriterQos wqos = fdds::DATAWRITER_QOS_DEFAULT;
  wqos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  fdds::DataWriter* thing = publisher->create_datawriter(topic, wqos);
  ASSERT_NE(thing, nullptr);
  ASSERT_TRUE(kit::wait_until(
      [&] {
        fdds::PublicationMatchedStatus s;
        thing->get_publication_matched_status(s);
        return s.current_count > 0;
      },
      15.0));
  dds::RawCdrSample sample;
  sample.bytes = {0, 1, 0, 0, 42, 0, 0, 0};
  for (int i = 0; i < 5; ++i) ASSERT_EQ(thing->write(&sample), true);
  ASSERT_EQ(thing->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0)),
            ReturnCode_t::RETCODE_OK);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(rec.terminate(10.0), 0) << rec.stderr_text();

  mcap::McapReader reader;
  ASSERT_TRUE(reader.open(file)) << reader.error();
  EXPECT_TRUE(reader.check().empty()) << reader.check().front();
  EXPECT_EQ(on_topic(reader, "/scan").size(), 20u);
  EXPECT_EQ(on_topic(reader, "/late_scan").size(), 10u);
  EXPECT_EQ(channel(reader, "/scan_filtered"), nullptr);
  const mcap::Channel* late_channel = channel(reader, "/late_scan");
  ASSERT_NE(late_channel, nullptr);
  EXPECT_EQ(reader.schemas().at(late_channel->schema_id).name, "sensor_msgs/msg/LaserScan");
  const mcap::Channel* things = channel(reader, "acme_things");
  ASSERT_NE(things, nullptr);
  EXPECT_EQ(things->schema_id, 0) << "no schema for a type idl/ does not define";
  const auto got = on_topic(reader, "acme_things");
  ASSERT_EQ(got.size(), 5u);
  EXPECT_EQ(got[0].data, sample.bytes);
  const std::string err = rec.stderr_text();
  EXPECT_NE(err.find("no_schema topic=acme_things"), std::string::npos) << err;
  EXPECT_NE(rec.stdout_text().find("none"), std::string::npos) << rec.stdout_text();
  publisher->delete_datawriter(thing);
  participant->delete_publisher(publisher);
  participant->delete_topic(topic);
}

// Every part sound and named _1, _2...; together every sample once.
void expect_parts(const std::vector<std::string>& parts,
                  const std::vector<std::vector<uint8_t>>& sent) {
  std::vector<std::vector<uint8_t>> got;
  for (const std::string& p : parts) {
    mcap::McapReader reader;
    ASSERT_TRUE(reader.open(p)) << reader.error();
    EXPECT_TRUE(reader.check().empty()) << p << ": " << reader.check().front();
    ASSERT_NE(recording_test::RecordingTest::channel(reader, "/scan"), nullptr) << p;
    for (auto& m : recording_test::RecordingTest::on_topic(reader, "/scan")) got.push_back(m.data);
  }
  ASSERT_EQ(got.size(), sent.size());
  for (std::size_t i = 0; i < got.size(); ++i) ASSERT_TRUE(got[i] == sent[i]) << "scan " << i;
}

TEST_F(Record, SplitsByDuration) {
  kit::ChildProcess& rec =
      pasillo({"record", "--topics", "/scan", "--split-duration", "1", "-o", path("parts.mcap")});
  auto* scans = domain_->writer<ScanType>("rt/scan", "sensor_data");
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(scans, 1, 15.0)) << rec.stderr_text();
  const auto sent = publish_scans(scans, 0, 140, 40.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(rec.terminate(10.0), 0) << rec.stderr_text();
  const auto parts = files_named(dir_, "parts");
  EXPECT_GE(parts.size(), 3u) << rec.stdout_text();
  expect_parts(parts, sent);
}

TEST_F(Record, SplitsBySize) {
  kit::ChildProcess& rec =
      pasillo({"record", "--topics", "/scan", "--split-size", "0.2", "--compression", "none",
               "--flush-s", "0.2", "-o", path("sized")});
  auto* scans = domain_->writer<ScanType>("rt/scan", "sensor_data");
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(scans, 1, 15.0)) << rec.stderr_text();
  const auto sent = publish_scans(scans, 0, 140, 40.0);  // 140 x 4.4 kB
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(rec.terminate(10.0), 0) << rec.stderr_text();
  const auto parts = files_named(dir_, "sized");
  EXPECT_GE(parts.size(), 2u) << rec.stdout_text();
  expect_parts(parts, sent);
}

TEST_F(Record, NeverOverwritesAndStopsAtTheDiskFloor) {
  const std::string file = path("kept.mcap");
  std::ofstream(file) << "an earlier flight";
  // A floor above the free space: a clean stop, one line, exit 3, no file.
  kit::ChildProcess& full =
      pasillo({"record", "--all", "--min-free-mb", "1e12", "-o", path("floor.mcap")});
  const auto status = full.wait_exit(20.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 3) << full.stderr_text();
  const std::string err = full.stderr_text();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("below --min-free-mb"), std::string::npos) << err;
  EXPECT_FALSE(std::ifstream(path("floor.mcap")).good());
  // A folder that does not exist yet: made, with a timestamped name inside.
  kit::ChildProcess& fresh =
      pasillo({"record", "--all", "-o", path("new/folder/"), "--duration-s", "0.5"});
  const auto fresh_status = fresh.wait_exit(20.0);
  ASSERT_TRUE(fresh_status.has_value());
  EXPECT_TRUE(WIFEXITED(*fresh_status) && WEXITSTATUS(*fresh_status) == 0) << fresh.stderr_text();
  EXPECT_NE(fresh.stdout_text().find("file " + path("new/folder") + "/pasillo_"), std::string::npos)
      << fresh.stdout_text();
  // An existing name: the recorder writes beside it.
  kit::ChildProcess& rec = pasillo({"record", "--all", "-o", file, "--duration-s", "1"});
  ASSERT_TRUE(rec.wait_exit(20.0).has_value());
  std::ifstream old(file);
  std::string line;
  std::getline(old, line);
  EXPECT_EQ(line, "an earlier flight");
  mcap::McapReader reader;
  EXPECT_TRUE(reader.open(path("kept-2.mcap"))) << reader.error() << rec.stdout_text();
}

// Free space where `dir` is [MB].
double free_mb(const std::string& dir) {
  struct statvfs vfs {};
  if (::statvfs(dir.c_str(), &vfs) != 0) return -1.0;
  return static_cast<double>(vfs.f_bavail) * static_cast<double>(vfs.f_frsize) / (1024.0 * 1024.0);
}

TEST_F(Record, StopsCleanlyWhenTheDiskFillsUp) {
  // The floor 40 MB under the free space; then this test fills 80 MB beside the file.
  const double floor_mb = free_mb(dir_) - 40.0;
  ASSERT_GT(floor_mb, 100.0) << "not enough free space for this test";
  const std::string file = path("filling.mcap");
  kit::ChildProcess& rec = pasillo(
      {"record", "--topics", "/scan", "--min-free-mb", std::to_string(floor_mb), "-o", file});
  auto* scans = domain_->writer<ScanType>("rt/scan", "sensor_data");
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(scans, 1, 15.0)) << rec.stderr_text();
  const auto sent = publish_scans(scans, 0, 40, 40.0);
  const std::string filler = path("filler.bin");
  {
    std::ofstream out(filler, std::ios::binary);
    const std::vector<char> block(1 << 20, 'x');
    for (int i = 0; i < 80; ++i)
      out.write(block.data(), static_cast<std::streamsize>(block.size()));
  }
  const auto status = rec.wait_exit(15.0);
  std::remove(filler.c_str());
  ASSERT_TRUE(status.has_value()) << "the recorder did not stop at the floor";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 3) << rec.stderr_text();
  EXPECT_NE(rec.stderr_text().find("pasillo record: stopped: "), std::string::npos)
      << rec.stderr_text();
  mcap::McapReader reader;
  ASSERT_TRUE(reader.open(file)) << reader.error();
  EXPECT_TRUE(reader.check().empty()) << "closed cleanly";
  const auto got = on_topic(reader, "/scan");
  ASSERT_EQ(got.size(), sent.size());
  for (std::size_t i = 0; i < got.size(); ++i) ASSERT_TRUE(got[i].data == sent[i]) << i;
}

TEST_F(Record, KillNineLeavesTheFlushedChunks) {
  const std::string file = path("killed.mcap");
  kit::ChildProcess& rec = pasillo({"record", "--topics", "/scan", "-o", file});
  auto* scans = domain_->writer<ScanType>("rt/scan", "sensor_data");
  ASSERT_TRUE(kit::LoopbackDomain::wait_matched(scans, 1, 15.0)) << rec.stderr_text();
  const auto sent = publish_scans(scans, 0, 120, 40.0);  // 3 s
  rec.signal(SIGKILL);
  ASSERT_TRUE(rec.wait_exit(10.0).has_value());
  mcap::McapReader reader;
  ASSERT_TRUE(reader.open(file)) << reader.error();
  EXPECT_FALSE(reader.has_summary());
  const auto got = on_topic(reader, "/scan", true);
  // Flushed at least every second: at most ~1 s of scans (40) missing, plus margin.
  EXPECT_GE(got.size(), sent.size() - 60) << "unreadable bytes " << reader.unreadable_bytes();
  ASSERT_LE(got.size(), sent.size());
  for (std::size_t i = 0; i < got.size(); ++i) ASSERT_TRUE(got[i].data == sent[i]) << i;
  std::printf("kill -9: %zu of %zu scans readable, %llu bytes after the last record\n", got.size(),
              sent.size(), static_cast<unsigned long long>(reader.unreadable_bytes()));
}

}  // namespace
}  // namespace pasillo
