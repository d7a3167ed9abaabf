// The checks of `pasillo doctor` (see doctor_checks.hpp and docs/DOCTOR.md).
#include "components/cli/doctor/doctor_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "components/cli/doctor/qos_compat.hpp"
#include "components/common/dds/topics.hpp"
#include "diagnostic_msgs/msg/DiagnosticStatus.h"

namespace pasillo {
namespace doctor {

const std::vector<std::string> kDiagnosingComponents = {
    "pasillo-laser", "pasillo-filter", "pasillo-navigator", "pasillo-gateway", "pasillo-sim"};

namespace {

std::string format(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, value);
  return buf;
}

const ParticipantRecord* find_participant(const Observation& seen, const std::string& prefix) {
  for (const ParticipantRecord& p : seen.participants) {
    if (p.guid_prefix == prefix) return &p;
  }
  return nullptr;
}

std::string owner(const Observation& seen, const std::string& prefix) {
  const ParticipantRecord* p = find_participant(seen, prefix);
  return p != nullptr ? describe(*p) : "participant " + prefix;
}

// Endpoints doctor leaves out: other doctors', and Fast DDS's own (statistics) topics.
bool ignored(const Observation& seen, const EndpointRecord& e) {
  if (!e.alive || e.topic.rfind("_fastdds_", 0) == 0) return true;
  const ParticipantRecord* p = find_participant(seen, e.participant);
  return p != nullptr && p->identity.component == "pasillo-doctor";
}

// The host a participant announced, else its GUID prefix.
std::string host_of(const Observation& seen, const std::string& prefix) {
  const ParticipantRecord* p = find_participant(seen, prefix);
  if (p != nullptr && !p->identity.host.empty()) return p->identity.host;
  return "participant " + prefix;
}

// " as identity navigator (certificate CN=...)", or what of it is known.
std::string identity_text(const ParticipantRecord& p) {
  std::string out = p.identity.identity.empty() ? "" : " as identity " + p.identity.identity;
  if (!p.certificate_subject.empty()) out += " (certificate " + p.certificate_subject + ")";
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

void check_qos(const Observation& seen, std::vector<Finding>& out) {
  for (const EndpointRecord& w : seen.endpoints) {
    if (!w.writer || ignored(seen, w)) continue;
    for (const EndpointRecord& r : seen.endpoints) {
      if (r.writer || r.topic != w.topic || ignored(seen, r)) continue;
      const std::vector<QosMismatch> failing = incompatible_policies(w, r);
      if (failing.empty()) continue;
      std::string policies;
      std::string details;
      for (const QosMismatch& m : failing) {
        policies += (policies.empty() ? "" : ", ") + m.policy;
        details += (details.empty() ? "" : "; ") + m.policy + ": " + m.detail;
      }
      out.push_back({Severity::kError, "qos_incompatible", w.topic,
                     w.topic + ": the writer of " + owner(seen, w.participant) +
                         " and the reader of " + owner(seen, r.participant) + " cannot match on " +
                         policies + " (" + details + ")"});
    }
  }
}

void check_unmatched_topics(const Observation& seen, std::vector<Finding>& out) {
  std::map<std::string, std::pair<std::set<std::string>, std::set<std::string>>> topics;
  for (const EndpointRecord& e : seen.endpoints) {
    if (ignored(seen, e)) continue;
    auto& sides = topics[e.topic];
    (e.writer ? sides.first : sides.second).insert(e.participant);
  }
  for (const auto& entry : topics) {
    const std::string& topic = entry.first;
    const auto& writers = entry.second.first;
    const auto& readers = entry.second.second;
    if (!writers.empty() && !readers.empty()) continue;
    // Observers' topics may go unread, and command topics unwritten until an operator acts.
    const dds::TopicInfo* info = dds::find_topic(topic);
    const std::string qos = info != nullptr ? info->qos : "";
    const bool optional_readers = qos == "telemetry" || qos == "state" || qos == "diagnostics";
    const bool optional_writers = qos == "command" || qos == "select";
    std::string who;
    for (const std::string& prefix : writers.empty() ? readers : writers) {
      who += (who.empty() ? "" : ", ") + owner(seen, prefix);
    }
    if (readers.empty()) {
      out.push_back({optional_readers ? Severity::kInfo : Severity::kWarning, "no_readers", topic,
                     topic + " has writers but no readers (written by " + who + ")"});
    } else {
      out.push_back({optional_writers ? Severity::kInfo : Severity::kWarning, "no_writers", topic,
                     topic + " has readers but no writers (read by " + who + ")"});
    }
  }
}

void check_statuses(const Observation& seen, std::vector<Finding>& out) {
  namespace levels = diagnostic_msgs::msg::DiagnosticStatus_Constants;
  for (const StatusRecord& s : seen.statuses) {
    Severity severity;
    std::string kind;
    if (s.level == levels::WARN) {
      severity = Severity::kWarning;
      kind = "diagnostics_warn";
    } else if (s.level == levels::ERROR) {
      severity = Severity::kError;
      kind = "diagnostics_error";
    } else if (s.level == levels::STALE) {
      severity = Severity::kWarning;
      kind = "diagnostics_stale";
    } else {
      continue;
    }
    std::string values;
    for (const auto& kv : s.values)
      values += (values.empty() ? "" : " ") + kv.first + "=" + kv.second;
    out.push_back({severity, kind, s.name,
                   s.name + ": " + s.message + (values.empty() ? "" : " [" + values + "]") +
                       " (from " + owner(seen, s.participant) + ")"});
  }
}

void check_stale(const Observation& seen, const Thresholds& limits, std::vector<Finding>& out) {
  for (const auto& entry : seen.diagnostics) {
    const double silent_s = seen.window_s - entry.second.last_s;
    if (silent_s <= limits.stale_s) continue;
    const std::string who = owner(seen, entry.first);
    const ParticipantRecord* p = find_participant(seen, entry.first);
    out.push_back({Severity::kError, "stale", p != nullptr ? p->name : entry.first,
                   who + ": its rt/diagnostics stopped " + format("%.1f", silent_s) +
                       " s before the end of the window (" + std::to_string(entry.second.arrays) +
                       " arrays, then none" +
                       (p != nullptr && p->state == "left" ? "; it left the domain)" : ")")});
  }
  for (const ParticipantRecord& p : seen.participants) {
    if (p.state == "dropped") {
      out.push_back(
          {Severity::kWarning, "participant_dropped", p.name,
           describe(p) + ": its lease expired during the window (crashed, hung or cut off)"});
    }
    const bool diagnosing = std::find(kDiagnosingComponents.begin(), kDiagnosingComponents.end(),
                                      p.identity.component) != kDiagnosingComponents.end();
    if (!diagnosing || p.state != "alive" || seen.diagnostics.count(p.guid_prefix) != 0) continue;
    if (seen.window_s - p.first_seen_s < limits.stale_s) continue;
    out.push_back({Severity::kWarning, "no_diagnostics", p.name,
                   describe(p) + ": no rt/diagnostics in " +
                       format("%.1f", seen.window_s - p.first_seen_s) + " s"});
  }
}

void check_clocks(const Observation& seen, const Thresholds& limits, std::vector<Finding>& out) {
  std::map<std::string, std::vector<double>> by_host;
  for (const auto& entry : seen.diagnostics) {
    auto& offsets = by_host[host_of(seen, entry.first)];
    offsets.insert(offsets.end(), entry.second.offsets_s.begin(), entry.second.offsets_s.end());
  }
  for (const auto& entry : by_host) {
    if (entry.second.empty()) continue;
    const double offset_s = median(entry.second);  // reception minus source time
    const double size_s = std::fabs(offset_s);
    if (size_s < limits.clock_warn_s) continue;
    const Severity severity =
        size_s >= limits.clock_error_s ? Severity::kError : Severity::kWarning;
    out.push_back({severity, "clock_offset", entry.first,
                   "host " + entry.first + ": its clock is " + format("%.0f", size_s * 1000.0) +
                       " ms " + (offset_s < 0.0 ? "ahead of" : "behind") +
                       " this host's (median of " + std::to_string(entry.second.size()) +
                       " rt/diagnostics source timestamps; latency included)"});
  }
}

void check_security(const Observation& seen, const Thresholds& limits, std::vector<Finding>& out) {
  for (const std::string& prefix : seen.unauthorized) {
    const ParticipantRecord* p = find_participant(seen, prefix);
    std::string what = ": authentication failed";
    if (p != nullptr && !p->secure) {
      what =
          ": runs without DDS Security; its authentication failed, so no secure participant "
          "can match it";
    } else if (p != nullptr) {
      what = " runs DDS Security" + identity_text(*p) +
             " but its authentication failed (a certificate of another CA, or a revoked one)";
    }
    out.push_back({Severity::kError, "security_mismatch", p != nullptr ? p->name : prefix,
                   owner(seen, prefix) + what});
  }
  for (const ParticipantRecord& p : seen.participants) {
    if (p.state != "alive" || seen.unauthorized.count(p.guid_prefix) != 0) continue;
    const std::string id = identity_text(p);
    if (p.only_in_clear && seen.window_s - p.first_seen_s >= limits.unmatched_s) {
      out.push_back(
          {Severity::kError, "security_mismatch", p.name,
           describe(p) + (p.secure ? " runs DDS Security" + id +
                                         " but never authenticated with this doctor (a "
                                         "certificate of another CA, or a revoked one)"
                                   : " runs without DDS Security: secure participants cannot "
                                     "match it")});
      continue;
    }
    if (p.only_in_clear) continue;
    if (p.secure != seen.doctor_secure) {
      out.push_back(
          {Severity::kError, "security_mismatch", p.name,
           describe(p) +
               (p.secure ? " runs DDS Security" + id + " but this doctor runs the plain profile '" +
                               seen.doctor_profile +
                               "': they cannot match (run doctor with --profile secure)"
                         : " runs without DDS Security but this doctor runs '" +
                               seen.doctor_profile + "': they cannot match")});
      continue;
    }
    if (p.writers + p.readers == 0 && seen.window_s - p.first_seen_s >= limits.unmatched_s) {
      out.push_back({Severity::kWarning, "unmatched_participant", p.name,
                     describe(p) + ": no writer or reader of it was seen in " +
                         format("%.1f", seen.window_s - p.first_seen_s) +
                         " s (a security or domain mismatch, or a participant without endpoints)"});
    }
  }
}

void check_shm(const Observation& seen, std::vector<Finding>& out) {
  for (const std::string& name : seen.shm.unused) {
    const std::string path = seen.shm_dir + "/" + name;
    out.push_back({Severity::kWarning, "shm_leftover", path,
                   path + ": Fast DDS shared memory that no live process uses (a leftover; "
                          "--clean removes it)"});
  }
  if (seen.shm.unreadable > 0) {
    out.push_back(
        {Severity::kInfo, "shm_unchecked", seen.shm_dir,
         std::to_string(seen.shm.unreadable) +
             " processes' maps could not be read: a file only they use would show as a leftover"});
  }
}

std::vector<Finding> run_checks(const Observation& seen, const Thresholds& limits) {
  std::vector<Finding> out;
  check_security(seen, limits, out);
  check_qos(seen, out);
  check_unmatched_topics(seen, out);
  check_statuses(seen, out);
  check_stale(seen, limits, out);
  check_clocks(seen, limits, out);
  check_shm(seen, out);
  std::stable_sort(out.begin(), out.end(), [](const Finding& a, const Finding& b) {
    return static_cast<int>(a.severity) > static_cast<int>(b.severity);
  });
  return out;
}

}  // namespace doctor
}  // namespace pasillo
