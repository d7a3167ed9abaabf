// Command hold, for a navigator whose scans and commands cross a lossy link
// (Wi-Fi between the vehicle and a navigator on the ground): the last command
// is re-sent every period, whether scans arrive or not, so that a copy lost on
// the way to the gateway is replaced by the next within a period (with
// independent loss p per copy and n copies in the gateway's deadline, a miss
// has probability p^n). The copies keep a fixed grid from the fresh command
// (fresh + k periods): a late copy does not delay the next ones. Its yaw, by
// its age since the fresh command:
//   - up to grace_s (a scan period: no scan is missing yet) the exact command;
//   - then fading linearly to neutral at hold_s (a lost scan or two neither
//     jerks the yaw to neutral nor keeps a stale turn for long);
//   - then neutral (yaw 0) up to neutral_s, so that random scan loss does not
//     silence a live navigator; then silence, and the gateway's deadline takes
//     over from a navigator that has had no scan for neutral_s.
// A command the gateway gets is therefore at most hold_s old, or neutral.
#ifndef PASILLO_COMPONENTS_NAVIGATOR_COMMAND_HOLD_HPP
#define PASILLO_COMPONENTS_NAVIGATOR_COMMAND_HOLD_HPP

#include <algorithm>
#include <cmath>
#include <optional>

namespace pasillo {
namespace navigator {

struct HoldConfig {
  double hold_s = 0.0;     ///< age at which the fade reaches neutral, 0 = no hold [s]
  double period_s = 0.1;   ///< re-send period of the last command [s]
  double grace_s = 0.1;    ///< copies younger than this are exact (one scan period) [s]
  double neutral_s = 0.0;  ///< neutral copies after the fade up to this age (<= hold_s: none) [s]
};

class CommandHold {
 public:
  explicit CommandHold(const HoldConfig& config) : config_(config) {}

  /// A fresh command with yaw `yaw_rad` was written at `now_s` [s].
  void on_fresh(double now_s, float yaw_rad) {
    fresh_s_ = now_s;
    next_s_ = now_s + config_.period_s;
    yaw_rad_ = yaw_rad;
    active_ = true;
  }
  /// The yaw to re-send at `now_s`, if a copy is due [rad].
  std::optional<float> due(double now_s) {
    if (!active_ || config_.hold_s <= 0.0) return std::nullopt;
    const double age = now_s - fresh_s_;
    if (age >= std::max(config_.hold_s, config_.neutral_s)) {
      active_ = false;
      return std::nullopt;
    }
    if (now_s < next_s_) return std::nullopt;
    // The next slot of the grid after now (slots missed by a late wake-up are skipped).
    next_s_ += config_.period_s * (std::floor((now_s - next_s_) / config_.period_s) + 1.0);
    return static_cast<float>(static_cast<double>(yaw_rad_) * fade(age));
  }
  /// Seconds from `now_s` to the next copy, if one may come [s].
  std::optional<double> next_due_in(double now_s) const {
    if (!active_ || config_.hold_s <= 0.0) return std::nullopt;
    return std::max(0.0, next_s_ - now_s);
  }
  /// Forget the last command (e.g. this navigator stopped writing rt/yaw_cmd).
  void clear() { active_ = false; }

 private:
  // The share of the command kept at `age` [-].
  double fade(double age) const {
    if (age >= config_.hold_s) return 0.0;
    if (age <= config_.grace_s) return 1.0;
    return 1.0 - (age - config_.grace_s) / (config_.hold_s - config_.grace_s);
  }

  HoldConfig config_;
  double fresh_s_ = 0.0;
  double next_s_ = 0.0;  // time of the next copy [s]
  float yaw_rad_ = 0.0f;
  bool active_ = false;
};

}  // namespace navigator
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_NAVIGATOR_COMMAND_HOLD_HPP
