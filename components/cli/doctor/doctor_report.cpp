// Report output and exit status (see doctor_report.hpp).
#include "components/cli/doctor/doctor_report.hpp"

#include "components/cli/doctor/qos_compat.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace pasillo {
namespace doctor {
namespace {

nlohmann::ordered_json seconds_json(double s) {
  return std::isinf(s) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s);
}

std::string or_dash(const std::string& s) {
  return s.empty() ? "-" : s;
}

std::string line(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string line(const char* fmt, ...) {
  char buf[2048];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof(buf), fmt, args);
  va_end(args);
  return std::string(buf) + "\n";
}

}  // namespace

const char* severity_name(Severity severity) {
  switch (severity) {
    case Severity::kError: return "error";
    case Severity::kWarning: return "warning";
    case Severity::kInfo: break;
  }
  return "info";
}

std::string describe(const ParticipantRecord& p) {
  const std::string name = p.name.empty() ? p.guid_prefix : p.name;
  if (p.identity.host.empty()) return name;
  return name + " (host " + p.identity.host + ", pid " + or_dash(p.identity.pid) + ")";
}

int exit_status(const Report& report) {
  int status = 0;
  for (const Finding& f : report.findings) {
    if (f.severity == Severity::kError) status = 2;
    if (f.severity == Severity::kWarning && status < 1) status = 1;
  }
  return status;
}

std::string human_text(const Report& report) {
  std::string out = line("pasillo doctor: domain %d, profile %s, listened %.1f s", report.domain_id,
                         report.profile.c_str(), report.duration_s);
  out += line("participants (%zu):", report.participants.size());
  for (const ParticipantRecord& p : report.participants) {
    out += line(
        "  %-22s host=%s pid=%s program=%s profile=%s identity=%s state=%s writers=%zu "
        "readers=%zu guid=%s",
        (p.name.empty() ? "-" : p.name.c_str()), or_dash(p.identity.host).c_str(),
        or_dash(p.identity.pid).c_str(), or_dash(p.identity.program).c_str(),
        or_dash(p.identity.profile).c_str(),
        or_dash(p.secure
                    ? (p.identity.identity.empty() ? p.certificate_subject : p.identity.identity)
                    : std::string())
            .c_str(),
        p.state.c_str(), p.writers, p.readers, p.guid_prefix.c_str());
  }
  out += line("endpoints (%zu):", report.endpoints.size());
  for (const EndpointRecord& e : report.endpoints) {
    std::string who = e.participant;
    for (const ParticipantRecord& p : report.participants) {
      if (p.guid_prefix == e.participant && !p.name.empty()) who = p.name;
    }
    out += line("  %-22s %-6s %-40s %s %s %s %s", e.topic.c_str(), e.writer ? "writer" : "reader",
                e.type.c_str(), e.qos.reliable ? "RELIABLE" : "BEST_EFFORT",
                durability_name(e.qos.durability), e.qos.exclusive ? "EXCLUSIVE" : "SHARED",
                who.c_str());
  }
  if (report.findings.empty()) {
    out += "findings: none\n";
  } else {
    out += line("findings (%zu):", report.findings.size());
    for (const Finding& f : report.findings) {
      out += line("  %-7s %-22s %s", severity_name(f.severity), f.kind.c_str(), f.message.c_str());
    }
  }
  std::size_t errors = 0;
  std::size_t warnings = 0;
  for (const Finding& f : report.findings) {
    errors += f.severity == Severity::kError ? 1 : 0;
    warnings += f.severity == Severity::kWarning ? 1 : 0;
  }
  out += line("result: %zu errors, %zu warnings (exit %d)", errors, warnings, exit_status(report));
  return out;
}

std::string json_text(const Report& report) {
  nlohmann::ordered_json root;
  root["domain"] = report.domain_id;
  root["profile"] = report.profile;
  root["duration_s"] = report.duration_s;
  root["participants"] = nlohmann::ordered_json::array();
  for (const ParticipantRecord& p : report.participants) {
    root["participants"].push_back({{"guid_prefix", p.guid_prefix},
                                    {"name", p.name},
                                    {"host", p.identity.host},
                                    {"pid", p.identity.pid},
                                    {"program", p.identity.program},
                                    {"component", p.identity.component},
                                    {"profile", p.identity.profile},
                                    {"identity", p.identity.identity},
                                    {"secure", p.secure},
                                    {"certificate_subject", p.certificate_subject},
                                    {"state", p.state},
                                    {"only_in_clear", p.only_in_clear},
                                    {"writers", p.writers},
                                    {"readers", p.readers}});
  }
  root["endpoints"] = nlohmann::ordered_json::array();
  for (const EndpointRecord& e : report.endpoints) {
    root["endpoints"].push_back({{"guid", e.guid},
                                 {"participant", e.participant},
                                 {"kind", e.writer ? "writer" : "reader"},
                                 {"topic", e.topic},
                                 {"type", e.type},
                                 {"qos",
                                  {{"reliability", e.qos.reliable ? "RELIABLE" : "BEST_EFFORT"},
                                   {"durability", durability_name(e.qos.durability)},
                                   {"ownership", e.qos.exclusive ? "EXCLUSIVE" : "SHARED"},
                                   {"deadline_s", seconds_json(e.qos.deadline_s)},
                                   {"liveliness", liveliness_name(e.qos.liveliness)},
                                   {"lease_s", seconds_json(e.qos.lease_s)},
                                   {"partitions", e.qos.partitions}}}});
  }
  root["findings"] = nlohmann::ordered_json::array();
  for (const Finding& f : report.findings) {
    root["findings"].push_back({{"severity", severity_name(f.severity)},
                                {"kind", f.kind},
                                {"subject", f.subject},
                                {"message", f.message}});
  }
  root["exit_status"] = exit_status(report);
  return root.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace doctor
}  // namespace pasillo
