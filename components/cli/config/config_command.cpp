// `pasillo config describe`: walks a component's parameter table over a
// default-constructed struct (the defaults are the member initialisers).
#include "components/cli/config/config_command.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "components/cli/commands.hpp"
#include "components/common/config/config.hpp"
#include "components/viewer/viewer_params.hpp"
#include "core/common/params.hpp"
#include "core/nav/navigator.hpp"
#include "firmware/app/firmware_config.hpp"
#include "gateway/gateway_config.hpp"
#include "sim/sim_params.hpp"

namespace pasillo {
namespace cli {

namespace {

// One component: its name, file, table and a default-constructed struct.
struct Component {
  const char* name;
  const char* file;
  const char* summary;
  const core::ParamTable* table;
  const void* defaults;
};

const std::vector<Component>& components() {
  static const config::LaserSettings laser;
  static const config::FilterSettings filter;
  static const config::NavigatorSettings navigator;
  static const gateway::GatewayConfig gateway_config;
  static const firmware::FirmwareConfig firmware_config;
  static const sim::SimModelConfig sim_model;
  static const viewer::ViewerSettings viewer_settings;
  static const std::vector<Component> all = {
      {"laser", "deploy/config/laser.yaml", "pasillo-laser: the URG-04LX driver",
       &config::kLaserSettingsParams, &laser},
      {"filter", "deploy/config/filter.yaml", "pasillo-filter: median filter",
       &config::kFilterFileParams, &filter},
      {"navigator", "deploy/config/navigator.yaml",
       "pasillo-navigator (also the viewer's, the simulator's and `pasillo nav offline`'s)",
       &config::kNavigatorFileParams, &navigator},
      {"gateway", "deploy/config/gateway.yaml", "pasillo-gateway: the DDS <-> XBee link",
       &gateway::kGatewayParams, &gateway_config},
      {"firmware", "deploy/config/firmware.yaml",
       "the F28335 firmware (pasillo-firmware-host reads the file; the F28335 build flies the "
       "defaults)",
       &firmware::kFirmwareParams, &firmware_config},
      {"sim", "sim/scenarios/*.yaml",
       "the simulator's vehicle and URG-04LX models (`pasillo sim batch`, pasillo-sim): a "
       "scenario file's `vehicle:` and `sensor:` sections, each value a number or an expression "
       "of the file's parameters (docs/SIMULATION.md)",
       &sim::kSimModelParams, &sim_model},
      {"viewer", "deploy/config/viewer.yaml",
       "pasillo-viewer: the ground station (--config FILE; its options, which win, take their "
       "help and checks from this table; the navigator from navigator_config)",
       &viewer::kViewerParams, &viewer_settings},
  };
  return all;
}

struct Row {
  std::string key, type, fallback, unit, range, doc;
};

struct Collect {
  const void* defaults;
  std::vector<Row>* rows;
};

void collect(const char* path, const core::ParamEntry& e, std::size_t offset, void* context) {
  const Collect& c = *static_cast<const Collect*>(context);
  Row row;
  row.key = path;
  row.type = core::param_type_name(e.type);
  if (e.type != core::ParamType::kText) {
    core::ParamValue v;
    core::param_load(e, static_cast<const uint8_t*>(c.defaults) + offset, &v);
    char buf[64];
    core::param_format_value(e, v, buf, sizeof buf);
    row.fallback = buf;
  }
  row.unit = e.unit;
  char range[160];
  core::param_format_range(e, range, sizeof range);
  row.range = range;
  if (e.special[0] != '\0') row.range += std::string("; ") + e.special;
  row.doc = e.doc;
  c.rows->push_back(row);
}

std::vector<Row> rows_of(const Component& component) {
  std::vector<Row> rows;
  Collect c{component.defaults, &rows};
  core::params_visit(*component.table, collect, &c);
  return rows;
}

std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|')
      out += "\\|";
    else
      out += ch;
  }
  return out;
}

void print_markdown(const Component& component) {
  std::printf("## %s\n\n%s. File: `%s`; struct `%s`.\n\n", component.name, component.summary,
              component.file, component.table->name);
  std::printf("| key | type | default | unit | range | description |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const Row& r : rows_of(component)) {
    std::printf("| `%s` | %s | %s | %s | %s | %s |\n", r.key.c_str(), r.type.c_str(),
                r.fallback.empty() ? "" : ("`" + markdown_cell(r.fallback) + "`").c_str(),
                markdown_cell(r.unit).c_str(), markdown_cell(r.range).c_str(),
                markdown_cell(r.doc).c_str());
  }
  std::printf("\n");
}

void print_table(const Component& component) {
  const std::vector<Row> rows = rows_of(component);
  std::size_t wk = 3, wt = 4, wd = 7, wu = 4, wr = 5;
  for (const Row& r : rows) {
    wk = std::max(wk, r.key.size());
    wt = std::max(wt, r.type.size());
    wd = std::max(wd, r.fallback.size());
    wu = std::max(wu, r.unit.size());
    wr = std::max(wr, r.range.size());
  }
  std::printf("%s (%s, %s): %s\n", component.name, component.file, component.table->name,
              component.summary);
  auto line = [&](const std::string& k, const std::string& t, const std::string& d,
                  const std::string& u, const std::string& r, const std::string& doc) {
    std::printf("  %-*s  %-*s  %-*s  %-*s  %-*s  %s\n", static_cast<int>(wk), k.c_str(),
                static_cast<int>(wt), t.c_str(), static_cast<int>(wd), d.c_str(),
                static_cast<int>(wu), u.c_str(), static_cast<int>(wr), r.c_str(), doc.c_str());
  };
  line("key", "type", "default", "unit", "range", "description");
  for (const Row& r : rows) line(r.key, r.type, r.fallback, r.unit, r.range, r.doc);
}

}  // namespace

CLI::App* add_config_command(CLI::App& app, ConfigDescribeOptions* options) {
  CLI::App* config_cmd = app.add_subcommand("config", "configuration tools");
  config_cmd->require_subcommand(1);
  CLI::App* describe = config_cmd->add_subcommand(
      "describe", "list every parameter of a component: key, type, default, unit, range, doc");
  std::vector<std::string> names;
  for (const Component& c : components()) names.push_back(c.name);
  describe->add_option("COMPONENT", options->component, "component (default: all)")
      ->check(CLI::IsMember(names));
  describe->add_option("--format", options->format, "table (default) or markdown")
      ->check(CLI::IsMember({"table", "markdown"}));
  return describe;
}

int run_config_describe(const ConfigDescribeOptions& options) {
  bool any = false;
  for (const Component& c : components()) {
    if (!options.component.empty() && options.component != c.name) continue;
    if (options.format == "markdown") {
      print_markdown(c);
    } else {
      if (any) std::printf("\n");
      print_table(c);
    }
    any = true;
  }
  if (!any) {
    std::fprintf(stderr, "pasillo: error: config describe: unknown component '%s'\n",
                 options.component.c_str());
    return kExitBadInput;
  }
  return 0;
}

}  // namespace cli
}  // namespace pasillo
