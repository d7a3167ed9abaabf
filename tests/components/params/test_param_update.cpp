// The whole-set check of a live parameter set (components/common/params/param_update):
// unknown keys, texts that do not parse, values out of range (with the table's reason),
// read-only keys, a combination the struct's validate() refuses, and a multi-key set
// refused as a whole when one key is wrong.
#include <gtest/gtest.h>

#include "components/common/config/config.hpp"
#include "components/common/params/param_text.hpp"
#include "components/common/params/param_update.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace params {
namespace {

const std::vector<ReadOnlyRule> kReadOnly = {{"method", "set by rt/nav_select"},
                                             {"potential.", ""}};

UpdateResult set(const std::vector<Assignment>& assignments, core::NavigatorConfig* copy) {
  const core::NavigatorConfig running;
  *copy = running;
  return apply_assignments(
      core::kNavigatorParams, &running, copy, assignments, kReadOnly,
      [](const void* c) { return static_cast<const core::NavigatorConfig*>(c)->validate(); });
}

TEST(ParamUpdate, AcceptsInRangeValuesAndListsTheChanges) {
  core::NavigatorConfig copy;
  const UpdateResult r =
      set({{"nd.security_distance_m", "0.5"}, {"nd.margin_m", "0.2"}, {"axis.origin", "centroid"}},
          &copy);
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_FLOAT_EQ(copy.nd.security_distance_m, 0.5f);
  EXPECT_FLOAT_EQ(copy.nd.margin_m, 0.2f);
  EXPECT_EQ(copy.axis.origin, core::AxisOrigin::kCentroid);
  ASSERT_EQ(r.changes.size(), 3u);
  EXPECT_EQ(r.changes[0].key, "nd.security_distance_m");
  EXPECT_EQ(r.changes[0].old_value, "0.8");
  EXPECT_EQ(r.changes[0].new_value, "0.5");
}

TEST(ParamUpdate, UnknownKeyIsNamed) {
  core::NavigatorConfig copy;
  const UpdateResult r = set({{"nd.bogus", "1"}}, &copy);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.reason, "nd.bogus: unknown key");
  EXPECT_EQ(set({{"nd", "1"}}, &copy).reason, "nd: unknown key");  // a group is no value
}

TEST(ParamUpdate, OutOfRangeGivesTheTablesReason) {
  core::NavigatorConfig copy;
  const UpdateResult r = set({{"nd.security_distance_m", "9"}}, &copy);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.reason, "nd.security_distance_m: must be in [0, 5] m, got '9'");
  EXPECT_EQ(set({{"safety_radius_m", "abc"}}, &copy).reason,
            "safety_radius_m: expected a number, must be in (0, 20] m, got 'abc'");
  EXPECT_EQ(set({{"axis.origin", "left"}}, &copy).reason,
            "axis.origin: must be one of sensor, centroid, got 'left'");
  EXPECT_EQ(set({{"axis.min_points", "-3"}}, &copy)
                .reason.rfind("axis.min_points: expected an "
                              "integer",
                              0),
            0u);
}

TEST(ParamUpdate, ReadOnlyKeysRefuseAChangeButNotTheirOwnValue) {
  core::NavigatorConfig copy;
  EXPECT_EQ(set({{"method", "axis"}}, &copy).reason, "method: read only: set by rt/nav_select");
  EXPECT_EQ(set({{"potential.amplitude", "2"}}, &copy).reason, "potential.amplitude: read only");
  // A file that repeats the running value (pasillo param load of a dump) is fine.
  const UpdateResult same = set({{"method", "nd"}, {"nd.margin_m", "0.2"}}, &copy);
  ASSERT_TRUE(same.accepted) << same.reason;
  ASSERT_EQ(same.changes.size(), 1u);
  EXPECT_EQ(same.changes[0].key, "nd.margin_m");
}

TEST(ParamUpdate, ACombinationValidateRefusesIsRefusedAsAWhole) {
  core::NavigatorConfig copy;
  // Each in range, together wider than the safety radius allows.
  const UpdateResult r = set({{"nd.vehicle_diameter_m", "5"}, {"nd.margin_m", "2"}}, &copy);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.reason,
            "refused as a whole: safety_radius_m: must exceed half of nd.vehicle_diameter_m + "
            "nd.margin_m");
  // ... and accepted with a radius that fits.
  EXPECT_TRUE(
      set({{"nd.vehicle_diameter_m", "5"}, {"nd.margin_m", "2"}, {"safety_radius_m", "4"}}, &copy)
          .accepted);
}

TEST(ParamUpdate, OneBadKeyRefusesTheWholeSet) {
  core::NavigatorConfig copy;
  const UpdateResult r = set({{"nd.margin_m", "0.2"}, {"nd.security_distance_m", "-1"}}, &copy);
  EXPECT_FALSE(r.accepted);
  EXPECT_TRUE(r.changes.empty());
  EXPECT_NE(r.reason.find("nd.security_distance_m"), std::string::npos);
  EXPECT_EQ(set({{"nd.margin_m", "0.2"}, {"nd.margin_m", "0.3"}}, &copy).reason,
            "nd.margin_m: given twice");
  EXPECT_EQ(set({}, &copy).reason, "no key to set");
}

TEST(ParamUpdate, TextKeysAreReadOnlyAndDescribedWithoutAValue) {
  const config::LaserSettings running;
  config::LaserSettings copy = running;
  const UpdateResult r = apply_assignments(config::kLaserSettingsParams, &running, &copy,
                                           {{"frame_id", "x"}}, {}, nullptr);
  EXPECT_EQ(r.reason, "frame_id: read only: a text key");
  const config::LaserSettings defaults;
  bool seen = false;
  for (const ParamInfo& info : describe_all(config::kLaserSettingsParams, &running, &defaults)) {
    if (info.key != "frame_id") continue;
    seen = true;
    EXPECT_TRUE(info.read_only);
    EXPECT_EQ(info.type, "text");
  }
  EXPECT_TRUE(seen);
}

TEST(ParamText, DescribesEveryLeafWithRangeDefaultAndValue) {
  core::NavigatorConfig running;
  running.nd.security_distance_m = 0.5f;
  const core::NavigatorConfig defaults;
  const std::vector<ParamInfo> all = describe_all(core::kNavigatorParams, &running, &defaults);
  bool seen = false;
  for (const ParamInfo& info : all) {
    if (info.key != "nd.security_distance_m") continue;
    seen = true;
    EXPECT_EQ(info.type, "float");
    EXPECT_EQ(info.unit, "m");
    EXPECT_EQ(info.range, "[0, 5]; 0 = off");
    EXPECT_EQ(info.default_value, "0.8");
    EXPECT_EQ(info.value, "0.5");
    EXPECT_FALSE(info.doc.empty());
  }
  EXPECT_TRUE(seen);
  EXPECT_EQ(all.front().key, "method");
  EXPECT_EQ(all.front().value, "nd");
}

}  // namespace
}  // namespace params
}  // namespace pasillo
