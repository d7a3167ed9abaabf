// pasillo-viewer: the ground station. Shows the filtered scan and what the
// navigators compute (potential heat map and gradient, principal axis, ND gaps,
// yaw set-point), the laser, firmware and link state and, in simulation, the
// world with the trajectory; keys send rt/nav_select and rt/laser_cmd.
// --bag FILE.mcap plays a recording instead (bag_app.hpp), without DDS.
// Settings: kViewerParams (viewer_params.hpp), from --config FILE and the options,
// which win; the options' help and checks come from the same table.
// Exit status: 0 after a signal or a stop condition, 2 for a bad option, configuration or
// profile, 1 otherwise.
#include <filesystem>
#include <string>
#include <vector>

#include "components/common/config/config.hpp"
#include "components/common/dds/component_main.hpp"
#include "components/common/dds/logging.hpp"
#include "components/viewer/bag_app.hpp"
#include "components/viewer/bag_control.hpp"
#include "components/viewer/keys.hpp"
#include "components/viewer/viewer_app.hpp"
#include "components/viewer/viewer_params.hpp"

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

// A command-line option that sets one number of kViewerParams.
struct NumberOption {
  const char* option;  // "--video-fps"
  const char* key;     // "video_fps"
};
const NumberOption kNumberOptions[] = {
    {"--snapshot-after", "snapshot_after"},
    {"--video-fps", "video_fps"},
    {"--frames", "max_frames"},
    {"--duration-s", "duration_s"},
    {"--max-fps", "max_fps"},
    {"--view-radius-m", "render.view_radius_m"},
};
}  // namespace

int main(int argc, char** argv) {
  namespace viewer = pasillo::viewer;
  std::string keys = "Keys (window):";
  for (const std::string& line : viewer::key_help()) keys += "\n  " + line;
  keys += "\nKeys with --bag (window):";
  for (const std::string& line : viewer::bag_key_help()) keys += "\n  " + line;
  CLI::App app{"Ground-station viewer of the pasillo topics; a window when $DISPLAY is set.",
               kName};
  app.footer(keys);
  // The options land in `given`; the file's settings are read first, then the options given.
  viewer::ViewerSettings given;
  pasillo::dds::NodeOptions options;
  options.name = kName;
  std::string config_path;
  std::string world;
  bool headless = false;
  app.add_option("--config", config_path,
                 "YAML file (deploy/config/viewer.yaml); options on the command line win");
  app.add_flag("--headless", headless, "no window even when $DISPLAY is set");
  app.add_option("--snapshot", given.snapshot_path, viewer::option_help("snapshot"));
  app.add_option("--video", given.video_path, viewer::option_help("video"));
  app.add_option("--snapshot-after", given.snapshot_after, viewer::option_help("snapshot_after"));
  app.add_option("--video-fps", given.video_fps, viewer::option_help("video_fps"));
  app.add_option("--frames", given.max_frames, viewer::option_help("max_frames"));
  app.add_option("--duration-s", given.duration_s, viewer::option_help("duration_s"));
  app.add_option("--max-fps", given.max_fps, viewer::option_help("max_fps"));
  app.add_option("--world", world, viewer::option_help("world"));
  app.add_option("--navigator-config", given.navigator_config,
                 viewer::option_help("navigator_config"));
  app.add_option("--view-radius-m", given.render.view_radius_m,
                 viewer::option_help("render.view_radius_m"));
  viewer::BagOptions bag;
  app.add_option("--bag", bag.path,
                 "play this recording (MCAP of `pasillo record`) instead of DDS; no participant");
  app.add_option("--bag-rate", bag.rate,
                 "with --bag: recorded seconds played per second (headless: per 1/video_fps "
                 "frame) [-]: [1/64, 64]");
  app.add_option("--bag-start", bag.start_s,
                 "with --bag: start this long after the recording's first message [s]");
  app.add_flag("--loop", bag.loop, "with --bag: play again from --bag-start at the end");
  pasillo::dds::add_dds_options(app, options);
  if (auto status = pasillo::dds::parse_options(app, argc, argv, kName)) return *status;

  viewer::ViewerSettings settings;
  try {
    if (!config_path.empty()) viewer::load_viewer_config(config_path, &settings);
    if (!given.navigator_config.empty()) {
      settings.navigator = pasillo::config::load_navigator_config(given.navigator_config);
      settings.navigator_config = given.navigator_config;
    }
  } catch (const pasillo::config::ConfigError& e) {
    return usage_error(e.what(), false);
  }
  if (headless) settings.window = false;
  if (app.count("--snapshot") > 0) settings.snapshot_path = given.snapshot_path;
  if (app.count("--video") > 0) settings.video_path = given.video_path;
  if (!world.empty() && !viewer::parse_world(world, &settings.world)) {
    char choices[64];
    pasillo::core::param_format_range(
        *pasillo::core::param_find(viewer::kViewerParams, "world", nullptr), choices,
        sizeof choices);
    return usage_error("--world " + world + ": must be " + choices, true);
  }
  // Each number given: copied through the table, then checked with the rest.
  std::vector<const NumberOption*> used;
  for (const NumberOption& o : kNumberOptions) {
    if (app.count(o.option) == 0) continue;
    pasillo::core::ParamValue v;
    pasillo::core::param_get(viewer::kViewerParams, &given, o.key, &v);
    pasillo::core::param_store(viewer::kViewerParams, &settings, o.key, v);
    used.push_back(&o);
  }
  const pasillo::core::ConfigCheck check = settings.validate();
  if (!check.is_ok()) {
    for (const NumberOption* o : used) {
      if (std::string(check.field) == o->key) {
        return usage_error(std::string(o->option) + " " +
                               app.get_option(o->option)->as<std::string>() + ": " + check.reason,
                           true);
      }
    }
    return usage_error(std::string(config_path.empty() ? "config" : config_path) + ": key '" +
                           check.field + "': " + check.reason,
                       false);
  }
  for (const std::string& e : {check_output_path("--snapshot", settings.snapshot_path),
                               check_output_path("--video", settings.video_path)}) {
    if (!e.empty()) return usage_error(e, false);
  }
  for (const char* o : {"--bag-rate", "--bag-start", "--loop"}) {
    if (app.count(o) > 0 && bag.path.empty())
      return usage_error(std::string(o) + " needs --bag", true);
  }
  if (!(bag.rate >= viewer::kMinBagRate && bag.rate <= viewer::kMaxBagRate)) {
    return usage_error(
        "--bag-rate " + app.get_option("--bag-rate")->as<std::string>() + ": must be in [1/64, 64]",
        true);
  }
  if (!(bag.start_s >= 0.0)) {
    return usage_error(
        "--bag-start " + app.get_option("--bag-start")->as<std::string>() + ": must be >= 0", true);
  }
  auto log = pasillo::dds::make_logger("viewer");
  if (!bag.path.empty()) return viewer::run_bag_viewer(settings, bag, log);
  return viewer::run_viewer(settings, options, log);
}
