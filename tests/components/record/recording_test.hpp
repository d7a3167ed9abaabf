// What the record and play process tests share: a loopback domain with this
// test's writers, `pasillo record` / `pasillo play` as child processes, scans
// with known ranges and their CDR bytes, and the recorded files read back.
#ifndef PASILLO_TESTS_COMPONENTS_RECORD_RECORDING_TEST_HPP
#define PASILLO_TESTS_COMPONENTS_RECORD_RECORDING_TEST_HPP

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "components/common/mcap/reader.hpp"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace recording_test {

/// Readings per scan (URG-04LX: 1081 over 270 degrees at 0.25 degree).
constexpr int kReadings = 1081;

/// Scan `i`: frame "las" (no CDR padding), ranges that differ per scan and reading.
inline sensor_msgs::msg::LaserScan make_scan(uint32_t i) {
  sensor_msgs::msg::LaserScan scan;
  scan.header().frame_id("las");
  scan.header().stamp().sec(static_cast<int32_t>(1000 + i / 40));
  scan.header().stamp().nanosec((i % 40) * 25000000u);
  scan.angle_min(-2.356f);
  scan.angle_max(2.356f);
  scan.angle_increment(0.00436f);
  scan.scan_time(0.025f);
  scan.range_min(0.02f);
  scan.range_max(30.0f);
  std::vector<float> ranges(kReadings);
  for (int j = 0; j < kReadings; ++j) {
    ranges[static_cast<std::size_t>(j)] =
        0.5f + static_cast<float>((i * 7u + static_cast<uint32_t>(j)) % 400u) * 0.01f;
  }
  scan.ranges(ranges);
  return scan;
}

/// The CDR bytes a writer sends for `message` (encapsulation header first).
template <class PubSubType>
std::vector<uint8_t> cdr_bytes(const typename PubSubType::type& message) {
  PubSubType type;
  auto* data = const_cast<typename PubSubType::type*>(&message);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  EXPECT_TRUE(type.serialize(data, &payload));
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

/// A test folder of its own (removed at the end), a loopback domain and its children.
class RecordingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "recording-" + std::to_string(getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    ASSERT_EQ(std::system(("rm -rf '" + dir_ + "' && mkdir -p '" + dir_ + "'").c_str()), 0);
    domain_ = std::make_unique<kit::LoopbackDomain>("recording-test");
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

  /// `pasillo ARGS...` on this test's domain.
  kit::ChildProcess& pasillo(std::vector<std::string> args) {
    args.insert(args.begin(), PASILLO_CLI);
    children_.push_back(std::make_unique<kit::ChildProcess>(args, domain_->env()));
    return *children_.back();
  }

  /// Writes `count` scans (first index `first`) at `rate_hz`; their bytes.
  std::vector<std::vector<uint8_t>> publish_scans(
      dds::Writer<sensor_msgs::msg::LaserScanPubSubType>* writer, uint32_t first, uint32_t count,
      double rate_hz) {
    std::vector<std::vector<uint8_t>> sent;
    const auto period = std::chrono::duration<double>(1.0 / rate_hz);
    const auto start = std::chrono::steady_clock::now();
    for (uint32_t i = 0; i < count; ++i) {
      std::this_thread::sleep_until(
          start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period * i));
      const sensor_msgs::msg::LaserScan scan = make_scan(first + i);
      EXPECT_TRUE(writer->write(scan));
      sent.push_back(cdr_bytes<sensor_msgs::msg::LaserScanPubSubType>(scan));
    }
    return sent;
  }

  // Also for free functions of the tests.
 public:
  /// The messages of `reader` on `topic`, in log-time order.
  static std::vector<mcap::RecordedMessage> on_topic(mcap::McapReader& reader,
                                                     const std::string& topic, bool scan = false) {
    std::vector<mcap::RecordedMessage> out;
    uint16_t id = 0;
    for (const auto& [cid, channel] : reader.channels()) {
      if (channel.topic == topic) id = cid;
    }
    for (mcap::RecordedMessage& m : scan ? reader.scanned_messages(mcap::MessageOrder::kLogTime)
                                         : reader.messages(mcap::MessageOrder::kLogTime)) {
      if (m.channel_id == id && id != 0) out.push_back(std::move(m));
    }
    return out;
  }

  /// The samples `pasillo record` reported lost on `topic` (ROS form) in its summary.
  static uint64_t reported_lost(const std::string& summary, const std::string& topic) {
    std::istringstream in(summary);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream words(line);
      std::string name, type;
      uint64_t received = 0, written = 0, lost = 0;
      if (words >> name >> type >> received >> written >> lost && name == topic) return lost;
    }
    return 0;
  }

  /// The channel of `topic`, or nullptr.
  static const mcap::Channel* channel(mcap::McapReader& reader, const std::string& topic) {
    for (const auto& [id, c] : reader.channels()) {
      if (c.topic == topic) return &c;
    }
    return nullptr;
  }

 protected:
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  kit::ShmGuard shm_;
  std::string dir_;
  std::unique_ptr<kit::LoopbackDomain> domain_;
  std::vector<std::unique_ptr<kit::ChildProcess>> children_;
};

}  // namespace recording_test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_RECORD_RECORDING_TEST_HPP
