// PilotModel: alarm -> reaction time -> brake and hold heading; steering for
// handback_s -> hand back and accelerate to the cruise speed.
#include "components/sim/pilot_model.hpp"

#include <algorithm>

namespace pasillo {
namespace simproc {

PilotModel::PilotModel(const PilotConfig& config, double cruise_m_s)
    : config_(config), cruise_m_s_(cruise_m_s), speed_m_s_(cruise_m_s) {}

void PilotModel::step(double t_s, double dt_s, bool alarm) {
  if (alarm) {
    healthy_seen_ = false;
    if (!alarm_seen_) {
      alarm_seen_ = true;
      alarm_since_s_ = t_s;
    }
    if (!in_control_ && t_s - alarm_since_s_ >= config_.reaction_s) {
      in_control_ = true;
      ++takeovers_;
    }
  } else {
    alarm_seen_ = false;
    if (!healthy_seen_) {
      healthy_seen_ = true;
      healthy_since_s_ = t_s;
    }
    if (in_control_ && t_s - healthy_since_s_ >= config_.handback_s) in_control_ = false;
  }
  if (in_control_) {
    control_s_ += dt_s;
    speed_m_s_ = std::max(0.0, speed_m_s_ - config_.brake_m_s2 * dt_s);
  } else {
    speed_m_s_ = std::min(cruise_m_s_, speed_m_s_ + config_.accelerate_m_s2 * dt_s);
  }
}

}  // namespace simproc
}  // namespace pasillo
