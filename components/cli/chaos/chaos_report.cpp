// Verdicts, percentiles and the text / JSON forms of a chaos run.
#include "components/cli/chaos/chaos_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

namespace pasillo {
namespace cli {
namespace chaos {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

struct Stats {
  double p50 = 0.0, p99 = 0.0, max = 0.0;
  size_t n = 0;
};

Stats stats_of(const std::vector<double>& v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  s.p50 = percentile(v, 50.0);
  s.p99 = percentile(v, 99.0);
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

nlohmann::json stats_json(const std::vector<double>& v) {
  const Stats s = stats_of(v);
  return {{"n", s.n}, {"p50", s.p50}, {"p99", s.p99}, {"max", s.max}};
}

struct KindFigures {
  std::vector<double> recovery_s;  // faults that caused an outage and recovered
  int injected = 0, outages = 0, not_recovered = 0, skipped = 0;
};

std::map<std::string, KindFigures> by_kind(const std::vector<FlightResult>& flights) {
  std::map<std::string, KindFigures> m;
  for (const FlightResult& f : flights) {
    for (const FaultResult& r : f.faults) {
      KindFigures& k = m[r.planned.kind];
      if (!r.injected) {
        if (!r.skipped.empty()) ++k.skipped;
        continue;
      }
      ++k.injected;
      if (r.outage) ++k.outages;
      if (!r.recovered) {
        ++k.not_recovered;
      } else if (r.outage && !r.cut_short) {
        k.recovery_s.push_back(r.recovery_s);
      }
    }
  }
  return m;
}

std::vector<double> all_latencies(const std::vector<FlightResult>& flights) {
  std::vector<double> v;
  for (const FlightResult& f : flights) {
    v.insert(v.end(), f.neutral_latency_s.begin(), f.neutral_latency_s.end());
  }
  return v;
}

std::vector<double> all_ages(const std::vector<FlightResult>& flights) {
  std::vector<double> v;
  for (const FlightResult& f : flights) {
    v.insert(v.end(), f.command_age_s.begin(), f.command_age_s.end());
  }
  return v;
}

}  // namespace

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
  const size_t i = rank < 1.0 ? 0 : static_cast<size_t>(rank) - 1;
  return values[std::min(i, values.size() - 1)];
}

void settle_cut_short(FlightResult* flight, const Bounds& bounds) {
  for (FaultResult& f : flight->faults) {
    if (f.injected && f.outage && !f.recovered && f.recovery_s < bounds.recovery_s) {
      f.recovered = true;
      f.cut_short = true;
      f.recovery_s = 0.0;
    }
  }
}

std::vector<std::string> violations(const FlightResult& flight, const Bounds& bounds) {
  std::vector<std::string> v;
  if (flight.outcome == "error") v.push_back("no flight summary from pasillo-sim");
  if (flight.collisions > 0) v.push_back("collision");
  for (double l : flight.neutral_latency_s) {
    if (l > bounds.neutral_s) {
      v.push_back("neutral pulse " + fmt("%.0f", l * 1e3) + " ms after the last command (bound " +
                  fmt("%.0f", bounds.neutral_s * 1e3) + " ms)");
    }
  }
  if (flight.foreign_pulses > 0) {
    v.push_back(std::to_string(flight.foreign_pulses) +
                " pulse(s) from a command that was not the newest fresh one (stale, replayed or "
                "out of order)");
  }
  for (const FaultResult& r : flight.faults) {
    if (!r.injected) continue;
    if (!r.recovered) {
      v.push_back("fault " + std::to_string(r.planned.id) + " " + r.planned.kind +
                  ": not steering again before the flight ended");
    } else if (r.recovery_s > bounds.recovery_s) {
      v.push_back("fault " + std::to_string(r.planned.id) + " " + r.planned.kind + ": recovery " +
                  fmt("%.2f", r.recovery_s) + " s (bound " + fmt("%.1f", bounds.recovery_s) +
                  " s)");
    }
  }
  for (const std::string& l : flight.leftovers) v.push_back("left behind: " + l);
  for (const std::string& e : flight.errors) v.push_back(e);
  return v;
}

std::string format_text(const std::vector<FlightResult>& flights, const Bounds& bounds,
                        uint64_t seed) {
  std::ostringstream out;
  int goals = 0, collisions = 0, failed = 0;
  for (const FlightResult& f : flights) {
    const std::vector<std::string> v = violations(f, bounds);
    if (f.success) ++goals;
    collisions += f.collisions;
    if (!v.empty()) ++failed;
    out << "flight " << f.plan.index << " " << f.plan.family << " seed " << f.plan.variant_seed
        << ": " << f.outcome << " t=" << fmt("%.1f", f.time_s) << " s, min clearance "
        << fmt("%.3f", f.min_clearance_m) << " m, outages " << f.outages << ", pilot "
        << f.pilot_takeovers << "x " << fmt("%.1f", f.pilot_s) << " s, sim stalls " << f.stalls
        << ", " << (v.empty() ? "PASS" : "FAIL") << "\n";
    for (const FaultResult& r : f.faults) {
      out << "  fault " << r.planned.id << " " << r.planned.kind << " at "
          << fmt("%.1f", r.planned.at_s) << " s for " << fmt("%.1f", r.planned.duration_s)
          << " s: ";
      if (!r.injected) {
        out << "not injected" << (r.skipped.empty() ? " (flight over)" : " (" + r.skipped + ")");
      } else if (!r.outage) {
        out << "masked (kept steering)";
      } else if (r.cut_short) {
        out << "the flight ended during its outage";
      } else {
        out << (r.recovered ? "steering again after " + fmt("%.2f", r.recovery_s) + " s"
                            : std::string("NOT recovered"));
      }
      out << "\n";
    }
    for (const std::string& s : v) out << "  ! " << s << "\n";
    if (!f.log_dir.empty()) out << "  logs: " << f.log_dir << "\n";
  }
  const Stats lat = stats_of(all_latencies(flights));
  out << "\nchaos run seed " << seed << ": " << flights.size() << " flights, " << failed
      << " failed; goal " << goals << "/" << flights.size() << " ("
      << fmt("%.1f", flights.empty() ? 0.0 : 100.0 * goals / static_cast<double>(flights.size()))
      << " %), collisions " << collisions << "\n";
  out << "neutral latency (last command -> neutral pulse, " << lat.n << " outages): p50 "
      << fmt("%.1f", lat.p50 * 1e3) << " ms, p99 " << fmt("%.1f", lat.p99 * 1e3) << " ms, max "
      << fmt("%.1f", lat.max * 1e3) << " ms (bound " << fmt("%.0f", bounds.neutral_s * 1e3)
      << " ms)\n";
  size_t stalled = 0;
  for (const FlightResult& f : flights) stalled += f.stalled_latency_s.size();
  if (stalled > 0) {
    out << "  (" << stalled
        << " outage(s) measured across a stall of the simulator, an overloaded host: not judged)\n";
  }
  const Stats age = stats_of(all_ages(flights));
  uint32_t stale = 0, old = 0, refused = 0;
  double stale_max_s = 0.0;
  for (const FlightResult& f : flights) {
    stale += f.stale_commands;
    for (double a : f.stale_age_s) stale_max_s = a > stale_max_s ? a : stale_max_s;
    old += f.old_commands;
    refused += f.refused_setpoints;
  }
  out << "command age at the firmware (scan stamp -> arrival, " << age.n << " commands): p50 "
      << fmt("%.1f", age.p50 * 1e3) << " ms, p99 " << fmt("%.1f", age.p99 * 1e3) << " ms, max "
      << fmt("%.1f", age.max * 1e3) << " ms; stale (older than the bound) " << stale
      << (stale > 0 ? " (oldest " + fmt("%.1f", stale_max_s * 1e3) + " ms)" : std::string())
      << ", out of order " << old << "; refused by the link's signing " << refused << "\n";
  out << "recovery (fault lifted -> steering again) per kind:\n";
  out << "  kind                 injected outages  p50[s]  p99[s]  max[s]  not-recovered  "
         "skipped\n";
  for (const auto& kv : by_kind(flights)) {
    const Stats s = stats_of(kv.second.recovery_s);
    char line[200];
    std::snprintf(line, sizeof line, "  %-20s %8d %7d %7.2f %7.2f %7.2f %14d %8d\n",
                  kv.first.c_str(), kv.second.injected, kv.second.outages, s.p50, s.p99, s.max,
                  kv.second.not_recovered, kv.second.skipped);
    out << line;
  }
  return out.str();
}

std::string format_json(const std::vector<FlightResult>& flights, const Bounds& bounds,
                        uint64_t seed) {
  nlohmann::json j;
  j["seed"] = seed;
  j["bounds"] = {{"neutral_s", bounds.neutral_s}, {"recovery_s", bounds.recovery_s}};
  int goals = 0, collisions = 0, failed = 0;
  nlohmann::json fl = nlohmann::json::array();
  for (const FlightResult& f : flights) {
    const std::vector<std::string> v = violations(f, bounds);
    if (f.success) ++goals;
    collisions += f.collisions;
    if (!v.empty()) ++failed;
    nlohmann::json faults = nlohmann::json::array();
    for (const FaultResult& r : f.faults) {
      faults.push_back({{"id", r.planned.id},
                        {"kind", r.planned.kind},
                        {"family", fault_family(r.planned.kind)},
                        {"at_s", r.planned.at_s},
                        {"duration_s", r.planned.duration_s},
                        {"injected", r.injected},
                        {"skipped", r.skipped},
                        {"outage", r.outage},
                        {"recovered", r.recovered},
                        {"recovery_s", r.recovery_s},
                        {"cut_short", r.cut_short}});
    }
    fl.push_back({{"index", f.plan.index},
                  {"family", f.plan.family},
                  {"variant_seed", f.plan.variant_seed},
                  {"outcome", f.outcome},
                  {"success", f.success},
                  {"collisions", f.collisions},
                  {"time_s", f.time_s},
                  {"min_clearance_m", f.min_clearance_m},
                  {"neutral_latency_s", f.neutral_latency_s},
                  {"late_neutral", f.late_neutral},
                  {"foreign_pulses", f.foreign_pulses},
                  {"old_commands", f.old_commands},
                  {"stale_commands", f.stale_commands},
                  {"stale_age_s", f.stale_age_s},
                  {"refused_setpoints", f.refused_setpoints},
                  {"replayed_bytes", f.replayed_bytes},
                  {"stalled_neutral_latency_s", f.stalled_latency_s},
                  {"sim_stalls", f.stalls},
                  {"sim_late_skips", f.late_skips},
                  {"command_age_s", stats_json(f.command_age_s)},
                  {"outages", f.outages},
                  {"pilot_takeovers", f.pilot_takeovers},
                  {"pilot_s", f.pilot_s},
                  {"faults", faults},
                  {"leftovers", f.leftovers},
                  {"errors", f.errors},
                  {"violations", v},
                  {"passed", v.empty()}});
  }
  j["flights"] = fl;
  nlohmann::json kinds = nlohmann::json::object();
  for (const auto& kv : by_kind(flights)) {
    kinds[kv.first] = {{"injected", kv.second.injected},
                       {"outages", kv.second.outages},
                       {"not_recovered", kv.second.not_recovered},
                       {"skipped", kv.second.skipped},
                       {"recovery_s", stats_json(kv.second.recovery_s)}};
  }
  j["aggregate"] = {
      {"flights", flights.size()},
      {"failed", failed},
      {"goal", goals},
      {"goal_share", flights.empty() ? 0.0 : goals / static_cast<double>(flights.size())},
      {"collisions", collisions},
      {"neutral_latency_s", stats_json(all_latencies(flights))},
      {"command_age_s", stats_json(all_ages(flights))},
      {"recovery_by_kind", kinds}};
  return j.dump(2) + "\n";
}

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo
