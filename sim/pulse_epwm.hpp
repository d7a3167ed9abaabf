// The firmware's yaw ePWM in the simulators (pasillo-sim, the firmware closed loop): instead of a
// pin, CMPA becomes the pulse width [us] that the simulated autopilot reads (the same conversion as
// the F28335's time base, firmware/app/yaw_pwm.hpp cmpa_to_pulse_us).
#ifndef PASILLO_SIM_PULSE_EPWM_HPP
#define PASILLO_SIM_PULSE_EPWM_HPP

#include <cstdint>

#include "firmware/app/yaw_pwm.hpp"
#include "firmware/hal/hal.hpp"
#include "sim/vehicle.hpp"

namespace pasillo {
namespace sim {

/// An Epwm whose output is a number: the pulse width of the current CMPA.
class PulseEpwm : public firmware::hal::Epwm {
 public:
  /// timing: the time base the app will program (App::pwm_timing(), or compute_pwm_timing
  /// of the same PwmConfig); the pulse reads initial_pulse_us [us] until configure().
  PulseEpwm(const firmware::PwmTiming& timing, double initial_pulse_us);
  virtual ~PulseEpwm() = default;

  /// Takes CMPA and the period from the set-up; a TBPRD other than the timing's is counted.
  void configure(const firmware::hal::EpwmSetup& setup) override;
  /// Takes CMPA (the simulator ignores the shadow register's one-period delay).
  void set_compare_a(uint16_t cmpa) override;

  /// Pulse width the autopilot sees [us].
  double pulse_us() const { return pulse_us_; }
  /// The last CMPA [ticks].
  uint16_t cmpa() const { return cmpa_; }
  /// True after configure().
  bool configured() const { return configured_; }
  /// configure() calls whose TBPRD differed from the timing's.
  uint32_t period_mismatches() const { return period_mismatches_; }
  /// CMPA writes since construction.
  uint64_t writes() const { return writes_; }

 private:
  firmware::PwmTiming timing_;
  double pulse_us_;
  uint16_t cmpa_ = 0;
  bool configured_ = false;
  uint32_t period_mismatches_ = 0;
  uint64_t writes_ = 0;
};

/// The autopilot end of the yaw channel: the vehicle flown with the pulse of an ePWM.
class PwmDrivenVehicle {
 public:
  /// Both must outlive this object.
  PwmDrivenVehicle(const PulseEpwm& pwm, Vehicle& vehicle) : pwm_(pwm), vehicle_(vehicle) {}
  /// Advances the vehicle dt_s [s] with the pulse of now held.
  void step(double dt_s) { vehicle_.step(pwm_.pulse_us(), dt_s); }
  const VehicleState& state() const { return vehicle_.state(); }

 private:
  const PulseEpwm& pwm_;
  Vehicle& vehicle_;
};

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_PULSE_EPWM_HPP
