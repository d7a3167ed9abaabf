// Playing a recording in-process: the playback keys and clock (pause, seek and
// rate, clamped), and BagPlayer over an MCAP built from exp1.dat: a position
// reached by seeking back shows what playing up to it from the start shows, a
// step applies exactly one message, every message goes through LatestSamples.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "components/viewer/bag_control.hpp"
#include "components/viewer/bag_player.hpp"
#include "tests/components/viewer/bag_flight.hpp"

namespace pasillo {
namespace viewer {
namespace {

constexpr int64_t kSecond = 1000000000;

// Equal readings, a NaN (no return) equal to a NaN.
bool same_ranges(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  }
  return true;
}

TEST(BagKeys, EveryPlaybackKeyHasItsAction) {
  EXPECT_EQ(bag_key(' '), BagKey::kPause);
  EXPECT_EQ(bag_key('.'), BagKey::kStep);
  EXPECT_EQ(bag_key('['), BagKey::kSeekBack);
  EXPECT_EQ(bag_key(','), BagKey::kSeekBack);
  EXPECT_EQ(bag_key(']'), BagKey::kSeekForward);
  EXPECT_EQ(bag_key('-'), BagKey::kSlower);
  EXPECT_EQ(bag_key('+'), BagKey::kFaster);
  EXPECT_EQ(bag_key('='), BagKey::kFaster);
  EXPECT_EQ(bag_key(-1), BagKey::kNone);
  EXPECT_EQ(bag_key('p'), BagKey::kNone) << "left to the viewer's keys";
  EXPECT_EQ(bag_key(0x100000 | ' '), BagKey::kPause) << "modifier bits ignored";
  EXPECT_EQ(bag_key_help().size(), 6u);
}

TEST(PlaybackClock, AdvancesByTheRateSeeksAndClamps) {
  PlaybackClock clock(10 * kSecond, 2 * kSecond, 1.0);
  clock.advance(kSecond / 2);
  EXPECT_EQ(clock.position_ns(), 2 * kSecond + kSecond / 2);
  clock.apply(BagKey::kFaster);
  EXPECT_DOUBLE_EQ(clock.rate(), 2.0);
  clock.advance(kSecond);
  EXPECT_EQ(clock.position_ns(), 4 * kSecond + kSecond / 2);
  clock.apply(BagKey::kPause);
  clock.advance(kSecond);
  EXPECT_EQ(clock.position_ns(), 4 * kSecond + kSecond / 2) << "paused";
  clock.apply(BagKey::kSeekForward);
  EXPECT_EQ(clock.position_ns(), 9 * kSecond + kSecond / 2);
  clock.apply(BagKey::kSeekForward);
  EXPECT_EQ(clock.position_ns(), 10 * kSecond) << "clamped to the end";
  EXPECT_TRUE(clock.at_end());
  clock.apply(BagKey::kSeekBack);
  clock.apply(BagKey::kSeekBack);
  clock.apply(BagKey::kSeekBack);
  EXPECT_EQ(clock.position_ns(), 0) << "clamped to the start";
  clock.apply(BagKey::kPause);
  EXPECT_FALSE(clock.paused());
  clock.apply(BagKey::kStep);
  EXPECT_TRUE(clock.paused()) << "a step pauses";
  for (int i = 0; i < 20; ++i) clock.apply(BagKey::kSlower);
  EXPECT_DOUBLE_EQ(clock.rate(), kMinBagRate);
  for (int i = 0; i < 20; ++i) clock.apply(BagKey::kFaster);
  EXPECT_DOUBLE_EQ(clock.rate(), kMaxBagRate);
  EXPECT_DOUBLE_EQ(PlaybackClock(kSecond, 5 * kSecond, 1000.0).rate(), kMaxBagRate);
  EXPECT_EQ(PlaybackClock(kSecond, 5 * kSecond, 1.0).position_ns(), kSecond);
}

class BagPlayerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = ::testing::TempDir() + "bag-player-" + std::to_string(getpid()) + ".mcap";
    steps_ = bag_test::real_flight(60);
    ASSERT_EQ(steps_.size(), 60u);
    ASSERT_TRUE(bag_test::write_bag(path_, steps_));
    std::string error;
    ASSERT_TRUE(player_.open(path_, &error)) << error;
  }
  void TearDown() override { std::filesystem::remove(path_); }

  std::string path_;
  std::vector<bag_test::FlightStep> steps_;
  BagPlayer player_;
};

TEST_F(BagPlayerTest, SeekingBackShowsWhatPlayingFromTheStartShows) {
  EXPECT_EQ(player_.size(), 180u);
  EXPECT_EQ(player_.duration_ns(), bag_test::bag_duration_ns(steps_, bag_test::BagLayout()));
  EXPECT_EQ(player_.topic_summary(), "/nav_telemetry=60 /scan_filtered=60 /yaw_cmd=60");
  LatestSamples seeked;
  EXPECT_EQ(player_.play_to(player_.duration_ns(), &seeked), 180u);
  EXPECT_EQ(seeked.counters().scans, 60u);
  const int64_t at = steps_[20].t_ns + bag_test::kYawAfterNs;  // step 20 complete
  player_.play_to(at, &seeked);
  EXPECT_EQ(player_.applied(), 63u);
  BagPlayer fresh_player;
  std::string error;
  ASSERT_TRUE(fresh_player.open(path_, &error));
  LatestSamples fresh;
  fresh_player.play_to(at, &fresh);
  ViewModel a, b;
  seeked.fill(&a, SampleTime(at));
  fresh.fill(&b, SampleTime(at));
  EXPECT_EQ(seeked.counters().scans, 21u);
  EXPECT_EQ(fresh.counters().scans, 21u);
  ASSERT_TRUE(a.scan && b.scan && a.telemetry && a.yaw);
  EXPECT_TRUE(same_ranges(a.scan->ranges(), b.scan->ranges()));
  EXPECT_TRUE(same_ranges(a.scan->ranges(), steps_[20].scan.ranges()));
  EXPECT_FALSE(same_ranges(a.scan->ranges(), steps_[40].scan.ranges())) << "a later scan differs";
  EXPECT_EQ(a.telemetry->sequence_number(), 20u);
  EXPECT_EQ(a.yaw->yaw_rad(), steps_[20].yaw.yaw_rad());
  // Ages on the recording's clock: the scan is 4 ms old when its command is applied.
  EXPECT_NEAR(a.ages.scan_s, 0.004, 1e-9);
  EXPECT_EQ(a.ages.firmware_s, -1.0) << "never recorded";
}

TEST_F(BagPlayerTest, AStepAppliesOneMessage) {
  LatestSamples samples;
  const auto first = player_.step(&samples);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(*first, 0);
  EXPECT_EQ(samples.counters().scans, 1u);
  EXPECT_EQ(samples.counters().telemetry, 0u);
  const auto second = player_.step(&samples);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(*second, bag_test::kTelemetryAfterNs);
  EXPECT_EQ(samples.counters().telemetry, 1u);
  player_.play_to(player_.duration_ns(), &samples);
  EXPECT_FALSE(player_.step(&samples).has_value()) << "at the end";
  EXPECT_EQ(player_.undecodable(), 0u);
}

}  // namespace
}  // namespace viewer
}  // namespace pasillo
