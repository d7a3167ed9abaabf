// A navigator steering while its parameters change (test_param_live, the viewer's
// tuning test): scans of a corridor with a post ahead published on rt/scan_filtered at
// 25 Hz, every rt/yaw_cmd kept with its scan stamp, sequence number, source and writer,
// and the check that each scan of a window got exactly one command from one source
// through one writer with no sequence gap (no lost command, no ownership change).
#ifndef PASILLO_TESTS_COMPONENTS_PARAMS_STEERED_FLIGHT_HPP
#define PASILLO_TESTS_COMPONENTS_PARAMS_STEERED_FLIGHT_HPP

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/topics.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace test {

// A corridor 3 m wide with a post 1.2 m ahead: ND avoids it, so the safety distance counts.
inline sensor_msgs::msg::LaserScan corridor_scan(uint64_t stamp_ns) {
  constexpr int kBeams = 681;
  sensor_msgs::msg::LaserScan scan;
  scan.header().stamp().sec(static_cast<int32_t>(stamp_ns / 1000000000u));
  scan.header().stamp().nanosec(static_cast<uint32_t>(stamp_ns % 1000000000u));
  scan.header().frame_id("laser");
  const float min = -2.0943951f;
  const float inc = 4.1887902f / static_cast<float>(kBeams - 1);
  scan.angle_min(min);
  scan.angle_increment(inc);
  scan.angle_max(min + inc * static_cast<float>(kBeams - 1));
  scan.range_min(0.02f);
  scan.range_max(5.6f);
  std::vector<float> ranges(kBeams);
  for (int i = 0; i < kBeams; ++i) {
    const float a = min + inc * static_cast<float>(i);
    const float s = std::fabs(std::sin(a));
    ranges[static_cast<std::size_t>(i)] = s > 0.3f ? std::fmin(1.5f / s, 5.5f) : 5.5f;
    if (a > -0.05f && a < 0.12f) ranges[static_cast<std::size_t>(i)] = 1.2f;
  }
  scan.ranges(ranges);
  return scan;
}

/// One rt/yaw_cmd sample as received.
struct Command {
  uint64_t stamp_ns;  ///< the scan's stamp it answers
  uint32_t sequence;
  std::string source;
  eprosima::fastrtps::rtps::InstanceHandle_t writer;
};

inline uint64_t ns_of(const builtin_interfaces::msg::Time& t) {
  return uint64_t(uint32_t(t.sec())) * 1000000000u + t.nanosec();
}

/// The scans published and the commands received on one loopback domain.
class SteeredFlight {
 public:
  /// Makes the rt/yaw_cmd reader and the rt/scan_filtered writer on domain.
  explicit SteeredFlight(kit::LoopbackDomain& domain) {
    domain.node().make_reader<dds::YawCmdTopic>(
        [this](const pasillo::msg::YawCommand& m, const eprosima::fastdds::dds::SampleInfo& info) {
          std::lock_guard<std::mutex> lock(mutex_);
          commands_.push_back(
              Command{ns_of(m.stamp()), m.sequence_number(), m.source(), info.publication_handle});
        });
    scans_ = domain.node().make_writer<dds::ScanFilteredTopic>();
  }
  ~SteeredFlight() { stop(); }
  SteeredFlight(const SteeredFlight&) = delete;
  SteeredFlight& operator=(const SteeredFlight&) = delete;

  /// Readers of the scans (navigators matched).
  int matched() const { return scans_->matched(); }
  /// Publishes a scan every 40 ms until stop(); their stamps are kept.
  void start() {
    running_ = true;
    publisher_ = std::thread([this] {
      uint64_t stamp = uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                    std::chrono::system_clock::now().time_since_epoch())
                                    .count());
      auto next = std::chrono::steady_clock::now();
      while (running_) {
        stamp += 40000000u;
        if (scans_->write(corridor_scan(stamp))) {
          std::lock_guard<std::mutex> lock(mutex_);
          published_.push_back(stamp);
        }
        next += std::chrono::milliseconds(40);
        std::this_thread::sleep_until(next);
      }
    });
  }
  void stop() {
    running_ = false;
    if (publisher_.joinable()) publisher_.join();
  }
  /// Scans published so far.
  std::size_t published() {
    std::lock_guard<std::mutex> lock(mutex_);
    return published_.size();
  }
  /// Waits until at least n commands came, the last from source [s].
  bool wait_owner(const std::string& source, std::size_t n, double timeout_s) {
    return kit::wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(mutex_);
          return commands_.size() >= n && commands_.back().source == source;
        },
        timeout_s);
  }
  /// After stop(): every scan from the window-th one on got exactly one command, from
  /// source, through one writer, with consecutive sequence numbers; the commands judged.
  std::size_t expect_one_command_per_scan(std::size_t window, const std::string& source) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::set<uint64_t> scans(published_.begin() + static_cast<std::ptrdiff_t>(window),
                                   published_.end());
    std::vector<Command> judged;
    for (const Command& c : commands_) {
      if (!scans.empty() && c.stamp_ns >= *scans.begin()) judged.push_back(c);
    }
    EXPECT_FALSE(judged.empty());
    if (judged.empty()) return 0;
    std::set<uint64_t> commanded;
    for (const Command& c : judged) {
      EXPECT_EQ(c.source, source);
      EXPECT_EQ(c.writer, judged.front().writer) << "the rt/yaw_cmd writer changed";
      EXPECT_TRUE(commanded.insert(c.stamp_ns).second) << "two commands for one scan";
    }
    EXPECT_EQ(commanded, scans) << "a scan without its command (or a command without a scan)";
    for (std::size_t i = 1; i < judged.size(); ++i) {
      EXPECT_EQ(judged[i].sequence, judged[i - 1].sequence + 1) << "sequence gap at " << i;
    }
    return judged.size();
  }

 private:
  dds::Writer<sensor_msgs::msg::LaserScanPubSubType>* scans_ = nullptr;
  std::mutex mutex_;
  std::vector<Command> commands_;
  std::vector<uint64_t> published_;
  std::atomic<bool> running_{false};
  std::thread publisher_;
};

}  // namespace test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_PARAMS_STEERED_FLIGHT_HPP
