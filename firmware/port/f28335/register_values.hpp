// Register values of the port computed without touching hardware, so the
// host tests check them: the ePWM set-up (TBCTL, CMPCTL, AQCTLA) and the SCI
// baud-rate register.
#ifndef PASILLO_FIRMWARE_PORT_F28335_REGISTER_VALUES_HPP
#define PASILLO_FIRMWARE_PORT_F28335_REGISTER_VALUES_HPP

#include <stdint.h>

#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace f28335 {

/// What configure() writes into the ePWM module.
struct EpwmRegisterValues {
  uint16_t tbctl;   ///< up-count, shadowed period, sync out off, prescaler, free run
  uint16_t tbprd;   ///< [ticks]
  uint16_t cmpctl;  ///< CMPA shadowed, loaded at CTR = 0
  uint16_t aqctla;  ///< output A high at CTR = 0, low at CTR = CMPA (up)
  uint16_t cmpa;    ///< [ticks]
};

/// The ePWM registers for a set-up.
EpwmRegisterValues epwm_register_values(const firmware::hal::EpwmSetup& setup);

/// SCI baud-rate register: baud = LSPCLK / ((BRR + 1) * 8).
struct SciBaud {
  uint16_t brr;          ///< SCIHBAUD:SCILBAUD
  uint32_t actual_baud;  ///< [bit/s]
};

/// BRR = round(LSPCLK / (8 * baud)) - 1; false when it does not fit 16 bits or is < 1.
bool sci_baud(uint32_t lspclk_hz, uint32_t baud, SciBaud* out);

}  // namespace f28335
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_F28335_REGISTER_VALUES_HPP
