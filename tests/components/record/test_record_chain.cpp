// The real chain recorded and played back: the URG emulator replaying a real
// log on a pty, pasillo-laser and pasillo-filter, recorded by `pasillo record
// --all`: every scan the laser counted in its last rt/laser_state and every
// scan a second subscriber (this test) received is in the file, one filtered
// scan per scan, and the laser's mount (rt/tf_static) once. Then the recorded rt/scan alone is
// played to a fresh pasillo-filter: its output, recorded again, is the live
// filter's output scan for scan.
#include <sys/wait.h>

#include <cmath>
#include <map>

#include "pasillo/msg/LaserStatePubSubTypes.h"
#include "tests/components/record/recording_test.hpp"
#include "tf2_msgs/msg/TFMessagePubSubTypes.h"

namespace pasillo {
namespace {

using ScanType = sensor_msgs::msg::LaserScanPubSubType;
const std::string kLog = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";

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

class RecordChain : public recording_test::RecordingTest {
 protected:
  kit::ChildProcess& start(std::vector<std::string> argv) {
    children_.push_back(std::make_unique<kit::ChildProcess>(argv, domain_->env()));
    return *children_.back();
  }
  // `pasillo laser COMMAND`, exit 0.
  void laser_command(const std::string& command) {
    kit::ChildProcess& cmd = pasillo({"laser", command, "--timeout-s", "15"});
    const auto status = cmd.wait_exit(30.0);
    ASSERT_TRUE(status.has_value());
    ASSERT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << cmd.stderr_text();
  }
};

TEST_F(RecordChain, EveryScanRecordedAndTheFilterRunsAgainOnThePlayback) {
  const std::string live = path("live.mcap");
  kit::ChildProcess& rec = pasillo({"record", "--all", "-o", live});
  const std::string link = path("urg");
  start({PASILLO_URG_EMULATOR, "--log", kLog, "--pty-link", link});
  ASSERT_TRUE(kit::wait_until([&] { return ::access(link.c_str(), F_OK) == 0; }, 10.0));
  kit::ChildProcess& laser = start({PASILLO_LASER, "--port", link, "--wait-for-commands"});
  kit::ChildProcess& filter = start({PASILLO_FILTER});
  auto witness = domain_->sample<ScanType>("rt/scan", "sensor_data");
  // The recorder has a reader on both scan topics before the first scan.
  ASSERT_TRUE(kit::wait_until(
      [&] {
        const std::string err = rec.stderr_text();
        return err.find("subscribed topic=rt/scan ") != std::string::npos &&
               err.find("subscribed topic=rt/scan_filtered ") != std::string::npos;
      },
      20.0))
      << rec.stderr_text();
  laser_command("init");
  // `pasillo laser` takes the acknowledgment of the first matched reader, and the
  // recorder's can come before the laser's: the command is then lost for the laser
  // (docs/RECORDING.md, "Left open"). Sent again after 5 s without a scan.
  bool sending = false;
  for (int attempt = 0; attempt < 3 && !sending; ++attempt) {
    laser_command("start");
    sending = kit::wait_until([&] { return witness->count() > 0; }, 5.0);
    if (!sending) std::printf("laser: no scan 5 s after start, start again\n");
  }
  ASSERT_TRUE(sending) << "the laser sends no scan\n" << laser.stderr_text();
  std::this_thread::sleep_for(std::chrono::seconds(4));
  laser_command("stop");
  EXPECT_EQ(laser.terminate(10.0), 0);                           // no scan after this
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // the last filtered scans
  const std::size_t witnessed = witness->count();
  ASSERT_EQ(rec.terminate(10.0), 0) << rec.stderr_text();
  EXPECT_EQ(filter.terminate(10.0), 0);

  mcap::McapReader reader;
  ASSERT_TRUE(reader.open(live)) << reader.error();
  EXPECT_TRUE(reader.check().empty());
  const auto scans = on_topic(reader, "/scan");
  const auto filtered = on_topic(reader, "/scan_filtered");
  const auto states = on_topic(reader, "/laser_state");
  ASSERT_FALSE(states.empty());
  const auto last_state = decode<pasillo::msg::LaserStatePubSubType>(states.back());
  std::printf(
      "live: %zu scans, %zu filtered, laser frames_good %u (last state), %zu states, %zu scans "
      "received by the test\n",
      scans.size(), filtered.size(), last_state.frames_good(), states.size(), witnessed);
  ASSERT_GE(scans.size(), 20u);
  // The last state may be older than the last scans (published once per second).
  EXPECT_GE(scans.size(), last_state.frames_good()) << rec.stdout_text();
  EXPECT_EQ(scans.size(), witnessed) << rec.stdout_text();
  EXPECT_EQ(filtered.size(), scans.size()) << rec.stdout_text();
  // The laser's mount, for Foxglove and ros2 bag play: once, transient local, with its schema.
  const auto tf_static = on_topic(reader, "/tf_static");
  ASSERT_EQ(tf_static.size(), 1u) << rec.stderr_text();
  const auto mount = decode<tf2_msgs::msg::TFMessagePubSubType>(tf_static[0]);
  ASSERT_EQ(mount.transforms().size(), 1u);
  EXPECT_EQ(mount.transforms()[0].header().frame_id(), "base_link");
  EXPECT_EQ(mount.transforms()[0].child_frame_id(), "laser");
  const mcap::Channel* tf_channel = channel(reader, "/tf_static");
  ASSERT_NE(tf_channel, nullptr);
  const mcap::Schema& tf_schema = reader.schemas().at(tf_channel->schema_id);
  EXPECT_EQ(tf_schema.name, "tf2_msgs/msg/TFMessage");
  const std::string tf_text(tf_schema.data.begin(), tf_schema.data.end());
  EXPECT_NE(tf_text.find("MSG: geometry_msgs/Quaternion"), std::string::npos) << tf_text;

  // The recorded rt/scan alone into a fresh filter, its output recorded again.
  kit::ChildProcess& filter2 = start({PASILLO_FILTER});
  const std::string again = path("again.mcap");
  kit::ChildProcess& rec2 = pasillo({"record", "--topics", "/scan_filtered", "-o", again});
  ASSERT_TRUE(kit::wait_until(
      [&] {
        return rec2.stderr_text().find("subscribed topic=rt/scan_filtered ") != std::string::npos;
      },
      20.0))
      << rec2.stderr_text();
  // The recorder saw the filter's writer; the filter's side of the match (a best-effort
  // writer drops what it writes before) completes in well under this.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  kit::ChildProcess& play = pasillo(
      {"play", live, "--topics", "/scan", "--wait-s", "15", "--min-readers", "2"});  // + witness
  const auto status = play.wait_exit(60.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << play.stderr_text();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(rec2.terminate(10.0), 0) << rec2.stderr_text();
  EXPECT_EQ(filter2.terminate(10.0), 0);

  mcap::McapReader replay;
  ASSERT_TRUE(replay.open(again)) << replay.error();
  const auto refiltered = on_topic(replay, "/scan_filtered");
  // Aligned by stamp: every scan the new filter gave equals the live filter's of that
  // stamp; the best-effort hops (play -> filter -> recorder) may drop one on a loaded
  // machine: at most 2, printed.
  auto stamp_of = [](const mcap::RecordedMessage& m) {
    const auto scan = decode<ScanType>(m);
    return static_cast<int64_t>(scan.header().stamp().sec()) * 1000000000 +
           scan.header().stamp().nanosec();
  };
  std::map<int64_t, std::size_t> live_index;
  for (std::size_t i = 0; i < filtered.size(); ++i) live_index[stamp_of(filtered[i])] = i;
  std::vector<std::size_t> matched;
  for (const auto& m : refiltered) {
    auto it = live_index.find(stamp_of(m));
    ASSERT_NE(it, live_index.end()) << "a replayed filtered scan with a stamp never seen live";
    matched.push_back(it->second);
  }
  for (std::size_t i = 0, k = 0; i < filtered.size(); ++i) {
    if (k < matched.size() && matched[k] == i) {
      ++k;
    } else {
      std::printf("replay: live filtered scan %zu of %zu not in the replay's output\n", i,
                  filtered.size());
    }
  }
  ASSERT_GE(refiltered.size() + 2, filtered.size());
  for (std::size_t n = 0; n < refiltered.size(); ++n) {
    const std::size_t i = matched[n];
    // Decoded: CDR padding bytes are not defined.
    const auto a = decode<ScanType>(filtered[i]);
    const auto b = decode<ScanType>(refiltered[n]);
    ASSERT_EQ(a.header().stamp().sec(), b.header().stamp().sec()) << i;
    ASSERT_EQ(a.header().stamp().nanosec(), b.header().stamp().nanosec()) << i;
    ASSERT_EQ(a.header().frame_id(), b.header().frame_id()) << i;
    ASSERT_EQ(a.ranges().size(), b.ranges().size()) << i;
    for (std::size_t j = 0; j < a.ranges().size(); ++j) {
      const float x = a.ranges()[j], y = b.ranges()[j];
      ASSERT_TRUE(x == y || (std::isnan(x) && std::isnan(y))) << "scan " << i << " reading " << j;
    }
  }
}

}  // namespace
}  // namespace pasillo
