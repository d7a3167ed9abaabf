// `pasillo chaos`'s schedule and report (components/cli/chaos): one seed gives
// one schedule, every kind comes before any repeats, faults are spaced; the
// verdict names every broken promise; percentiles; the JSON carries the figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "components/cli/chaos/chaos_report.hpp"
#include "components/cli/chaos/chaos_schedule.hpp"

namespace pasillo {
namespace cli {
namespace chaos {
namespace {

ScheduleOptions options(uint64_t seed) {
  ScheduleOptions o;
  o.seed = seed;
  o.flights = 20;
  o.families = {"gallery", "pipe"};
  o.kinds = all_fault_kinds();
  return o;
}

TEST(ChaosSchedule, OneSeedOneSchedule) {
  const std::vector<FlightPlan> a = plan_flights(options(9));
  const std::vector<FlightPlan> b = plan_flights(options(9));
  const std::vector<FlightPlan> c = plan_flights(options(10));
  ASSERT_EQ(a.size(), 20u);
  bool differs = false;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].family, b[i].family);
    EXPECT_EQ(a[i].variant_seed, b[i].variant_seed);
    ASSERT_EQ(a[i].faults.size(), 3u);
    for (size_t j = 0; j < 3; ++j) {
      EXPECT_EQ(a[i].faults[j].kind, b[i].faults[j].kind);
      EXPECT_DOUBLE_EQ(a[i].faults[j].at_s, b[i].faults[j].at_s);
      EXPECT_DOUBLE_EQ(a[i].faults[j].duration_s, b[i].faults[j].duration_s);
      if (a[i].faults[j].kind != c[i].faults[j].kind) differs = true;
    }
  }
  EXPECT_TRUE(differs);
}

TEST(ChaosSchedule, EveryKindBeforeAnyRepeatsAndFaultsAreSpaced) {
  const std::vector<FlightPlan> plans = plan_flights(options(3));
  std::vector<std::string> dealt;
  for (const FlightPlan& p : plans) {
    EXPECT_EQ(p.family, p.index % 2 == 0 ? "gallery" : "pipe");
    for (size_t j = 0; j < p.faults.size(); ++j) {
      dealt.push_back(p.faults[j].kind);
      EXPECT_GE(p.faults[j].at_s, 4.0);
      if (j > 0) {
        EXPECT_GE(p.faults[j].at_s - p.faults[j - 1].at_s, 8.0);
      }
      EXPECT_LE(p.faults[j].duration_s, 4.0);
    }
  }
  const size_t n = all_fault_kinds().size();
  ASSERT_GE(dealt.size(), n);
  const std::set<std::string> first(dealt.begin(), dealt.begin() + static_cast<std::ptrdiff_t>(n));
  EXPECT_EQ(first.size(), n);
}

TEST(ChaosSchedule, UnknownKindsAndNoFamilyAreRejected) {
  ScheduleOptions o = options(1);
  o.kinds = {"kill9:laser", "kill9:toaster"};
  EXPECT_THROW(plan_flights(o), std::invalid_argument);
  o = options(1);
  o.families.clear();
  EXPECT_THROW(plan_flights(o), std::invalid_argument);
  EXPECT_EQ(fault_family("stop:gateway"), "process");
  EXPECT_EQ(fault_family("link_silence"), "link");
  EXPECT_EQ(fault_family("dds_loss"), "dds");
  EXPECT_EQ(fault_family("supervisor_kill"), "supervisor");
}

TEST(ChaosSchedule, SignedLinkKindsLeaveTheUnsignedSchedulesAsTheyWere) {
  // link_replay is dealt only on a signed link, after every other kind: the seeds of the
  // unsigned runs in docs/RELIABILITY.md still replay the same flights.
  const std::vector<std::string>& all = all_fault_kinds();
  for (const std::string& k : signed_link_fault_kinds()) {
    EXPECT_EQ(std::find(all.begin(), all.end(), k), all.end()) << k;
    EXPECT_EQ(fault_family(k), "link");
  }
  ScheduleOptions o = options(4);
  o.kinds = {"link_replay", "kill9:gateway"};
  const std::vector<FlightPlan> plans = plan_flights(o);
  bool replay = false;
  for (const FlightPlan& p : plans) {
    for (const PlannedFault& f : p.faults) {
      if (f.kind == "link_replay") {
        replay = true;
        EXPECT_GE(f.duration_s, 1.0);
        EXPECT_LE(f.duration_s, 2.0);
      }
    }
  }
  EXPECT_TRUE(replay);
}

TEST(ChaosReport, AnOutageTheGoalCutShortIsNotJudged) {
  FlightResult f;
  FaultResult restart;
  restart.planned.kind = "supervisor_restart";
  restart.injected = true;
  restart.outage = true;
  restart.recovered = false;
  restart.recovery_s = 1.06;  // still in its outage when the goal came, 1.06 s after it
  FaultResult hung = restart;
  hung.recovery_s = 7.0;  // 7 s without steering before the flight ended
  f.faults = {restart, hung};
  Bounds b;
  b.recovery_s = 6.0;
  settle_cut_short(&f, b);
  EXPECT_TRUE(f.faults[0].cut_short);
  EXPECT_TRUE(f.faults[0].recovered);
  EXPECT_FALSE(f.faults[1].cut_short);
  EXPECT_FALSE(f.faults[1].recovered);
  const std::vector<std::string> v = violations(f, b);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("not steering again"), std::string::npos) << v[0];
}

TEST(ChaosReport, PercentilesByNearestRank) {
  EXPECT_EQ(percentile({}, 50), 0.0);
  EXPECT_EQ(percentile({3, 1, 2}, 50), 2.0);
  EXPECT_EQ(percentile({1, 2, 3, 4}, 99), 4.0);
  EXPECT_EQ(percentile({5}, 0), 5.0);
}

FlightResult passing_flight() {
  FlightResult f;
  f.plan.family = "gallery";
  f.outcome = "goal";
  f.success = true;
  f.neutral_latency_s = {0.25, 0.27};
  FaultResult r;
  r.planned.id = 7;
  r.planned.kind = "kill9:gateway";
  r.injected = true;
  r.outage = true;
  r.recovered = true;
  r.recovery_s = 0.6;
  f.faults.push_back(r);
  return f;
}

TEST(ChaosReport, ViolationsNameEveryBrokenPromise) {
  Bounds b;
  FlightResult f = passing_flight();
  EXPECT_TRUE(violations(f, b).empty());
  f.collisions = 1;
  f.neutral_latency_s.push_back(0.31);
  f.foreign_pulses = 2;
  f.faults[0].recovery_s = 20.0;
  f.leftovers.push_back("process 1234 pasillo-laser");
  const std::vector<std::string> v = violations(f, b);
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[0], "collision");
  EXPECT_NE(v[1].find("310 ms"), std::string::npos);
  EXPECT_NE(v[2].find("not the newest"), std::string::npos);
  EXPECT_NE(v[3].find("recovery 20.00 s"), std::string::npos);
  EXPECT_NE(v[4].find("pasillo-laser"), std::string::npos);
}

TEST(ChaosReport, JsonCarriesTheAggregate) {
  const std::vector<FlightResult> flights = {passing_flight(), passing_flight()};
  const nlohmann::json j = nlohmann::json::parse(format_json(flights, Bounds{}, 42));
  EXPECT_EQ(j["seed"], 42);
  EXPECT_EQ(j["aggregate"]["flights"], 2);
  EXPECT_EQ(j["aggregate"]["goal"], 2);
  EXPECT_EQ(j["aggregate"]["neutral_latency_s"]["n"], 4);
  EXPECT_DOUBLE_EQ(j["aggregate"]["neutral_latency_s"]["max"].get<double>(), 0.27);
  EXPECT_EQ(j["aggregate"]["recovery_by_kind"]["kill9:gateway"]["outages"], 2);
  EXPECT_TRUE(j["flights"][0]["passed"].get<bool>());
  const std::string text = format_text(flights, Bounds{}, 42);
  EXPECT_NE(text.find("goal 2/2 (100.0 %)"), std::string::npos);
}

}  // namespace
}  // namespace chaos
}  // namespace cli
}  // namespace pasillo
