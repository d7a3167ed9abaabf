// `pasillo doctor`: the listen window, then the checks and the report (see the header).
#include "components/cli/doctor/doctor_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "components/cli/doctor/diagnostics_watch.hpp"
#include "components/cli/doctor/discovery_graph.hpp"
#include "components/cli/doctor/doctor_checks.hpp"
#include "components/cli/doctor/doctor_report.hpp"
#include "components/cli/doctor/shm_leftovers.hpp"
#include "components/cli/live/live_dds.hpp"
#include "components/common/cli_checks.hpp"
#include "components/common/dds/node.hpp"
#include "components/common/dds/participant_environment.hpp"
#include "components/common/dds/shutdown_signal.hpp"

namespace pasillo {
namespace cli {

CLI::App* add_doctor_command(CLI::App& app, DoctorOptions* options) {
  CLI::App* cmd = app.add_subcommand(
      "doctor", "listen to the running system and report what is wrong (docs/DOCTOR.md)");
  cmd->add_option("--duration", options->duration_s, "listen time [s] (default 3)")
      ->check(pasillo::cli_checks::positive());
  cmd->add_option("--format", options->format, "human (default) or json")
      ->check(CLI::IsMember({"human", "json"}));
  cmd->add_option("--shm-dir", options->shm_dir,
                  "folder of Fast DDS's shared-memory files (default /dev/shm)");
  cmd->add_flag("--clean", options->clean,
                "remove the Fast DDS shared-memory files that no live process uses");
  cmd->add_option("--stale-s", options->stale_s,
                  "diagnostics silent this long at the end of the window are stale [s]")
      ->check(pasillo::cli_checks::positive());
  cmd->add_option("--clock-warn-ms", options->clock_warn_ms,
                  "host clock offset that is a warning [ms] (default 50)")
      ->check(pasillo::cli_checks::positive());
  cmd->add_option("--clock-error-ms", options->clock_error_ms,
                  "host clock offset that is an error [ms] (default 500)")
      ->check(pasillo::cli_checks::positive());
  cmd->add_option("--plain-profile", options->plain_profile,
                  "with a secure --profile: the plain profile of the second listener that sees "
                  "participants which never authenticate (default loopback)");
  return cmd;
}

int run_doctor(const DoctorOptions& options) {
  return run_guarded([&] {
    dds::ShutdownSignal shutdown;
    route_fastdds_log_to_stderr();
    doctor::Observation seen;
    doctor::DiscoveryGraph graph;
    dds::NodeOptions node_opts = node_options(options.dds, "pasillo-doctor");
    node_opts.listener = &graph;  // attached at creation: no discovery event is missed
    auto node = std::make_unique<dds::Node>(node_opts);
    const std::string own_prefix = doctor::prefix_text(node->participant()->guid().guidPrefix);
    graph.ignore(own_prefix);
    // A secure doctor also listens in the clear: participants that never authenticate with
    // it (plain ones, other CAs, revoked) are seen only there.
    doctor::DiscoveryGraph clear_graph;
    std::unique_ptr<dds::Node> clear_node;
    if (node->secure()) {
      dds::NodeOptions clear_opts = node_opts;
      clear_opts.profile = options.plain_profile;
      clear_opts.listener = &clear_graph;
      clear_node = std::make_unique<dds::Node>(clear_opts);
      const std::string clear_prefix =
          doctor::prefix_text(clear_node->participant()->guid().guidPrefix);
      graph.ignore(clear_prefix);
      clear_graph.ignore(clear_prefix);
      clear_graph.ignore(own_prefix);
    }
    doctor::DiagnosticsWatch watch(*node);
    shutdown.wait_for(std::chrono::milliseconds(static_cast<int64_t>(options.duration_s * 1000.0)));

    seen.window_s = watch.elapsed_s();
    seen.doctor_secure = node->secure();
    seen.doctor_profile = dds::resolve_profile(options.dds.profile, dds::process_environment());
    seen.participants = graph.participants();
    seen.endpoints = graph.endpoints();
    seen.unauthorized = graph.unauthorized();
    for (doctor::ParticipantRecord& p : clear_graph.participants()) {
      const bool known = std::any_of(
          seen.participants.begin(), seen.participants.end(),
          [&](const doctor::ParticipantRecord& q) { return q.guid_prefix == p.guid_prefix; });
      if (known) continue;
      p.only_in_clear = true;
      seen.participants.push_back(p);
    }
    seen.statuses = watch.statuses();
    seen.diagnostics = watch.sources();
    seen.shm_dir = options.shm_dir;
    seen.shm = doctor::scan_shm(options.shm_dir);

    doctor::Thresholds limits;
    limits.stale_s = options.stale_s;
    limits.clock_warn_s = options.clock_warn_ms / 1000.0;
    limits.clock_error_s = options.clock_error_ms / 1000.0;
    doctor::Report report;
    report.duration_s = seen.window_s;
    report.domain_id = node->domain_id();
    // The participants go first: their readers call into watch and the graphs.
    clear_node.reset();
    node.reset();
    report.profile = seen.doctor_profile;
    report.participants = seen.participants;
    report.endpoints = seen.endpoints;
    if (options.clean) {
      // Removed files are reported as such, not as leftovers.
      const std::vector<std::string> failed =
          doctor::remove_files(options.shm_dir, seen.shm.unused);
      for (const std::string& name : seen.shm.unused) {
        const bool removed = std::find(failed.begin(), failed.end(), name) == failed.end();
        report.findings.push_back({removed ? doctor::Severity::kInfo : doctor::Severity::kWarning,
                                   removed ? "shm_removed" : "shm_leftover",
                                   options.shm_dir + "/" + name,
                                   options.shm_dir + "/" + name +
                                       (removed ? ": removed (--clean)" : ": cannot remove it")});
      }
      seen.shm.unused.clear();
    }
    std::vector<doctor::Finding> found = doctor::run_checks(seen, limits);
    report.findings.insert(report.findings.end(), found.begin(), found.end());
    std::stable_sort(report.findings.begin(), report.findings.end(),
                     [](const doctor::Finding& a, const doctor::Finding& b) {
                       return static_cast<int>(a.severity) > static_cast<int>(b.severity);
                     });
    const std::string text =
        options.format == "json" ? doctor::json_text(report) : doctor::human_text(report);
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
    return doctor::exit_status(report);
  });
}

}  // namespace cli
}  // namespace pasillo
