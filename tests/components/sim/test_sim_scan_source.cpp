// SimScanSource: the emulator's scans are the simulated URG-04LX's rays cast
// from the pose of the moment (checked against UrgSensor::true_range, the
// ideal distance), follow the pose when it moves, stay whole while another
// thread moves it, and a sensor the emulator cannot serve is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/sim/sim_scan_source.hpp"
#include "sim/urg_sensor.hpp"

namespace pasillo {
namespace simproc {
namespace {

// A 2 m wide gallery along x, closed 3 m ahead of the origin.
std::shared_ptr<sim::World> gallery() {
  auto w = std::make_shared<sim::World>();
  w->add_segment({{-5.0, -1.0}, {3.0, -1.0}});
  w->add_segment({{-5.0, 1.0}, {3.0, 1.0}});
  w->add_segment({{3.0, -1.0}, {3.0, 1.0}});
  return w;
}

sim::UrgSensorConfig quiet_sensor() {
  sim::UrgSensorConfig c;  // data-sheet noise (5 mm up to 1 m), no spurious readings
  return c;
}

// Index of the reading at step s (steps 44..725).
size_t at_step(uint32_t s) {
  return s - urg::kFirstStep;
}

TEST(SimScanSource, ScansAreTheRaysOfTheWorldFromThePose) {
  auto world = gallery();
  auto pose = std::make_shared<SharedPose>(sim::Pose{0.0, 0.0, 0.0});
  SimScanSource source(world, quiet_sensor(), 7, pose);
  sim::UrgSensor reference(quiet_sensor(), 99);
  std::vector<uint32_t> raw;
  std::string error;
  ASSERT_TRUE(source.next_scan(&raw, &error));
  ASSERT_EQ(raw.size(), urg::kScanReadings);
  // Every reading within 5 sigma (+1 mm quantisation) of the ideal distance.
  size_t compared = 0;
  for (size_t i = 0; i < raw.size(); ++i) {
    const double truth = reference.true_range(*world, pose->get(), i);
    if (!(truth < 4.0) || truth < 0.05) continue;
    const double sigma = truth <= 1.0 ? 0.005 : 0.005 * truth;
    EXPECT_NEAR(raw[i] / 1000.0, truth, 5.0 * sigma + 0.001) << "reading " << i;
    ++compared;
  }
  EXPECT_GT(compared, 600u);
  // Straight ahead (AFRT, step 384) the end wall at 3 m; to the left (step 640, +90 deg) 1 m.
  EXPECT_NEAR(raw[at_step(384)], 3000.0, 80.0);
  EXPECT_NEAR(raw[at_step(640)], 1000.0, 30.0);
  EXPECT_NEAR(raw[at_step(128)], 1000.0, 30.0);  // -90 deg: the right wall
  EXPECT_EQ(source.scans(), 1u);
}

TEST(SimScanSource, FollowsThePoseWhenItMoves) {
  auto pose = std::make_shared<SharedPose>(sim::Pose{0.0, 0.0, 0.0});
  SimScanSource source(gallery(), quiet_sensor(), 7, pose);
  std::vector<uint32_t> raw;
  std::string error;
  pose->set(sim::Pose{1.0, 0.5, 0.0});  // 0.5 m from the left wall, 2 m from the end
  ASSERT_TRUE(source.next_scan(&raw, &error));
  EXPECT_NEAR(raw[at_step(640)], 500.0, 30.0);
  EXPECT_NEAR(raw[at_step(128)], 1500.0, 50.0);
  EXPECT_NEAR(raw[at_step(384)], 2000.0, 60.0);
  pose->set(sim::Pose{0.0, 0.0, M_PI / 2.0});  // facing the left wall
  ASSERT_TRUE(source.next_scan(&raw, &error));
  EXPECT_NEAR(raw[at_step(384)], 1000.0, 30.0);
  EXPECT_NEAR(raw[at_step(128)], 3000.0, 80.0);  // the end wall is now on the right
}

TEST(SimScanSource, ScansStayWholeWhileAnotherThreadMovesThePose) {
  auto pose = std::make_shared<SharedPose>(sim::Pose{0.0, 0.0, 0.0});
  SimScanSource source(gallery(), quiet_sensor(), 7, pose);
  std::atomic<bool> stop{false};
  std::thread mover([&] {
    for (int i = 0; !stop.load(); ++i) {
      const double y = (i % 2 == 0) ? 0.5 : -0.5;
      pose->set(sim::Pose{0.0, y, 0.0});
    }
  });
  std::vector<uint32_t> raw;
  std::string error;
  size_t seen_left = 0, seen_right = 0;
  for (int k = 0; k < 200; ++k) {
    ASSERT_TRUE(source.next_scan(&raw, &error));
    ASSERT_EQ(raw.size(), urg::kScanReadings);
    // One scan is from one pose: left + right readings span the 2 m gallery.
    const double width = (raw[at_step(640)] + raw[at_step(128)]) / 1000.0;
    EXPECT_NEAR(width, 2.0, 0.06) << "scan " << k;
    (raw[at_step(640)] < 800 ? seen_left : seen_right)++;
  }
  stop.store(true);
  mover.join();
  EXPECT_EQ(source.scans(), 200u);
  EXPECT_GT(seen_left + seen_right, 0u);
}

TEST(SimScanSource, RefusesStepsTheEmulatorCannotServe) {
  sim::UrgSensorConfig c;
  c.start_step = 0;
  c.end_step = 768;
  auto pose = std::make_shared<SharedPose>();
  EXPECT_THROW(SimScanSource(gallery(), c, 1, pose), std::invalid_argument);
}

// A live change (pasillo param set sim sensor.error_rate=1): every reading of the next
// scan is an error code 1..19; back to 0, none is.
TEST(SimScanSource, NoiseChangesFromTheNextScan) {
  auto pose = std::make_shared<SharedPose>(sim::Pose{0.0, 0.0, 0.0});
  SimScanSource source(gallery(), quiet_sensor(), 7, pose);
  std::vector<uint32_t> raw;
  std::string error;
  auto errors = [&] {
    EXPECT_TRUE(source.next_scan(&raw, &error));
    return std::count_if(raw.begin(), raw.end(), [](uint32_t v) { return v >= 1 && v <= 19; });
  };
  EXPECT_EQ(errors(), 0);
  sim::UrgSensorConfig faulty = quiet_sensor();
  faulty.error_rate = 1.0;
  source.set_noise(faulty);
  EXPECT_EQ(errors(), static_cast<long>(raw.size()));
  source.set_noise(quiet_sensor());
  EXPECT_EQ(errors(), 0);
}

}  // namespace
}  // namespace simproc
}  // namespace pasillo
