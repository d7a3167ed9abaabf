// The arm64 build on the wire (docs/ARM64.md): the cross-built pasillo-laser,
// pasillo-filter and pasillo-navigator under qemu-aarch64 (PASILLO_ARM64_EMULATOR, through
// tests/kit/foreign_program.hpp) with this machine's URG emulator on a pty and
// this test as the x86 participant, over loopback UDP. Checks both directions:
// arm64 scans, filtered scans (equal to the x86 median filter of the same raw
// scan) and yaw commands reach x86; an x86 rt/nav_select changes the arm64
// navigator's method; every arm64 process stops cleanly on SIGTERM.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "components/common/dds/topics.hpp"
#include "core/filter/median_filter.hpp"
#include "tests/kit/foreign_program.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

const std::string kLog = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";
const std::string kArm64Bin = PASILLO_ARM64_BIN_DIR;

using LaserScanType = sensor_msgs::msg::LaserScanPubSubType;
using YawType = pasillo::msg::YawCommandPubSubType;

// A scan's stamp as one key [ns].
int64_t stamp_key(const sensor_msgs::msg::LaserScan& s) {
  return int64_t{s.header().stamp().sec()} * 1000000000 + s.header().stamp().nanosec();
}

// The x86 median filter (default K = 2, as pasillo-filter without --config) of a raw scan.
std::vector<float> x86_filtered(const sensor_msgs::msg::LaserScan& raw) {
  const core::ScanView view{raw.ranges().data(),   raw.ranges().size(), raw.angle_min(),
                            raw.angle_increment(), raw.range_min(),     raw.range_max()};
  std::vector<float> out(raw.ranges().size());
  EXPECT_EQ(core::median_filter(view, core::MedianFilterConfig{}, out.data(), out.size()),
            core::Status::kOk);
  return out;
}

// Bitwise equality, NaN and inf included (the median picks one of its inputs).
bool same_ranges(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  }
  return true;
}

class Arm64Chain : public ::testing::Test {
 protected:
  void SetUp() override {
    // The kit runs the arm64 programs under qemu, its waits stretched (before its first wait).
    ::setenv("PASILLO_TEST_EMULATOR", PASILLO_ARM64_EMULATOR, 0);
    ::setenv("PASILLO_TEST_TIME_SCALE", PASILLO_ARM64_TIME_SCALE, 0);
    for (const char* name : {"pasillo-laser", "pasillo-filter", "pasillo-navigator"}) {
      ASSERT_TRUE(kit::is_aarch64_program(kArm64Bin + "/" + name))
          << kArm64Bin << "/" << name << " is not an arm64 program (scripts/cross_arm64.sh)";
    }
    link_ = ::testing::TempDir() + "arm64-chain-urg-" + std::to_string(getpid());
    emulator_ = start({PASILLO_URG_EMULATOR, "--log", kLog, "--pty-link", link_});
    ASSERT_FALSE(kit::is_aarch64_program(PASILLO_URG_EMULATOR));
    ASSERT_TRUE(kit::wait_until([&] { return ::access(link_.c_str(), F_OK) == 0; }, 10.0));
    raw_ = domain_.sample<LaserScanType>(dds::ScanTopic::name, dds::ScanTopic::qos);
    filtered_ =
        domain_.sample<LaserScanType>(dds::ScanFilteredTopic::name, dds::ScanFilteredTopic::qos);
    yaw_ = domain_.sample<YawType>(dds::YawCmdTopic::name, dds::YawCmdTopic::qos);
    select_ = domain_.writer<pasillo::msg::NavigatorSelectPubSubType>(dds::NavSelectTopic::name,
                                                                      dds::NavSelectTopic::qos);
    laser_ = start({kArm64Bin + "/pasillo-laser", "--port", link_});
    filter_ = start({kArm64Bin + "/pasillo-filter"});
    navigator_ = start({kArm64Bin + "/pasillo-navigator", "--id", "arm64", "--method", "nd"});
  }

  void TearDown() override {
    for (auto* p : {&navigator_, &filter_, &laser_}) {
      if (*p && (*p)->running()) {
        EXPECT_EQ((*p)->terminate(10.0), 0) << (*p)->stderr_text();
      }
    }
    if (emulator_ && emulator_->running()) {
      EXPECT_EQ(emulator_->terminate(), 0);
    }
  }

  std::unique_ptr<kit::ChildProcess> start(std::vector<std::string> argv) {
    return std::make_unique<kit::ChildProcess>(std::move(argv), domain_.env());
  }

  // The method of the last command from the arm64 navigator, 255 if none.
  uint8_t last_method() const {
    const auto last = yaw_->last();
    return last && last->source() == "arm64" ? last->method() : 255;
  }

  kit::ShmGuard shm_;
  kit::LoopbackDomain domain_{"arm64-chain-test"};
  std::string link_;
  std::unique_ptr<kit::ChildProcess> emulator_, laser_, filter_, navigator_;
  std::shared_ptr<kit::Sampler<LaserScanType>> raw_, filtered_;
  std::shared_ptr<kit::Sampler<YawType>> yaw_;
  dds::Writer<pasillo::msg::NavigatorSelectPubSubType>* select_ = nullptr;
};

TEST_F(Arm64Chain, ScansFilteredScansAndYawCommandsReachX86AndNavSelectReachesArm64) {
  ASSERT_TRUE(yaw_->wait_for(20, 60.0))
      << "yaw commands: " << yaw_->count() << "\nlaser: " << laser_->stderr_text()
      << "\nfilter: " << filter_->stderr_text() << "\nnavigator: " << navigator_->stderr_text();

  // Raw and filtered scans of the URG-04LX (682 readings), the filtered ones
  // equal to this machine's filter of the same raw scan.
  std::map<int64_t, sensor_msgs::msg::LaserScan> raw_by_stamp;
  for (const auto& s : raw_->samples()) raw_by_stamp[stamp_key(s)] = s;
  size_t compared = 0;
  for (const auto& f : filtered_->samples()) {
    EXPECT_EQ(f.ranges().size(), 682u);
    const auto raw = raw_by_stamp.find(stamp_key(f));
    if (raw == raw_by_stamp.end()) continue;
    EXPECT_TRUE(same_ranges(f.ranges(), x86_filtered(raw->second))) << "stamp " << stamp_key(f);
    ++compared;
  }
  EXPECT_GE(compared, 10u) << raw_->count() << " raw, " << filtered_->count() << " filtered";
  std::printf("arm64 chain: %zu raw scans, %zu filtered (%zu equal to x86's filter), %zu yaw\n",
              raw_->count(), filtered_->count(), compared, yaw_->count());

  for (const auto& c : yaw_->samples()) {
    EXPECT_EQ(c.source(), "arm64");
    EXPECT_TRUE(std::isfinite(c.yaw_rad()));
  }
  EXPECT_EQ(last_method(), 2);  // nd

  // x86 -> arm64: the method changes on rt/nav_select, no restart.
  for (uint8_t method : {uint8_t{0}, uint8_t{1}, uint8_t{2}}) {
    pasillo::msg::NavigatorSelect s;
    s.target("arm64");
    s.method(method);
    s.active(true);
    s.strength(-1);
    ASSERT_TRUE(select_->write(s));
    EXPECT_TRUE(kit::wait_until([&] { return last_method() == method; }, 10.0))
        << "method " << int(method);
  }
  EXPECT_TRUE(navigator_->running());
  EXPECT_TRUE(laser_->running());
  EXPECT_TRUE(filter_->running());
}

}  // namespace
}  // namespace pasillo
