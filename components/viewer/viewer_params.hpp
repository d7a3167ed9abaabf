// The viewer's parameter tables (core/common/params.hpp): RenderOptions (the
// render: section) and ViewerSettings (deploy/config/viewer.yaml's layout), the
// viewer's settings file read through them, and the texts the command-line
// options take from them (one description for the file, the options, `pasillo
// config describe viewer` and docs/PARAMETERS.md).
#ifndef PASILLO_COMPONENTS_VIEWER_VIEWER_PARAMS_HPP
#define PASILLO_COMPONENTS_VIEWER_VIEWER_PARAMS_HPP

#include <string>

#include "components/viewer/viewer_settings.hpp"
#include "core/common/params.hpp"

namespace pasillo {
namespace viewer {

/// The description of RenderOptions (viewer.yaml's render:).
extern const core::ParamTable kRenderParams;
/// The description of ViewerSettings, as viewer.yaml lays it out.
extern const core::ParamTable kViewerParams;

/// Reads a viewer settings file over *settings (absent keys keep their values; snapshot,
/// video and navigator_config are relative to the file's folder; navigator_config is
/// loaded into settings->navigator); throws config::ConfigError
/// "<file>[:<line>]: key '<key>': <reason>".
void load_viewer_config(const std::string& path, ViewerSettings* settings);

/// Parses a `world` choice ("auto", "on", "off"); false leaves *out unchanged.
bool parse_world(const std::string& text, WorldPanel* out);

/// The help of the option that sets key: the table's doc, unit and range
/// ("playback rate of the video [Hz]: [0.5, 120]"); a text key: its doc.
std::string option_help(const char* key);

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_VIEWER_PARAMS_HPP
