// The simulated pilot of a chaos flight: when the ground station shows that the
// chain stopped steering (the firmware's failsafe or the gateway's deadline
// alarm: no valid navigator command for 300 ms), the pilot takes over after a
// reaction time, brakes to a stop holding the heading, and hands back once the
// chain has been steering again for a while (docs/RELIABILITY.md).
#ifndef PASILLO_COMPONENTS_SIM_PILOT_MODEL_HPP
#define PASILLO_COMPONENTS_SIM_PILOT_MODEL_HPP

#include <cstdint>

namespace pasillo {
namespace simproc {

/// How the pilot behaves.
struct PilotConfig {
  double reaction_s = 1.0;       ///< [s] alarm on the ground station -> sticks taken
  double brake_m_s2 = 1.0;       ///< [m/s^2] deceleration to a stop once in control
  double handback_s = 1.0;       ///< [s] the chain steering this long -> control handed back
  double accelerate_m_s2 = 0.5;  ///< [m/s^2] back to the cruise speed after the hand-back
};

/// The pilot's state machine; step() once per vehicle step.
class PilotModel {
 public:
  /// cruise_m_s: the forward speed the pilot holds while the chain steers [m/s].
  PilotModel(const PilotConfig& config, double cruise_m_s);

  /// Advances to run time t_s [s] (steps of dt_s [s]) with the alarm shown (`alarm`: the
  /// chain is not steering).
  void step(double t_s, double dt_s, bool alarm);
  /// True while the pilot flies (the yaw pulse of the firmware is ignored: heading held).
  bool in_control() const { return in_control_; }
  /// Forward speed to fly now [m/s].
  double speed_m_s() const { return speed_m_s_; }
  /// Times the pilot took over.
  uint32_t takeovers() const { return takeovers_; }
  /// Run time flown by the pilot so far [s].
  double control_s() const { return control_s_; }

 private:
  PilotConfig config_;
  double cruise_m_s_;
  double speed_m_s_;
  bool in_control_ = false;
  bool alarm_seen_ = false;
  double alarm_since_s_ = 0.0;
  bool healthy_seen_ = false;
  double healthy_since_s_ = 0.0;
  uint32_t takeovers_ = 0;
  double control_s_ = 0.0;
};

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_PILOT_MODEL_HPP
