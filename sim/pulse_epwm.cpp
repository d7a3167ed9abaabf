// PulseEpwm: CMPA ticks to microseconds with the firmware's time base.
#include "sim/pulse_epwm.hpp"

namespace pasillo {
namespace sim {

PulseEpwm::PulseEpwm(const firmware::PwmTiming& timing, double initial_pulse_us)
    : timing_(timing), pulse_us_(initial_pulse_us) {}

void PulseEpwm::configure(const firmware::hal::EpwmSetup& setup) {
  if (setup.tbprd != timing_.tbprd) ++period_mismatches_;
  configured_ = true;
  set_compare_a(setup.cmpa);
}

void PulseEpwm::set_compare_a(uint16_t cmpa) {
  cmpa_ = cmpa;
  pulse_us_ = firmware::cmpa_to_pulse_us(timing_, cmpa);
  ++writes_;
}

}  // namespace sim
}  // namespace pasillo
