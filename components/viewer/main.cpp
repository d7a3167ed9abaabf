// pasillo-viewer: the ground station. Shows the filtered scan and what the
// navigators compute (potential heat map and gradient, principal axis, ND gaps,
// yaw set-point), the laser, firmware and link state and, in simulation, the
// world with the trajectory; keys send rt/nav_select and rt/laser_cmd.
// Exit status: 0 after a signal or a stop condition, 2 for a bad option, configuration or
// profile, 1 otherwise.
#include <filesystem>
#include <string>

#include "components/common/dds/component_main.hpp"
#include "components/common/dds/logging.hpp"
#include "components/viewer/keys.hpp"
#include "components/viewer/viewer_app.hpp"

namespace {
constexpr const char* kName = "pasillo-viewer";

int usage_error(const std::string& message, bool hint) {
  return pasillo::dds::usage_error(kName, message, hint);
}

// "" when the folder that will hold path exists, else the error line.
std::string check_output_path(const char* option, const std::string& path) {
  if (path.empty()) return "";
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    return std::string(option) + " " + path + ": folder " + parent.string() + " does not exist";
  }
  return "";
}
}  // namespace

int main(int argc, char** argv) {
  std::string keys = "Keys (window):";
  for (const std::string& line : pasillo::viewer::key_help()) keys += "\n  " + line;
  CLI::App app{"Ground-station viewer of the pasillo topics; a window when $DISPLAY is set.",
               kName};
  app.footer(keys);
  pasillo::viewer::ViewerSettings settings;
  pasillo::dds::NodeOptions options;
  options.name = kName;
  std::string navigator_config;
  std::string world = "auto";
  bool headless = false;
  app.add_flag("--headless", headless, "no window even when $DISPLAY is set");
  app.add_option("--snapshot", settings.snapshot_path,
                 "PNG written at exit, after --snapshot-after frames, on 'p' and on SIGUSR1");
  app.add_option("--snapshot-after", settings.snapshot_after,
                 "write the snapshot after N frames too (0: only at exit)");
  app.add_option("--video", settings.video_path, "MJPG video (.avi) of every frame drawn");
  app.add_option("--video-fps", settings.video_fps, "playback rate of the video [Hz]")
      ->check(CLI::Range(0.5, 120.0));
  app.add_option("--frames", settings.max_frames, "stop after N frames (0: no limit)");
  app.add_option("--duration-s", settings.duration_s, "stop after T seconds (0: no limit)")
      ->check(CLI::Range(0.0, 1e7));
  app.add_option("--max-fps", settings.max_fps, "frames drawn per second at most [Hz]")
      ->check(CLI::Range(1.0, 240.0));
  app.add_option("--world", world, "world panel: auto (once simulation data arrives), on, off")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  app.add_option("--navigator-config", navigator_config,
                 "the navigators' YAML (radii, field evaluated when no grid is sent)");
  app.add_option("--view-radius-m", settings.render.view_radius_m,
                 "half the side of the robot view [m]")
      ->check(CLI::Range(0.5, 50.0));
  pasillo::dds::add_dds_options(app, options);
  if (auto status = pasillo::dds::parse_options(app, argc, argv, kName)) return *status;
  settings.window = !headless;
  settings.world = world == "on"    ? pasillo::viewer::WorldPanel::kOn
                   : world == "off" ? pasillo::viewer::WorldPanel::kOff
                                    : pasillo::viewer::WorldPanel::kAuto;
  for (const std::string& e : {check_output_path("--snapshot", settings.snapshot_path),
                               check_output_path("--video", settings.video_path)}) {
    if (!e.empty()) return usage_error(e, false);
  }
  try {
    if (!navigator_config.empty()) {
      settings.navigator = pasillo::config::load_navigator_config(navigator_config);
    }
  } catch (const pasillo::config::ConfigError& e) {
    return usage_error(e.what(), false);
  }
  const pasillo::core::ConfigCheck check = settings.navigator.validate();
  if (!check.is_ok()) {
    return usage_error(std::string("config: ") + check.field + ": " + check.reason, false);
  }
  auto log = pasillo::dds::make_logger("viewer");
  return pasillo::viewer::run_viewer(settings, options, log);
}
