// The viewer's parameter tables, validate() and settings file (see the header).
#include "components/viewer/viewer_params.hpp"

#include <stddef.h>

#include "components/common/config/config.hpp"
#include "components/common/config/param_reader.hpp"

namespace pasillo {
namespace viewer {

namespace {

using core::closed;
using core::counts;
using core::param;
using core::ParamEntry;
using core::unranged;

const ParamEntry kRenderEntries[] = {
    param(PASILLO_PARAM_SLOT(RenderOptions, view_px), "px", counts(120u, 4096u),
          "side of the square robot view"),
    param(PASILLO_PARAM_SLOT(RenderOptions, view_radius_m), "m", closed(0.5f, 50.0f),
          "half the side of the robot view (the scale)"),
    param(PASILLO_PARAM_SLOT(RenderOptions, panel_px), "px", counts(200u, 2000u),
          "width of the status panel"),
    param(PASILLO_PARAM_SLOT(RenderOptions, world_px), "px", counts(120u, 4096u),
          "width of the world panel (when drawn)"),
    param(PASILLO_PARAM_SLOT(RenderOptions, arrow_every_cells), "cells", counts(1u, 100u),
          "spacing of the potential's descent arrows"),
    param(PASILLO_PARAM_SLOT(RenderOptions, yaw_arrow_m), "m", core::open_closed(0.0f, 50.0f),
          "length of the yaw set-point arrow"),
    param(PASILLO_PARAM_SLOT(RenderOptions, heat_map), "", unranged(),
          "layer: heat map of the potential"),
    param(PASILLO_PARAM_SLOT(RenderOptions, contours), "", unranged(),
          "layer: iso-potential lines over the heat map"),
    param(PASILLO_PARAM_SLOT(RenderOptions, rings), "", unranged(),
          "layer: range rings every metre"),
    param(PASILLO_PARAM_SLOT(RenderOptions, gradient), "", unranged(),
          "layer: descent arrows of the potential"),
    param(PASILLO_PARAM_SLOT(RenderOptions, scan), "", unranged(), "layer: scan points"),
    param(PASILLO_PARAM_SLOT(RenderOptions, safety_radius), "", unranged(),
          "layer: safety radius circle"),
    param(PASILLO_PARAM_SLOT(RenderOptions, axis), "", unranged(), "layer: principal axis"),
    param(PASILLO_PARAM_SLOT(RenderOptions, gaps), "", unranged(),
          "layer: ND gaps and the chosen point"),
    param(PASILLO_PARAM_SLOT(RenderOptions, yaw_arrow), "", unranged(),
          "layer: yaw set-point arrow"),
    param(PASILLO_PARAM_SLOT(RenderOptions, footprint), "", unranged(),
          "layer: vehicle footprint (the navigator's nd.vehicle_diameter_m)"),
    param(PASILLO_PARAM_SLOT(RenderOptions, obstacles), "", unranged(),
          "layer: obstacles a navigator reported (the firmware's, in standalone mode)"),
};

const core::ParamChoice kWorldChoices[] = {{"auto", static_cast<uint32_t>(WorldPanel::kAuto)},
                                           {"on", static_cast<uint32_t>(WorldPanel::kOn)},
                                           {"off", static_cast<uint32_t>(WorldPanel::kOff)}};

core::ConfigCheck viewer_rules(const void* object) {
  const ViewerSettings& s = *static_cast<const ViewerSettings*>(object);
  if (s.min_fps > s.max_fps) return core::ConfigCheck::fail("min_fps", "must be <= max_fps");
  return core::ConfigCheck::ok();
}

}  // namespace

const core::ParamTable kRenderParams = {"RenderOptions", kRenderEntries,
                                        sizeof kRenderEntries / sizeof kRenderEntries[0], nullptr};

namespace {

const ParamEntry kViewerEntries[] = {
    param(PASILLO_PARAM_SLOT(ViewerSettings, window), "", unranged(),
          "open a window when $DISPLAY is set"),
    core::param_enum(PASILLO_PARAM_SLOT(ViewerSettings, world), kWorldChoices, "",
                     "when the world panel is drawn (auto: once rt/sim_state or rt/sim_world "
                     "arrives)"),
    core::param_text("snapshot",
                     "PNG written at exit, after snapshot_after frames, on 'p' and on SIGUSR1",
                     "optional; relative to this file"),
    param(PASILLO_PARAM_SLOT(ViewerSettings, snapshot_after), "frames", unranged(),
          "also write the snapshot after this many frames", "0 = only at exit"),
    core::param_text("video", "MJPG video (.avi) of every frame drawn",
                     "optional; relative to this file"),
    param(PASILLO_PARAM_SLOT(ViewerSettings, video_fps), "Hz", closed(0.5f, 120.0f),
          "playback rate of the video"),
    param(PASILLO_PARAM_SLOT(ViewerSettings, max_frames), "frames", unranged(),
          "stop after this many frames", "0 = no limit"),
    param(PASILLO_PARAM_SLOT(ViewerSettings, duration_s), "s", closed(0.0f, 1.0e7f),
          "stop after this long", "0 = no limit"),
    param(PASILLO_PARAM_SLOT(ViewerSettings, max_fps), "Hz", closed(1.0f, 240.0f),
          "frames drawn per second at most"),
    param(PASILLO_PARAM_SLOT(ViewerSettings, min_fps), "Hz", closed(0.1f, 240.0f),
          "frames drawn per second at least (status refresh), <= max_fps"),
    core::param_text("navigator_config",
                     "the navigators' YAML (radii, field evaluated when no grid is sent)",
                     "optional (defaults); relative to this file"),
    core::param_group("render", offsetof(ViewerSettings, render), kRenderParams,
                      "layout and layers of a frame"),
};

}  // namespace

const core::ParamTable kViewerParams = {"ViewerSettings", kViewerEntries,
                                        sizeof kViewerEntries / sizeof kViewerEntries[0],
                                        viewer_rules};

core::ConfigCheck ViewerSettings::validate() const {
  const core::ConfigCheck check = core::params_check(kViewerParams, this);
  if (!check.is_ok()) return check;
  return core::params_check(core::kNavigatorParams, &navigator, "navigator.");
}

void load_viewer_config(const std::string& path, ViewerSettings* settings) {
  ViewerSettings s = *settings;
  std::string navigator;
  YAML::Node navigator_node;
  const YAML::Node root = config::read_params_file(
      path, kViewerParams, &s,
      [&](const std::string& key, const std::string& text, const YAML::Node& node) {
        const std::string file = config::path_beside(path, text);
        if (key == "snapshot") {
          s.snapshot_path = file;
        } else if (key == "video") {
          s.video_path = file;
        } else {
          navigator = file;
          navigator_node = node;
        }
      });
  if (!navigator.empty()) {
    try {
      s.navigator = config::load_navigator_config(navigator);
    } catch (const config::ConfigError& e) {
      config::yaml_fail(path, navigator_node, "navigator_config", e.what());
    }
    s.navigator_config = navigator;
  }
  config::check_params(path, root, kViewerParams, &s);
  *settings = s;
}

bool parse_world(const std::string& text, WorldPanel* out) {
  for (const core::ParamChoice& c : kWorldChoices) {
    if (text == c.name) {
      *out = static_cast<WorldPanel>(c.value);
      return true;
    }
  }
  return false;
}

std::string option_help(const char* key) {
  const core::ParamEntry* e = core::param_find(kViewerParams, key, nullptr);
  if (e == nullptr) return key;  // a key missing from the table: caught by the tests
  std::string help = e->doc;
  if (e->type == core::ParamType::kText)
    return help;  // a path: the file's rule is not the option's
  if (e->unit[0] != '\0') help += std::string(" [") + e->unit + "]";
  const bool ranged =
      e->range.lo_kind != core::Bound::kNone || e->range.hi_kind != core::Bound::kNone;
  if (e->type == core::ParamType::kEnum || ranged) {
    char range[160];
    core::param_format_range(*e, range, sizeof range);
    help += std::string(": ") + range;
  }
  if (e->special[0] != '\0') help += std::string("; ") + e->special;
  return help;
}

}  // namespace viewer
}  // namespace pasillo
