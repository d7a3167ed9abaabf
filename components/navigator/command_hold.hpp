// Command hold: when the navigator's scans stop arriving (a lossy Wi-Fi link
// between the laser on the vehicle and a navigator on the ground), re-send
// the last yaw command every period, fading it linearly to neutral over
// `hold_s` since the last fresh command, then fall silent so the gateway's
// deadline takes over. A lost scan or two then neither jerks the yaw to
// neutral nor keeps a stale turn for long: a command the gateway gets is at
// most hold_s old, and its size shrinks with its age.
#ifndef PASILLO_COMPONENTS_NAVIGATOR_COMMAND_HOLD_HPP
#define PASILLO_COMPONENTS_NAVIGATOR_COMMAND_HOLD_HPP

#include <optional>

namespace pasillo {
namespace navigator {

struct HoldConfig {
  double hold_s = 0.0;    ///< fade-out time after the last fresh command, 0 = no hold [s]
  double period_s = 0.1;  ///< re-send period while holding [s]
};

class CommandHold {
 public:
  explicit CommandHold(const HoldConfig& config) : config_(config) {}

  /// A fresh command with yaw `yaw_rad` was written at `now_s` [s].
  void on_fresh(double now_s, float yaw_rad) {
    fresh_s_ = now_s;
    last_write_s_ = now_s;
    yaw_rad_ = yaw_rad;
    active_ = true;
  }
  /// The yaw to re-send at `now_s`, if a re-send is due [rad].
  std::optional<float> due(double now_s) {
    if (!active_ || config_.hold_s <= 0.0) return std::nullopt;
    const double age = now_s - fresh_s_;
    if (age >= config_.hold_s) {
      active_ = false;
      return std::nullopt;
    }
    if (now_s - last_write_s_ < config_.period_s) return std::nullopt;
    last_write_s_ = now_s;
    return static_cast<float>(static_cast<double>(yaw_rad_) * (1.0 - age / config_.hold_s));
  }
  /// Forget the last command (e.g. this navigator stopped writing rt/yaw_cmd).
  void clear() { active_ = false; }

 private:
  HoldConfig config_;
  double fresh_s_ = 0.0;
  double last_write_s_ = 0.0;
  float yaw_rad_ = 0.0f;
  bool active_ = false;
};

}  // namespace navigator
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_NAVIGATOR_COMMAND_HOLD_HPP
