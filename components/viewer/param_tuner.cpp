// ParamTuner: tuned keys, steps and status lines (see param_tuner.hpp).
#include "components/viewer/param_tuner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pasillo {
namespace viewer {
namespace {

// The two bounds of "[lo, hi]" / "(lo, hi]" ...; false without two finite ones.
bool parse_bounds(const std::string& range, double* lo, double* hi) {
  const std::size_t open = range.find_first_of("[(");
  const std::size_t comma = range.find(',', open);
  if (open == std::string::npos || comma == std::string::npos) return false;
  char* end = nullptr;
  *lo = std::strtod(range.c_str() + open + 1, &end);
  if (end == range.c_str() + open + 1) return false;
  const char* start = range.c_str() + comma + 1;
  *hi = std::strtod(start, &end);
  return end != start && std::isfinite(*lo) && std::isfinite(*hi);
}

// Decimals that show a multiple of step exactly (0.05: 2).
int decimals_of(double step) {
  return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
}

}  // namespace

const std::vector<std::string>& tuned_keys() {
  static const std::vector<std::string> keys = {"safety_radius_m", "nd.security_distance_m",
                                                "nd.margin_m",     "nd.width_gain_rad_per_m",
                                                "nd.width_cap_m",  "nd.hysteresis_margin_rad"};
  return keys;
}

double step_for_range(const std::string& range) {
  double lo = 0.0;
  double hi = 0.0;
  if (!parse_bounds(range, &lo, &hi) || !(hi > lo)) return 0.01;
  const double target = (hi - lo) / 100.0;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  const double mantissa = target / decade;
  const double nice = mantissa < 1.5 ? 1.0 : mantissa < 3.5 ? 2.0 : mantissa < 7.5 ? 5.0 : 10.0;
  return nice * decade;
}

std::string stepped_text(double value, double step, int direction) {
  const int decimals = decimals_of(step);
  const double scale = std::pow(10.0, decimals);
  const double next = std::round((value + direction * step) * scale) / scale;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, next == 0.0 ? 0.0 : next);
  std::string text = buf;
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text;
}

bool ParamTuner::follow(const std::string& node) {
  if (node == view_.node) return false;
  view_ = TuningView{};
  view_.node = node;
  return !node.empty();
}

void ParamTuner::take_list(const pasillo::msg::ParamReply& reply) {
  if (!reply.accepted()) {
    say("list refused: " + reply.reason(), true);
    return;
  }
  const std::string selected =
      view_.selected < view_.params.size() ? view_.params[view_.selected].key : tuned_keys()[0];
  view_.params.clear();
  for (const std::string& key : tuned_keys()) {
    for (const pasillo::msg::ParamDescription& d : reply.params()) {
      if (d.key() != key) continue;
      view_.params.push_back(TunedParam{d.key(), d.value(), d.unit(), d.range(),
                                        step_for_range(d.range()), d.read_only()});
      if (key == selected) view_.selected = view_.params.size() - 1;
    }
  }
  if (view_.selected >= view_.params.size()) view_.selected = 0;
  if (view_.params.empty()) say(view_.node + " has none of the tuned keys", true);
}

void ParamTuner::take_set(const ParamChangeRequest& change, const pasillo::msg::ParamReply& reply) {
  if (!reply.accepted()) {
    say("refused: " + reply.reason(), true);
    return;
  }
  for (TunedParam& p : view_.params) {
    for (const pasillo::msg::ParamDescription& d : reply.params()) {
      if (d.key() == p.key) p.value = d.value();
    }
  }
  say(change.key + " " + change.old_value + " -> " + change.new_value + " accepted", false);
}

bool ParamTuner::take_event(const pasillo::msg::ParamEvent& event, const std::string& self) {
  if (event.node() != view_.node) return false;
  bool shown = false;
  for (const pasillo::msg::ParamChange& c : event.changes()) {
    for (TunedParam& p : view_.params) {
      if (p.key != c.key()) continue;
      p.value = c.new_value();
      shown = true;
      if (event.who() != self) {
        say(c.key() + " " + c.old_value() + " -> " + c.new_value() + " by " + event.who(), false);
      }
    }
  }
  return shown;
}

void ParamTuner::no_reply(const std::string& what, double timeout_s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", timeout_s);
  say("no reply from " + view_.node + " to " + what + " in " + buf + " s", true);
}

void ParamTuner::select(int direction) {
  if (view_.params.empty()) return;
  const std::size_t n = view_.params.size();
  view_.selected = (view_.selected + n + (direction < 0 ? n - 1 : 1)) % n;
}

std::optional<ParamChangeRequest> ParamTuner::step(int direction) {
  if (view_.node.empty()) {
    say("no navigator shown", true);
    return std::nullopt;
  }
  if (view_.params.empty() || view_.selected >= view_.params.size()) {
    say("no parameters of " + view_.node + " yet", true);
    return std::nullopt;
  }
  const TunedParam& p = view_.params[view_.selected];
  char* end = nullptr;
  const double value = std::strtod(p.value.c_str(), &end);
  if (end == p.value.c_str() || !std::isfinite(value)) {
    say(p.key + ": not a number: '" + p.value + "'", true);
    return std::nullopt;
  }
  return ParamChangeRequest{p.key, p.value, stepped_text(value, p.step, direction)};
}

void ParamTuner::say(const std::string& text, bool refused) {
  view_.status = text;
  view_.refused = refused;
}

}  // namespace viewer
}  // namespace pasillo
