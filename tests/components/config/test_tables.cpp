// Every component's parameter table: key paths unique, every entry reachable at
// its member, a doc on each, and each struct's default inside its own ranges.
#include <gtest/gtest.h>

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "components/common/config/config.hpp"
#include "components/viewer/viewer_params.hpp"
#include "core/common/params.hpp"
#include "core/link/message_signing.hpp"
#include "firmware/app/firmware_config.hpp"
#include "gateway/gateway_config.hpp"
#include "sim/sim_params.hpp"
#include "tests/core/common/param_leaves.hpp"

namespace pasillo {
namespace {

using test::Leaf;
using test::leaves;

template <class T>
void expect_sound(const core::ParamTable& table) {
  SCOPED_TRACE(table.name);
  const T defaults{};
  EXPECT_TRUE(core::params_check(table, &defaults).is_ok())
      << core::params_check(table, &defaults).field;
  std::set<std::string> paths;
  const std::vector<Leaf> all = leaves(table);
  EXPECT_FALSE(all.empty());
  for (const Leaf& l : all) {
    EXPECT_TRUE(paths.insert(l.path).second) << "duplicate " << l.path;
    EXPECT_LT(l.path.size(), core::kParamPathCapacity - 1) << l.path;
    EXPECT_NE(l.entry->doc[0], '\0') << l.path;
    if (l.entry->type == core::ParamType::kText) continue;
    size_t offset = 0;
    EXPECT_EQ(core::param_find(table, l.path.c_str(), &offset), l.entry) << l.path;
    EXPECT_EQ(offset, l.offset) << l.path;
    EXPECT_LE(offset + l.entry->size, sizeof(T)) << l.path;
    if (l.entry->type == core::ParamType::kEnum) {
      EXPECT_GT(l.entry->choice_count, 0u) << l.path;
    }
    char reason[core::kConfigReasonCapacity];
    EXPECT_TRUE(core::param_entry_ok(
        *l.entry, reinterpret_cast<const uint8_t*>(&defaults) + l.offset, reason, sizeof reason))
        << l.path << ": " << reason;
    // Get and set it back: the same value, still valid.
    T copy = defaults;
    core::ParamValue v;
    ASSERT_EQ(core::param_get(table, &copy, l.path.c_str(), &v), core::Status::kOk) << l.path;
    EXPECT_TRUE(core::param_set(table, &copy, l.path.c_str(), v).is_ok()) << l.path;
  }
}

TEST(ParamTables, EveryComponentTableIsSound) {
  expect_sound<core::NavigatorConfig>(core::kNavigatorParams);
  expect_sound<config::FilterSettings>(config::kFilterFileParams);
  expect_sound<config::NavigatorSettings>(config::kNavigatorFileParams);
  expect_sound<firmware::FirmwareConfig>(firmware::kFirmwareParams);
  expect_sound<gateway::GatewayConfig>(gateway::kGatewayParams);
  expect_sound<sim::SimModelConfig>(sim::kSimModelParams);
  expect_sound<viewer::ViewerSettings>(viewer::kViewerParams);
}

TEST(ParamTables, BothEndsSigningIsOneDescription) {
  // The firmware's and the gateway's signing.* keys are core::link::kSigningParams' own
  // entries (the gateway adds its state_file), found and listed under signing.
  std::set<std::string> gateway_signing;
  for (const Leaf& l : leaves(gateway::kGatewayParams)) {
    if (l.path.rfind("signing.", 0) == 0) gateway_signing.insert(l.path);
  }
  std::set<std::string> shared;
  for (const Leaf& l : leaves(core::link::kSigningParams)) {
    const std::string path = "signing." + l.path;
    shared.insert(path);
    size_t fw_offset = 0, gw_offset = 0;
    EXPECT_EQ(core::param_find(firmware::kFirmwareParams, path.c_str(), &fw_offset), l.entry)
        << path;
    EXPECT_EQ(core::param_find(gateway::kGatewayParams, path.c_str(), &gw_offset), l.entry) << path;
    if (l.entry->type == core::ParamType::kText) continue;
    EXPECT_EQ(fw_offset, offsetof(firmware::FirmwareConfig, signing) + l.offset) << path;
    EXPECT_EQ(gw_offset, offsetof(gateway::GatewayConfig, signing) + l.offset) << path;
  }
  shared.insert("signing.state_file");
  EXPECT_EQ(gateway_signing, shared);
  // Each end keeps its own defaults (the struct's): the firmware signs as 1, the gateway as 0.
  core::ParamValue v;
  const firmware::FirmwareConfig fw;
  ASSERT_EQ(core::param_get(firmware::kFirmwareParams, &fw, "signing.link_id", &v),
            core::Status::kOk);
  EXPECT_EQ(v.integer, 1u);
}

TEST(ParamTables, LaserSettingsTableIsSound) {
  // LaserSettings holds a std::string: checked by hand instead of by copying.
  const config::LaserSettings d;
  EXPECT_TRUE(core::params_check(config::kLaserSettingsParams, &d).is_ok());
  std::set<std::string> paths;
  for (const Leaf& l : leaves(config::kLaserSettingsParams)) {
    EXPECT_TRUE(paths.insert(l.path).second) << l.path;
  }
  // The session is core::scip::kSessionParams whole, as in the firmware's laser: section.
  std::set<std::string> session;
  for (const Leaf& l : leaves(core::scip::kSessionParams)) session.insert("session." + l.path);
  session.insert("frame_id");
  // Beside it, the host's own keys: the mount published on rt/tf_static and the
  // rt/diagnostics thresholds (docs/DIAGNOSTICS.md).
  std::set<std::string> host = session;
  for (const char* key : {"mount.parent_frame_id", "mount.x_m", "mount.y_m", "mount.z_m",
                          "mount.roll_rad", "mount.pitch_rad", "mount.yaw_rad"}) {
    host.insert(key);
  }
  for (const Leaf& l : leaves(diagnostics::kLaserDiagnosticsParams)) {
    host.insert("diagnostics." + l.path);
  }
  EXPECT_EQ(paths, host);
  std::set<std::string> firmware_laser;
  for (const Leaf& l : leaves(firmware::kFirmwareParams)) {
    if (l.path.rfind("laser.", 0) == 0) firmware_laser.insert("session." + l.path.substr(6));
  }
  firmware_laser.insert("frame_id");
  EXPECT_EQ(firmware_laser, session);
}

TEST(ParamTables, FirmwareNestsTheNavigatorTableWhole) {
  // NdConfig is described once: the firmware's nav.* keys are the navigator's keys.
  std::set<std::string> nav;
  for (const Leaf& l : leaves(core::kNavigatorParams)) nav.insert("nav." + l.path);
  std::set<std::string> firmware_nav;
  for (const Leaf& l : leaves(firmware::kFirmwareParams)) {
    if (l.path.rfind("nav.", 0) == 0) firmware_nav.insert(l.path);
  }
  EXPECT_EQ(nav, firmware_nav);
  EXPECT_NE(firmware_nav.count("nav.nd.security_distance_m"), 0u);
  EXPECT_NE(firmware_nav.count("nav.axis.origin"), 0u);
  EXPECT_NE(firmware_nav.count("nav.nd.hysteresis_margin_rad"), 0u);
}

TEST(ParamTables, FirmwareChecksNameFullPaths) {
  firmware::FirmwareConfig c;
  c.nav.nd.margin_m = -1.0f;
  EXPECT_STREQ(c.validate().field, "nav.nd.margin_m");
  c = firmware::FirmwareConfig{};
  c.pwm.frequency_hz = 45.0f;
  EXPECT_STREQ(c.validate().field, "pwm.frequency_hz");
  EXPECT_STREQ(c.validate().reason, "must be in [50, 450] Hz");
  c.pwm.frequency_hz = 450.0f;
  EXPECT_TRUE(c.validate().is_ok());
  c.pwm.frequency_hz = 50.0f;
  EXPECT_TRUE(c.validate().is_ok());
  c.pwm.frequency_hz = 451.0f;
  EXPECT_FALSE(c.validate().is_ok());
  c = firmware::FirmwareConfig{};
  c.laser.power_on_baud = 0u;  // "0 = never switch"
  EXPECT_TRUE(c.validate().is_ok());
  c.laser.power_on_baud = 600u;
  EXPECT_STREQ(c.validate().reason, "must be 0 or in 19200..750000 bit/s");
  c = firmware::FirmwareConfig{};
  c.laser.start_step = 700;  // a cross-field rule of the laser section
  c.laser.end_step = 600;
  EXPECT_STREQ(c.validate().field, "laser.start_step");
  c = firmware::FirmwareConfig{};
  c.median.half_window = 16;
  EXPECT_STREQ(c.validate().field, "median.half_window");
}

TEST(ParamTables, GatewayChecksNameFileKeys) {
  gateway::GatewayConfig c;
  c.baud = 12345;
  EXPECT_STREQ(c.validate().field, "serial.baud");
  c = gateway::GatewayConfig{};
  c.deadline_ms = 20;
  EXPECT_STREQ(c.validate().field, "timing.deadline_ms");
  c = gateway::GatewayConfig{};
  c.backoff_min_ms = 500;
  c.backoff_max_ms = 100;
  EXPECT_STREQ(c.validate().field, "reconnect.backoff_max_ms");
}

}  // namespace
}  // namespace pasillo
