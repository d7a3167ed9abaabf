// From what doctor saw to what is wrong: one function per kind of fault, each
// adding findings (docs/DOCTOR.md lists the kinds, severities and thresholds).
#ifndef PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_CHECKS_HPP
#define PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_CHECKS_HPP

#include <map>
#include <set>
#include <string>
#include <vector>

#include "components/cli/doctor/diagnostics_watch.hpp"
#include "components/cli/doctor/doctor_model.hpp"
#include "components/cli/doctor/shm_leftovers.hpp"

namespace pasillo {
namespace doctor {

/// Limits of the checks.
struct Thresholds {
  double stale_s = 2.5;        ///< [s] diagnostics older than this at the end are stale
  double clock_warn_s = 0.05;  ///< [s] a host's clock offset that is a warning
  double clock_error_s = 0.5;  ///< [s] a host's clock offset that is an error
  double unmatched_s = 2.0;    ///< [s] a participant seen this long with no endpoint is suspect
};

/// Everything the checks look at.
struct Observation {
  double window_s = 0.0;                                 ///< [s] listen time
  bool doctor_secure = false;                            ///< doctor itself runs DDS Security
  std::string doctor_profile;                            ///< doctor's participant profile
  std::vector<ParticipantRecord> participants;           ///< remote participants
  std::vector<EndpointRecord> endpoints;                 ///< remote endpoints
  std::set<std::string> unauthorized;                    ///< prefixes whose authentication failed
  std::vector<StatusRecord> statuses;                    ///< last status per (participant, name)
  std::map<std::string, DiagnosticsSource> diagnostics;  ///< arrays per participant prefix
  std::string shm_dir;                                   ///< the shared-memory folder scanned
  ShmScan shm;                                           ///< what it held
};

/// Components that publish rt/diagnostics (a participant of one of these names that
/// sends none is reported).
extern const std::vector<std::string> kDiagnosingComponents;

/// Incompatible QoS of writer x reader pairs of each topic (error, policy named).
void check_qos(const Observation& seen, std::vector<Finding>& out);
/// Topics with writers but no readers, and the reverse.
void check_unmatched_topics(const Observation& seen, std::vector<Finding>& out);
/// WARN, ERROR and STALE statuses of rt/diagnostics.
void check_statuses(const Observation& seen, std::vector<Finding>& out);
/// Diagnostics that stopped, components that send none, participants that dropped.
void check_stale(const Observation& seen, const Thresholds& limits, std::vector<Finding>& out);
/// Clock offsets of the hosts that sent diagnostics.
void check_clocks(const Observation& seen, const Thresholds& limits, std::vector<Finding>& out);
/// Participants that cannot be matched: security on one side only, failed authentication,
/// no endpoint ever seen.
void check_security(const Observation& seen, const Thresholds& limits, std::vector<Finding>& out);
/// Fast DDS shared-memory files no live process uses.
void check_shm(const Observation& seen, std::vector<Finding>& out);

/// Every check, findings sorted worst first.
std::vector<Finding> run_checks(const Observation& seen, const Thresholds& limits);

}  // namespace doctor
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_CHECKS_HPP
