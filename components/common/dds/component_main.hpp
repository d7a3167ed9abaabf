// What every DDS component's main() shares: the DDS options, option parsing
// with one-line errors, and running a node until SIGINT/SIGTERM with the exit
// status convention (0 after a signal, 2 for bad input, 1 otherwise).
#ifndef PASILLO_COMPONENTS_COMMON_DDS_COMPONENT_MAIN_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_COMPONENT_MAIN_HPP

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "components/common/config/config.hpp"
#include "components/common/dds/node.hpp"
#include "components/common/dds/shutdown_signal.hpp"

namespace pasillo {
namespace dds {

/// Prints "<name>: <message>[ (see --help)]" on stderr; returns exit status 2.
inline int usage_error(const char* name, const std::string& message, bool hint) {
  std::fprintf(stderr, "%s: %s%s\n", name, message.c_str(), hint ? " (see --help)" : "");
  return 2;
}

/// Adds --profile, --identity, --profiles-dir and --domain, filling `options`.
inline void add_dds_options(CLI::App& app, NodeOptions& options) {
  app.add_option("--profile", options.profile,
                 "participant profile in <profiles-dir>/<profile>.xml (default "
                 "$PASILLO_DDS_PROFILE or loopback)");
  app.add_option("--identity", options.identity,
                 "security identity for the secure profile (default $PASILLO_IDENTITY or the "
                 "component's name)");
  app.add_option(
      "--profiles-dir", options.profiles_dir,
      "folder of the Fast DDS XML profiles (default $PASILLO_PROFILES_DIR or deploy/profiles)");
  app.add_option("--domain", options.domain_id,
                 "DDS domain id 0..232 (default $ROS_DOMAIN_ID or 0)")
      ->check(CLI::Range(0, 232));
}

/// Parses the options: nothing when the component should run, else the exit
/// status (0 after --help, 2 with a one-line error).
inline std::optional<int> parse_options(CLI::App& app, int argc, char** argv, const char* name) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const CLI::ParseError& e) {
    return usage_error(name, e.what(), true);
  }
  return std::nullopt;
}

/// Builds the node with `make_node()` and keeps it until SIGINT/SIGTERM; a
/// DdsError (profile, entity) or ConfigError exits 2, anything else 1.
template <class MakeNode>
int run_until_signal(const char* name, const std::shared_ptr<spdlog::logger>& log,
                     MakeNode make_node) {
  try {
    ShutdownSignal shutdown;
    {
      auto node = make_node();
      shutdown.wait();
      log->info("stopping signal={}", shutdown.signal_number());
    }
    return 0;
  } catch (const DdsError& e) {
    return usage_error(name, e.what(), false);
  } catch (const config::ConfigError& e) {
    return usage_error(name, e.what(), false);
  } catch (const std::exception& e) {
    log->error("failed error=\"{}\"", e.what());
    return 1;
  }
}

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_COMPONENT_MAIN_HPP
