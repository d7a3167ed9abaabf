// All three methods over the real URG-04LX log exp1.dat (BreezySLAM/CoreSLAM):
// median filter then navigator, never a NaN, always within the clamp.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/filter/median_filter.hpp"
#include "core/nav/navigator.hpp"
#include "tests/support/scene.hpp"

namespace pasillo {
namespace {

// One scan per line: timestamp [us], 23 other fields, 682 ranges [mm];
// 0 = no return (+inf), 1..19 = error codes (NaN).
std::vector<std::vector<float>> load_exp1(std::vector<double>* stamps_s) {
  const std::string path =
      std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<std::vector<float>> scans;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::vector<double> tokens;
    double v;
    while (ss >> v) tokens.push_back(v);
    if (tokens.size() < 24 + 682) continue;
    stamps_s->push_back(tokens[0] * 1e-6);
    std::vector<float> r(682);
    for (size_t i = 0; i < 682; ++i) {
      const double mm = tokens[24 + i];
      r[i] = mm == 0.0   ? std::numeric_limits<float>::infinity()
             : mm < 20.0 ? std::numeric_limits<float>::quiet_NaN()
                         : static_cast<float>(mm * 1e-3);
    }
    scans.push_back(std::move(r));
  }
  return scans;
}

TEST(RealLog, Exp1AllMethodsGiveFiniteClampedYaw) {
  std::vector<double> stamps;
  const auto scans = load_exp1(&stamps);
  ASSERT_EQ(scans.size(), 756u);
  for (core::Method m : {core::Method::kAxis, core::Method::kPotential, core::Method::kNd}) {
    core::NavigatorConfig config;
    config.method = m;
    auto ws = std::make_unique<core::NavigatorWorkspace>();
    core::Navigator nav(config, *ws);
    auto out = std::make_unique<core::NavResult>();
    core::MedianFilterConfig filter;
    std::vector<float> filtered(core::kMaxScanReadings);
    std::map<std::string, int> situations;
    for (size_t k = 0; k < scans.size(); ++k) {
      const core::ScanView raw = test::urg_view(scans[k]);
      ASSERT_EQ(core::median_filter(raw, filter, filtered.data(), filtered.size()),
                core::Status::kOk);
      core::ScanView view = raw;
      view.range_m = filtered.data();
      const double dt = k == 0 ? 0.1 : stamps[k] - stamps[k - 1];
      ASSERT_EQ(nav.step(view, static_cast<float>(dt > 0 ? dt : 0.1), out.get()),
                core::Status::kOk);
      ASSERT_TRUE(std::isfinite(out->yaw_rad)) << k;
      ASSERT_LE(std::fabs(out->yaw_rad), config.yaw.max_yaw_rad + 1e-6f) << k;
      ASSERT_TRUE(std::isfinite(out->target_yaw_rad)) << k;
      ++situations[core::situation_name(out->situation)];
    }
    std::string summary;
    for (const auto& s : situations) summary += s.first + "=" + std::to_string(s.second) + " ";
    std::printf("exp1 %s: %s\n", core::method_name(m), summary.c_str());
  }
}

// ND's final heading check on every scan: an ND command keeps the footprint
// radius from the filtered readings inside R over Ds (brute force), unless a
// reading is inside the footprint already; count how often it moved the heading.
TEST(RealLog, Exp1NdCommandsKeepTheFootprintClear) {
  std::vector<double> stamps;
  const auto scans = load_exp1(&stamps);
  ASSERT_EQ(scans.size(), 756u);
  core::NavigatorConfig config;
  auto ws = std::make_unique<core::NavigatorWorkspace>();
  core::Navigator nav(config, *ws);
  auto out = std::make_unique<core::NavResult>();
  std::vector<float> filtered(core::kMaxScanReadings);
  const double rho = 0.5 * config.nd.vehicle_diameter_m;
  const double length = config.nd.security_distance_m;
  int moved = 0, gaps = 0, unclear = 0;
  for (size_t k = 0; k < scans.size(); ++k) {
    const core::ScanView raw = test::urg_view(scans[k]);
    ASSERT_EQ(
        core::median_filter(raw, core::MedianFilterConfig(), filtered.data(), filtered.size()),
        core::Status::kOk);
    core::ScanView v = raw;
    v.range_m = filtered.data();
    ASSERT_EQ(nav.step(v, 0.1f, out.get()), core::Status::kOk);
    if (out->situation != core::Situation::kGap || out->nd.nearest_m <= rho) continue;
    ++gaps;
    moved += out->clear_turn_rad != 0.0f ? 1 : 0;
    const double ux = std::cos(out->target_yaw_rad), uy = std::sin(out->target_yaw_rad);
    double nearest = 1e9;
    for (size_t i = 0; i < v.count; ++i) {
      const float r = v.range_m[i];
      if (!v.is_usable(i) || r >= config.safety_radius_m) continue;
      const double px = r * std::cos(v.angle_at(i)), py = r * std::sin(v.angle_at(i));
      const double t = std::fmin(std::fmax(px * ux + py * uy, 0.0), length);
      nearest = std::fmin(nearest, std::hypot(px - t * ux, py - t * uy));
    }
    unclear += nearest < rho - 1e-3 ? 1 : 0;
  }
  std::printf("exp1 nd: %d gap scans, heading check moved %d, %d left within the footprint\n", gaps,
              moved, unclear);
  EXPECT_GT(moved, 0);
  EXPECT_LE(unclear, gaps / 100);  // only where no heading within pi/2 of ND's is clear
}

}  // namespace
}  // namespace pasillo

namespace pasillo {
namespace {

// The small-memory potential command (sums over the readings, no workspace)
// against the built field's command (the existing implementation, sources
// stored in a PotentialWorkspace): bit for bit on every scan, both weightings.
TEST(RealLog, Exp1PotentialCommandWithoutWorkspaceEqualsBuiltField) {
  std::vector<double> stamps;
  const auto scans = load_exp1(&stamps);
  ASSERT_EQ(scans.size(), 756u);
  for (const core::DensityNormalisation norm :
       {core::DensityNormalisation::kArcLength, core::DensityNormalisation::kNone}) {
    core::PotentialFieldConfig config;
    config.normalisation = norm;
    auto ws = std::make_unique<core::PotentialWorkspace>();
    core::PotentialField field(config, *ws);
    auto want = std::make_unique<core::PotentialResult>();
    auto got = std::make_unique<core::PotentialResult>();
    std::vector<float> filtered(core::kMaxScanReadings);
    int minima = 0;
    for (size_t k = 0; k < scans.size(); ++k) {
      const core::ScanView raw = test::urg_view(scans[k]);
      ASSERT_EQ(
          core::median_filter(raw, core::MedianFilterConfig(), filtered.data(), filtered.size()),
          core::Status::kOk);
      core::ScanView v = raw;
      v.range_m = filtered.data();
      const float goal = 0.3f * std::sin(0.01f * static_cast<float>(k));
      ASSERT_EQ(field.build(v, goal), core::Status::kOk);
      ASSERT_EQ(field.command(want.get()), core::Status::kOk);
      ASSERT_EQ(core::potential_command(config, v, goal, got.get()), core::Status::kOk);
      ASSERT_EQ(got->direction_rad, want->direction_rad) << k;
      ASSERT_EQ(got->gradient_norm, want->gradient_norm) << k;
      ASSERT_EQ(got->potential, want->potential) << k;
      ASSERT_EQ(got->local_minimum, want->local_minimum) << k;
      ASSERT_EQ(got->goal_reached, want->goal_reached) << k;
      ASSERT_EQ(got->source_count, want->source_count) << k;
      ASSERT_EQ(got->path_count, want->path_count) << k;
      for (size_t i = 0; i < got->path_count; ++i) {
        ASSERT_EQ(got->path_m[i].x, want->path_m[i].x) << k;
        ASSERT_EQ(got->path_m[i].y, want->path_m[i].y) << k;
      }
      minima += got->local_minimum ? 1 : 0;
    }
    std::printf("normalisation %d: 756 potential commands equal, %d local minima\n",
                static_cast<int>(norm), minima);
  }
}

// The navigator with ND storage only (the firmware's) equals the one with the
// viewers' potential workspace, for every method, on every scan.
TEST(RealLog, Exp1NavigatorWithoutPotentialWorkspaceEqualsFull) {
  std::vector<double> stamps;
  const auto scans = load_exp1(&stamps);
  ASSERT_EQ(scans.size(), 756u);
  for (core::Method m : {core::Method::kAxis, core::Method::kPotential, core::Method::kNd}) {
    core::NavigatorConfig config;
    config.method = m;
    config.safety_radius_m = 2.5f;
    auto ws = std::make_unique<core::NavigatorWorkspace>();
    auto nd = std::make_unique<core::NdWorkspace>();
    core::Navigator full(config, *ws);
    core::Navigator small(config, *nd, nullptr);
    auto want = std::make_unique<core::NavResult>();
    auto got = std::make_unique<core::NavResult>();
    std::vector<float> filtered(core::kMaxScanReadings);
    for (size_t k = 0; k < scans.size(); ++k) {
      const core::ScanView raw = test::urg_view(scans[k]);
      ASSERT_EQ(
          core::median_filter(raw, core::MedianFilterConfig(), filtered.data(), filtered.size()),
          core::Status::kOk);
      core::ScanView v = raw;
      v.range_m = filtered.data();
      ASSERT_EQ(full.step(v, 0.1f, want.get()), core::Status::kOk);
      ASSERT_EQ(small.step(v, 0.1f, got.get()), core::Status::kOk);
      ASSERT_EQ(got->situation, want->situation) << k;
      ASSERT_EQ(got->yaw_rad, want->yaw_rad) << k;
      ASSERT_EQ(got->target_yaw_rad, want->target_yaw_rad) << k;
    }
    // Without storage the viewers' field is a clear status, never a crash.
    float cell = 0.0f;
    core::PotentialGridSpec spec;
    spec.cols = 1;
    spec.rows = 1;
    EXPECT_EQ(small.potential_field().evaluate_grid(spec, &cell, nullptr, nullptr, 1),
              core::Status::kNoWorkspace);
  }
}

}  // namespace
}  // namespace pasillo
