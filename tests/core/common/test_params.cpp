// core/common/params: range checks, key paths, get/set (validate-then-commit),
// iteration and texts, over the core tables (navigator and median filter).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "core/common/params.hpp"
#include "core/filter/median_filter.hpp"
#include "core/nav/navigator.hpp"
#include "tests/core/common/param_leaves.hpp"

namespace pasillo {
namespace {

using test::Leaf;
using test::leaves;

std::string real(float v) {
  char buf[32];
  core::format_real(v, buf, sizeof buf);
  return buf;
}

TEST(Params, FormatsNumbersShortest) {
  EXPECT_EQ(real(0.01f), "0.01");
  EXPECT_EQ(real(2.5f), "2.5");
  EXPECT_EQ(real(20.0f), "20");
  EXPECT_EQ(real(-5000.0f), "-5000");
  EXPECT_EQ(real(3.14159265f), "3.14159");
  EXPECT_EQ(real(0.0f), "0");
  EXPECT_EQ(real(1.0e-7f), "1e-7");
  EXPECT_EQ(real(1.5e12f), "1.5e+12");
  EXPECT_EQ(real(NAN), "nan");
  EXPECT_EQ(real(-INFINITY), "-inf");
  char buf[24];
  core::format_integer(0xFFFFu, true, buf, sizeof buf);
  EXPECT_STREQ(buf, "0x000000000000FFFF");
  core::format_integer(150000000u, false, buf, sizeof buf);
  EXPECT_STREQ(buf, "150000000");
}

TEST(Params, EveryNavigatorKeyIsUniqueReachableAndAtItsMember) {
  const std::vector<Leaf> all = leaves(core::kNavigatorParams);
  ASSERT_EQ(all.size(), 2u + 5u + 13u + 8u + 7u + 2u);  // ..., nd, drift, yaw
  std::set<std::string> paths;
  for (const Leaf& l : all) {
    EXPECT_TRUE(paths.insert(l.path).second) << l.path;
    size_t offset = 0;
    EXPECT_EQ(core::param_find(core::kNavigatorParams, l.path.c_str(), &offset), l.entry) << l.path;
    EXPECT_EQ(offset, l.offset) << l.path;
    EXPECT_NE(l.entry->doc[0], '\0') << l.path;
  }
  size_t offset = 0;
  ASSERT_NE(core::param_find(core::kNavigatorParams, "nd.security_distance_m", &offset), nullptr);
  EXPECT_EQ(offset,
            offsetof(core::NavigatorConfig, nd) + offsetof(core::NdConfig, security_distance_m));
  EXPECT_EQ(core::param_find(core::kNavigatorParams, "nd", nullptr), nullptr);
  EXPECT_EQ(core::param_find(core::kNavigatorParams, "nd.nope", nullptr), nullptr);
  EXPECT_EQ(core::param_find(core::kNavigatorParams, "safety_radius_m.x", nullptr), nullptr);
  EXPECT_EQ(core::param_find(core::kNavigatorParams, "", nullptr), nullptr);
}

TEST(Params, DefaultsPassTheirOwnRanges) {
  const core::NavigatorConfig nav;
  const core::NdConfig nd;
  const core::PotentialFieldConfig potential;
  const core::PrincipalAxisConfig axis;
  const core::YawSetpointConfig yaw;
  const core::MedianFilterConfig median;
  EXPECT_TRUE(core::params_check(core::kNavigatorParams, &nav).is_ok());
  EXPECT_TRUE(core::params_check(core::kNdParams, &nd).is_ok());
  EXPECT_TRUE(core::params_check(core::kPotentialFieldParams, &potential).is_ok());
  EXPECT_TRUE(core::params_check(core::kPrincipalAxisParams, &axis).is_ok());
  EXPECT_TRUE(core::params_check(core::kYawSetpointParams, &yaw).is_ok());
  EXPECT_TRUE(core::params_check(core::kMedianFilterParams, &median).is_ok());
  // Each leaf's default alone, too.
  const core::NavigatorConfig d;
  for (const Leaf& l : leaves(core::kNavigatorParams)) {
    char reason[96];
    EXPECT_TRUE(core::param_entry_ok(*l.entry, reinterpret_cast<const uint8_t*>(&d) + l.offset,
                                     reason, sizeof reason))
        << l.path << ": " << reason;
  }
}

TEST(Params, TheTunedSafetyRadiusIsTheDefault) {
  // docs/SIMULATION.md measured R = 2.5 m in closed loop; the F28335 build has no file.
  EXPECT_FLOAT_EQ(core::NavigatorConfig{}.safety_radius_m, 2.5f);
}

TEST(Params, CheckNamesTheFullKeyPathAndTheRange) {
  core::NavigatorConfig c;
  c.nd.margin_m = 3.0f;
  core::ConfigCheck check = c.validate();
  EXPECT_STREQ(check.field, "nd.margin_m");
  EXPECT_STREQ(check.reason, "must be in [0, 2] m");
  check = core::params_check(core::kNavigatorParams, &c, "nav.");
  EXPECT_STREQ(check.field, "nav.nd.margin_m");
  EXPECT_STREQ(c.nd.validate().field, "nd.margin_m");
  c = core::NavigatorConfig{};
  c.safety_radius_m = 0.0f;
  EXPECT_STREQ(c.validate().reason, "must be in (0, 20] m");
  c.safety_radius_m = NAN;
  EXPECT_STREQ(c.validate().field, "safety_radius_m");
  c = core::NavigatorConfig{};
  c.method = static_cast<core::Method>(9);
  EXPECT_STREQ(c.validate().reason, "must be one of axis, potential, nd");
  c = core::NavigatorConfig{};
  c.potential.descent_steps = 65;
  EXPECT_STREQ(c.validate().reason, "must be in 0..64 steps");
  c = core::NavigatorConfig{};
  c.potential.goal_tolerance_m = 0.1f;  // a cross-field rule, prefixed with its group
  EXPECT_STREQ(c.validate().field, "potential.goal_tolerance_m");
  EXPECT_STREQ(c.validate().reason, "must be >= descent_step_m");
}

TEST(Params, GetAndSetByKeyPath) {
  core::NavigatorConfig c;
  core::ParamValue v;
  ASSERT_EQ(core::param_get(core::kNavigatorParams, &c, "nd.security_distance_m", &v),
            core::Status::kOk);
  EXPECT_EQ(v.real, static_cast<double>(0.8f));  // the float, widened
  ASSERT_EQ(core::param_get(core::kNavigatorParams, &c, "method", &v), core::Status::kOk);
  EXPECT_EQ(v.integer, static_cast<uint64_t>(core::Method::kNd));
  EXPECT_EQ(core::param_get(core::kNavigatorParams, &c, "nd", &v), core::Status::kInvalidArgument);

  EXPECT_TRUE(core::param_set(core::kNavigatorParams, &c, "nd.security_distance_m",
                              core::ParamValue{0.5f, 0u})
                  .is_ok());
  EXPECT_FLOAT_EQ(c.nd.security_distance_m, 0.5f);
  EXPECT_TRUE(
      core::param_set(core::kNavigatorParams, &c, "axis.min_points", core::ParamValue{0.0f, 20u})
          .is_ok());
  EXPECT_EQ(c.axis.min_points, 20u);
  EXPECT_TRUE(core::param_set(core::kNavigatorParams, &c, "axis.density_weighting",
                              core::ParamValue{0.0f, 0u})
                  .is_ok());
  EXPECT_FALSE(c.axis.density_weighting);
  EXPECT_TRUE(
      core::param_set(core::kNavigatorParams, &c, "method", core::ParamValue{0.0f, 1u}).is_ok());
  EXPECT_EQ(c.method, core::Method::kPotential);
}

TEST(Params, SetIsValidateThenCommitNeverHalfApplied) {
  core::NavigatorConfig c;
  const core::NavigatorConfig before = c;
  // Out of the entry's range.
  core::ConfigCheck check =
      core::param_set(core::kNavigatorParams, &c, "nd.margin_m", core::ParamValue{-1.0f, 0u});
  EXPECT_STREQ(check.field, "nd.margin_m");
  // In range, but breaks a cross-field rule (R must exceed half the required width).
  check =
      core::param_set(core::kNavigatorParams, &c, "safety_radius_m", core::ParamValue{0.3f, 0u});
  EXPECT_STREQ(check.field, "safety_radius_m");
  // Not a choice; too big for the storage; unknown key; a bool that is not 0/1.
  EXPECT_FALSE(
      core::param_set(core::kNavigatorParams, &c, "method", core::ParamValue{0.0f, 7u}).is_ok());
  EXPECT_FALSE(
      core::param_set(core::kNavigatorParams, &c, "axis.min_points", core::ParamValue{0.0f, 70000u})
          .is_ok());
  EXPECT_FALSE(
      core::param_set(core::kNavigatorParams, &c, "nd.nope", core::ParamValue{1.0f, 0u}).is_ok());
  EXPECT_FALSE(core::param_set(core::kNavigatorParams, &c, "axis.density_weighting",
                               core::ParamValue{0.0f, 2u})
                   .is_ok());
  EXPECT_EQ(std::memcmp(&c, &before, sizeof c), 0);
}

TEST(Params, RangeAndValueTexts) {
  char buf[160];
  const core::ParamEntry* e = core::param_find(core::kNavigatorParams, "safety_radius_m", nullptr);
  core::param_format_range(*e, buf, sizeof buf);
  EXPECT_STREQ(buf, "(0, 20]");
  e = core::param_find(core::kNavigatorParams, "method", nullptr);
  core::param_format_range(*e, buf, sizeof buf);
  EXPECT_STREQ(buf, "axis | potential | nd");
  core::param_format_value(*e, core::ParamValue{0.0f, 2u}, buf, sizeof buf);
  EXPECT_STREQ(buf, "nd");
  e = core::param_find(core::kNavigatorParams, "nd.security_distance_m", nullptr);
  EXPECT_STREQ(e->special, "0 = off");
  EXPECT_STREQ(e->unit, "m");
  e = core::param_find(core::kNavigatorParams, "nd.hysteresis_match_rad", nullptr);
  core::param_format_range(*e, buf, sizeof buf);
  EXPECT_STREQ(buf, "[0, 3.14159]");
}

TEST(Params, ConfigCheckCopiesAndPrefixes) {
  core::ConfigCheck c = core::ConfigCheck::fail("margin_m", "bad");
  c.prefixed("nav.").prefixed("x.");
  EXPECT_STREQ(c.field, "x.nav.margin_m");
  core::ConfigCheck ok = core::ConfigCheck::ok();
  ok.prefixed("nav.");
  EXPECT_TRUE(ok.is_ok());
  EXPECT_STREQ(ok.reason, "");
}

// A double member (the host's simulator and viewer configs): stored and checked in double
// precision against the widened float bounds; get/set carry the double unrounded.
struct DoubleConfig {
  double rate = 0.25;     // [0, 1]
  double period_s = 0.1;  // (0, 10]; 0 = off
};
const core::ParamEntry kDoubleEntries[] = {
    core::param(PASILLO_PARAM_SLOT(DoubleConfig, rate), "", core::closed(0.0f, 1.0f), "a rate"),
    core::param(PASILLO_PARAM_SLOT(DoubleConfig, period_s), "s", core::open_closed(0.0f, 10.0f),
                "a period", "0 = off", core::kParamZeroOff),
};
const core::ParamTable kDoubleParams = {"DoubleConfig", kDoubleEntries, 2u, nullptr};

TEST(Params, DoubleMembers) {
  const core::ParamEntry* e = core::param_find(kDoubleParams, "rate", nullptr);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->type, core::ParamType::kDouble);
  EXPECT_EQ(e->size, sizeof(double));
  EXPECT_STREQ(core::param_type_name(e->type), "double");
  DoubleConfig c;
  EXPECT_TRUE(core::params_check(kDoubleParams, &c).is_ok());
  c.rate = 1.0000001;  // above 1 by less than a float step at 1: still out of range
  core::ConfigCheck check = core::params_check(kDoubleParams, &c);
  EXPECT_STREQ(check.field, "rate");
  EXPECT_STREQ(check.reason, "must be in [0, 1]");
  c = DoubleConfig{};
  c.period_s = 0.0;  // the zero-off value
  EXPECT_TRUE(core::params_check(kDoubleParams, &c).is_ok());
  c.period_s = -1e-9;
  EXPECT_STREQ(core::params_check(kDoubleParams, &c).reason, "must be 0 or in (0, 10] s");
  c.period_s = INFINITY;
  EXPECT_FALSE(core::params_check(kDoubleParams, &c).is_ok());

  c = DoubleConfig{};
  const double precise = 0.1234567890123;  // not a float
  ASSERT_TRUE(core::param_set(kDoubleParams, &c, "rate", core::ParamValue{precise, 0u}).is_ok());
  EXPECT_EQ(c.rate, precise);
  core::ParamValue v;
  ASSERT_EQ(core::param_get(kDoubleParams, &c, "rate", &v), core::Status::kOk);
  EXPECT_EQ(v.real, precise);
  EXPECT_FALSE(core::param_set(kDoubleParams, &c, "rate", core::ParamValue{2.0, 0u}).is_ok());
  EXPECT_EQ(c.rate, precise);
  char buf[64];
  core::param_format_range(*core::param_find(kDoubleParams, "period_s", nullptr), buf, sizeof buf);
  EXPECT_STREQ(buf, "0 or (0, 10]");
  core::param_format_value(*e, v, buf, sizeof buf);
  EXPECT_STREQ(buf, "0.123457");
}

}  // namespace
}  // namespace pasillo
