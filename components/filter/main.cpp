// pasillo-filter: median-filters rt/scan into rt/scan_filtered until SIGINT/SIGTERM.
// Exit status: 0 after a signal, 2 for a bad option, configuration or profile, 1 otherwise.
#include <memory>
#include <string>

#include "components/common/dds/component_main.hpp"
#include "components/common/dds/logging.hpp"
#include "components/filter/filter_node.hpp"

namespace {
constexpr const char* kName = "pasillo-filter";
}  // namespace

int main(int argc, char** argv) {
  namespace dds = pasillo::dds;
  CLI::App app{"Median-filters rt/scan (sensor_msgs/LaserScan) into rt/scan_filtered.", kName};
  std::string config_path;
  dds::NodeOptions options;
  options.name = kName;
  app.add_option("--config", config_path, "YAML file with median.half_window (default K = 2)");
  dds::add_dds_options(app, options);
  if (auto status = dds::parse_options(app, argc, argv, kName)) return *status;

  pasillo::config::FilterSettings config;
  try {
    if (!config_path.empty()) config = pasillo::config::load_filter_settings(config_path);
  } catch (const pasillo::config::ConfigError& e) {
    return dds::usage_error(kName, e.what(), false);
  }
  auto log = dds::make_logger("filter");
  return dds::run_until_signal(kName, log, [&] {
    return std::make_unique<pasillo::filter::FilterNode>(config.median, options, log, config_path,
                                                         config.diagnostics);
  });
}
