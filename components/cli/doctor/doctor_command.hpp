// `pasillo doctor`: listens to a running system for a few seconds and says what is
// wrong with it: participants and endpoints discovered (host, process, profile,
// identity), incompatible QoS, topics without readers or writers, WARN/ERROR
// diagnostics, stale components, clock offsets between hosts, shared-memory
// leftovers and security mismatches (docs/DOCTOR.md).
#ifndef PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_COMMAND_HPP
#define PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_COMMAND_HPP

#include <CLI/CLI.hpp>

#include <string>

#include "components/cli/commands.hpp"

namespace pasillo {
namespace cli {

/// Options of `pasillo doctor`.
struct DoctorOptions {
  DdsOptions dds;                    ///< where to join DDS
  double duration_s = 3.0;           ///< [s] listen time
  std::string format = "human";      ///< human | json
  std::string shm_dir = "/dev/shm";  ///< where Fast DDS keeps its shared memory
  bool clean = false;                ///< remove the shared-memory leftovers found
  double stale_s = 2.5;              ///< [s] diagnostics silent this long at the end are stale
  double clock_warn_ms = 50.0;       ///< [ms] a host clock offset that is a warning
  double clock_error_ms = 500.0;     ///< [ms] a host clock offset that is an error
  std::string plain_profile = "loopback";  ///< a secure doctor's second, plain listener
};

/// Adds `doctor` to app; returns the subcommand (its DDS options are the caller's to add).
CLI::App* add_doctor_command(CLI::App& app, DoctorOptions* options);
/// Runs doctor: 0 nothing wrong, 1 warnings, 2 errors (or bad options / DDS set-up).
int run_doctor(const DoctorOptions& options);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_COMMAND_HPP
