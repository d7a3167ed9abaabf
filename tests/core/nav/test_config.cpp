// validate() of every navigation config: defaults pass, bad values name their field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/filter/median_filter.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace {

template <typename Config, typename Mutate>
std::string field_of(Mutate mutate) {
  Config c;
  mutate(c);
  const core::ConfigCheck check = c.validate();
  if (check.is_ok()) return "ok";
  EXPECT_STRNE(check.reason, "");
  return check.field;
}

TEST(Config, DefaultsAreValid) {
  EXPECT_TRUE(core::MedianFilterConfig{}.validate().is_ok());
  EXPECT_TRUE(core::PrincipalAxisConfig{}.validate().is_ok());
  EXPECT_TRUE(core::PotentialFieldConfig{}.validate().is_ok());
  EXPECT_TRUE(core::NdConfig{}.validate().is_ok());
  EXPECT_TRUE(core::YawSetpointConfig{}.validate().is_ok());
  EXPECT_TRUE(core::NavigatorConfig{}.validate().is_ok());
  EXPECT_TRUE(core::PotentialGridSpec{}.validate().is_ok());
}

TEST(Config, BadValuesNameTheirField) {
  using N = core::NavigatorConfig;
  EXPECT_EQ(field_of<core::MedianFilterConfig>([](auto& c) { c.half_window = 16; }), "half_window");
  EXPECT_EQ(field_of<N>([](auto& c) { c.safety_radius_m = 0.0f; }), "safety_radius_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.safety_radius_m = NAN; }), "safety_radius_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.safety_radius_m = 0.3f; }), "safety_radius_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.method = static_cast<core::Method>(7); }), "method");
  EXPECT_EQ(field_of<N>([](auto& c) { c.axis.min_range_m = -1.0f; }), "axis.min_range_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.axis.max_range_m = 0.01f; }), "axis.max_range_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.axis.min_points = 1; }), "axis.min_points");
  EXPECT_EQ(field_of<N>([](auto& c) { c.axis.origin = static_cast<core::AxisOrigin>(5); }),
            "axis.origin");
  EXPECT_EQ(field_of<N>([](auto& c) { c.potential.amplitude = 0.0f; }), "potential.amplitude");
  EXPECT_EQ(field_of<N>([](auto& c) { c.potential.sigma_x_m = INFINITY; }), "potential.sigma_x_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.potential.sigma_y_m = 0.0f; }), "potential.sigma_y_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.potential.cutoff_sigmas = 1.0f; }),
            "potential.cutoff_sigmas");
  EXPECT_EQ(field_of<N>([](auto& c) { c.potential.goal_distance_m = -2.0f; }),
            "potential.goal_distance_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.potential.attractive_gain = 0.0f; }),
            "potential.attractive_gain");
  EXPECT_EQ(field_of<N>([](auto& c) { c.potential.descent_steps = 65; }),
            "potential.descent_steps");
  EXPECT_EQ(field_of<N>([](auto& c) { c.potential.goal_tolerance_m = 0.1f; }),
            "potential.goal_tolerance_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.nd.vehicle_diameter_m = 0.0f; }), "nd.vehicle_diameter_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.nd.margin_m = -0.1f; }), "nd.margin_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.nd.width_cap_m = 0.0f; }), "nd.width_cap_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.nd.security_distance_m = -0.1f; }),
            "nd.security_distance_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.nd.security_distance_m = NAN; }), "nd.security_distance_m");
  EXPECT_EQ(field_of<N>([](auto& c) { c.nd.hysteresis_margin_rad = NAN; }),
            "nd.hysteresis_margin_rad");
  EXPECT_EQ(field_of<N>([](auto& c) { c.yaw.max_yaw_rad = 0.0f; }), "yaw.max_yaw_rad");
  EXPECT_EQ(field_of<N>([](auto& c) { c.yaw.max_rate_rad_s = -1.0f; }), "yaw.max_rate_rad_s");
  EXPECT_EQ(field_of<core::PotentialGridSpec>([](auto& c) { c.cols = 0; }), "grid.cols");
  EXPECT_EQ(field_of<core::PotentialGridSpec>([](auto& c) { c.cell_m = 0.0f; }), "grid.cell_m");
}

}  // namespace
}  // namespace pasillo
