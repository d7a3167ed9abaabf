// The rules of `pasillo doctor` on hand-made observations: severities of unmatched
// topics by topic class, the sign and thresholds of clock offsets, when a silent
// component or an endpoint-less participant is judged, security on one side only.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "components/cli/doctor/doctor_checks.hpp"
#include "components/cli/doctor/doctor_report.hpp"

namespace pasillo {
namespace doctor {
namespace {

ParticipantRecord participant(const std::string& prefix, const std::string& name,
                              const std::string& host = "lab") {
  ParticipantRecord p;
  p.guid_prefix = prefix;
  p.name = name;
  p.identity.component = name;
  p.identity.host = host;
  p.identity.pid = "1";
  p.writers = 1;
  return p;
}

EndpointRecord endpoint(const std::string& prefix, const std::string& topic, bool writer) {
  EndpointRecord e;
  e.guid = prefix + topic + (writer ? "w" : "r");
  e.participant = prefix;
  e.writer = writer;
  e.topic = topic;
  e.type = "T";
  return e;
}

const Finding* find(const std::vector<Finding>& all, const std::string& kind) {
  for (const Finding& f : all) {
    if (f.kind == kind) return &f;
  }
  return nullptr;
}

TEST(DoctorChecks, UnreadTelemetryIsInfoAnUnreadScanAWarning) {
  Observation seen;
  seen.participants = {participant("a", "pasillo-gateway")};
  seen.endpoints = {endpoint("a", "rt/link_status", true), endpoint("a", "rt/scan", true)};
  std::vector<Finding> out;
  check_unmatched_topics(seen, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].subject, "rt/link_status");
  EXPECT_EQ(out[0].severity, Severity::kInfo);
  EXPECT_EQ(out[1].subject, "rt/scan");
  EXPECT_EQ(out[1].severity, Severity::kWarning);
}

TEST(DoctorChecks, ClockOffsetSignAndThresholds) {
  Observation seen;
  seen.window_s = 3.0;
  seen.participants = {participant("a", "x", "ahead-host"), participant("b", "y", "near-host"),
                       participant("c", "z", "behind-host")};
  seen.diagnostics["a"].offsets_s = {-0.7, -0.6, -0.65};  // its stamps are later than arrival
  seen.diagnostics["b"].offsets_s = {0.01, 0.02};
  seen.diagnostics["c"].offsets_s = {0.08, 0.09, 0.5};
  for (auto& d : seen.diagnostics) d.second.last_s = 3.0;
  std::vector<Finding> out;
  check_clocks(seen, Thresholds{}, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].subject, "ahead-host");
  EXPECT_EQ(out[0].severity, Severity::kError);
  EXPECT_NE(out[0].message.find("650 ms ahead"), std::string::npos) << out[0].message;
  EXPECT_EQ(out[1].subject, "behind-host");
  EXPECT_EQ(out[1].severity, Severity::kWarning);
  EXPECT_NE(out[1].message.find("90 ms behind"), std::string::npos) << out[1].message;
}

TEST(DoctorChecks, SilentComponentsAreJudgedOnlyAfterTheStaleTime) {
  Observation seen;
  seen.window_s = 3.0;
  ParticipantRecord late = participant("a", "pasillo-laser");
  late.first_seen_s = 1.0;  // seen for 2 s < 2.5 s
  ParticipantRecord early = participant("b", "pasillo-filter");
  ParticipantRecord tool = participant("c", "pasillo-topic-echo");
  seen.participants = {late, early, tool};
  std::vector<Finding> out;
  check_stale(seen, Thresholds{}, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, "no_diagnostics");
  EXPECT_EQ(out[0].subject, "pasillo-filter");
}

TEST(DoctorChecks, SecurityOnOneSideOnlyAndExitStatus) {
  Observation seen;
  seen.window_s = 3.0;
  seen.doctor_profile = "loopback";
  ParticipantRecord secure = participant("a", "pasillo-navigator");
  secure.secure = true;
  secure.identity.identity = "navigator";
  ParticipantRecord bare = participant("b", "pasillo-laser");
  bare.writers = 0;  // nothing seen of it for 3 s
  seen.participants = {secure, bare};
  Report report;
  report.findings = run_checks(seen, Thresholds{});
  const Finding* mismatch = find(report.findings, "security_mismatch");
  ASSERT_NE(mismatch, nullptr);
  EXPECT_NE(mismatch->message.find("as identity navigator"), std::string::npos);
  EXPECT_NE(find(report.findings, "unmatched_participant"), nullptr);
  EXPECT_EQ(report.findings.front().severity, Severity::kError);  // worst first
  EXPECT_EQ(exit_status(report), 2);
  report.findings = {{Severity::kInfo, "x", "y", "z"}};
  EXPECT_EQ(exit_status(report), 0);
}

}  // namespace
}  // namespace doctor
}  // namespace pasillo
