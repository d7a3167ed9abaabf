// pasillo-navigator: steers from rt/scan_filtered, writes rt/yaw_cmd and
// rt/nav_telemetry until SIGINT/SIGTERM; swappable at run time on rt/nav_select.
// Exit status: 0 after a signal, 2 for a bad option, configuration or profile, 1 otherwise.
#include <memory>
#include <string>

#include "components/common/dds/component_main.hpp"
#include "components/common/dds/logging.hpp"
#include "components/navigator/navigator_node.hpp"

namespace {
constexpr const char* kName = "pasillo-navigator";
int usage_error(const std::string& message, bool hint) {
  return pasillo::dds::usage_error(kName, message, hint);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Steers from rt/scan_filtered: rt/yaw_cmd (exclusive ownership) and rt/nav_telemetry.",
      kName};
  std::string config_path;
  std::string method;
  pasillo::navigator::NavigatorIdentity identity;
  pasillo::dds::NodeOptions options;
  options.name = kName;
  app.add_option("--method", method, "axis, potential or nd (default: the config's, else nd)")
      ->check(CLI::IsMember({"axis", "potential", "nd"}));
  app.add_option("--id", identity.id, "navigator id: YawCommand.source, target of rt/nav_select");
  app.add_option("--strength", identity.standby_strength,
                 "ownership strength on rt/yaw_cmd while not selected")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--active-strength", identity.active_strength,
                 "ownership strength once selected on rt/nav_select")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--grid-every", identity.grid_every,
                 "attach the potential grid to rt/nav_telemetry every N scans (0: never)");
  double hold_ms = 0.0;
  double resend_ms = 100.0;
  double neutral_ms = 0.0;
  app.add_option("--hold-ms", hold_ms,
                 "re-send the last command every --resend-ms, exact for a scan period, then "
                 "fading it to neutral at this age (0: off; for a navigator across a lossy link)")
      ->check(CLI::Range(0.0, 2000.0));
  app.add_option("--resend-ms", resend_ms,
                 "with --hold-ms: re-send period of the last command (default 100)")
      ->check(CLI::Range(10.0, 1000.0));
  app.add_option("--neutral-ms", neutral_ms,
                 "with --hold-ms: after the fade, re-send neutral up to this age, then fall "
                 "silent (default 0: silent at --hold-ms)")
      ->check(CLI::Range(0.0, 5000.0));
  app.add_option("--config", config_path, "YAML file with the navigator parameters");
  pasillo::dds::add_dds_options(app, options);
  if (auto status = pasillo::dds::parse_options(app, argc, argv, kName)) return *status;
  if (identity.id.empty()) return usage_error("--id: must not be empty", true);
  identity.config_file = config_path;
  identity.hold.hold_s = hold_ms / 1e3;
  identity.hold.period_s = resend_ms / 1e3;
  identity.hold.neutral_s = neutral_ms / 1e3;
  if (identity.active_strength <= identity.standby_strength) {
    return usage_error("--active-strength must be greater than --strength", true);
  }

  pasillo::core::NavigatorConfig config;
  try {
    if (!config_path.empty()) {
      const pasillo::config::NavigatorSettings file =
          pasillo::config::load_navigator_settings(config_path);
      config = file.nav;
      identity.diagnostics = file.diagnostics;
    }
  } catch (const pasillo::config::ConfigError& e) {
    return usage_error(e.what(), false);
  }
  if (!method.empty()) pasillo::core::parse_method(method.c_str(), &config.method);
  const pasillo::core::ConfigCheck check = config.validate();
  if (!check.is_ok()) {
    return usage_error(std::string("config: ") + check.field + ": " + check.reason, false);
  }

  auto log = pasillo::dds::make_logger("navigator");
  return pasillo::dds::run_until_signal(kName, log, [&] {
    return std::make_unique<pasillo::navigator::NavigatorNode>(config, identity, options, log);
  });
}
