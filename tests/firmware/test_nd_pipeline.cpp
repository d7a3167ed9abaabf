// The firmware's ND pipeline (ND workspace only) against core::Navigator with
// Method::kNd on every scan of a recorded log, filtered as the firmware does:
// the same situation, directions and gaps, bit for bit.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "components/urg_emulator/log_scan_source.hpp"
#include "core/filter/median_filter.hpp"
#include "core/nav/navigator.hpp"
#include "core/scip/angle_model.hpp"
#include "core/scip/ranges.hpp"
#include "firmware/app/nd_pipeline.hpp"

namespace pasillo {
namespace firmware {
namespace {

TEST(NdPipeline, EqualsCoreNavigatorOnEveryScanOfTheLog) {
  std::string error;
  auto source = urg::LogScanSource::open(
      std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat", &error);
  ASSERT_TRUE(source != nullptr) << error;
  core::scip::ScanGeometry g;
  ASSERT_EQ(core::scip::scan_geometry(core::scip::kUrg04lxModel, 44, 725, 0, 2, &g),
            core::Status::kOk);
  for (const float radius : {1.0f, 2.0f}) {
    core::NavigatorConfig config;
    config.safety_radius_m = radius;
    std::unique_ptr<core::NavigatorWorkspace> ws(new core::NavigatorWorkspace());
    std::unique_ptr<core::NdWorkspace> nd_ws(new core::NdWorkspace());
    core::Navigator reference(config, *ws);
    NdPipeline pipeline(config, *nd_ws);
    std::unique_ptr<core::NavResult> want(new core::NavResult());
    std::unique_ptr<NdStepResult> got(new NdStepResult());
    int gaps = 0, blocked = 0, free_count = 0;
    for (int k = 0; k < 756; ++k) {
      std::vector<uint32_t> raw;
      ASSERT_TRUE(source->next_scan(&raw, &error)) << error;
      std::vector<float> m(raw.size()), f(raw.size());
      for (size_t i = 0; i < raw.size(); ++i) m[i] = core::scip::raw_to_metres(raw[i]);
      core::ScanView v{m.data(),      m.size(),     g.angle_min_rad, g.angle_increment_rad,
                       g.range_min_m, g.range_max_m};
      ASSERT_EQ(core::median_filter(v, core::MedianFilterConfig(), f.data(), f.size()),
                core::Status::kOk);
      v.range_m = f.data();
      ASSERT_EQ(reference.step(v, 0.1f, want.get()), core::Status::kOk);
      ASSERT_EQ(pipeline.step(v, 0.1f, got.get()), core::Status::kOk);
      ASSERT_EQ(got->situation, want->situation) << k;
      ASSERT_EQ(got->yaw_rad, want->yaw_rad) << k;
      ASSERT_EQ(got->target_yaw_rad, want->target_yaw_rad) << k;
      ASSERT_EQ(got->obstacle_in_safety_radius, want->obstacle_in_safety_radius) << k;
      ASSERT_EQ(got->axis.angle_rad, want->axis.angle_rad) << k;
      ASSERT_EQ(got->nd.gap_count, want->nd.gap_count) << k;
      ASSERT_EQ(got->nd.chosen, want->nd.chosen) << k;
      gaps += got->situation == core::Situation::kGap ? 1 : 0;
      blocked += got->situation == core::Situation::kBlocked ? 1 : 0;
      free_count += got->situation == core::Situation::kFree ? 1 : 0;
    }
    std::printf("R = %.1f m: 756 scans equal; free %d, gap %d, blocked %d\n", radius, free_count,
                gaps, blocked);
    EXPECT_GT(gaps + blocked, 0);  // ND did act on this log
  }
}

TEST(NdPipeline, RefusesAnotherMethod) {
  core::NavigatorConfig config;
  config.method = core::Method::kAxis;
  std::unique_ptr<core::NdWorkspace> ws(new core::NdWorkspace());
  NdPipeline pipeline(config, *ws);
  float r[3] = {1.0f, 1.0f, 1.0f};
  core::ScanView v{r, 3, -0.1f, 0.1f, 0.02f, 5.0f};
  NdStepResult out;
  EXPECT_EQ(pipeline.step(v, 0.1f, &out), core::Status::kInvalidArgument);
}

}  // namespace
}  // namespace firmware
}  // namespace pasillo
