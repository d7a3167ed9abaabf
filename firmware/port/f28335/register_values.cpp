// Register value arithmetic of the F28335 port.
#include "firmware/port/f28335/register_values.hpp"

#include "firmware/port/f28335/f28335_regs.hpp"

namespace pasillo {
namespace f28335 {

EpwmRegisterValues epwm_register_values(const firmware::hal::EpwmSetup& setup) {
  EpwmRegisterValues v;
  v.tbctl = static_cast<uint16_t>(
      kTbctlFreeRun | (static_cast<uint16_t>(setup.clkdiv_code & 7u) << kTbctlClkdivShift) |
      (static_cast<uint16_t>(setup.hspclkdiv_code & 7u) << kTbctlHspclkdivShift) |
      kTbctlSyncoselDisable | kTbctlCtrmodeUp);
  v.tbprd = setup.tbprd;
  v.cmpctl = static_cast<uint16_t>(kCmpctlShadowA | kCmpctlLoadAZero);
  v.aqctla = static_cast<uint16_t>(kAqZroSet | kAqCauClear);
  v.cmpa = setup.cmpa;
  return v;
}

bool sci_baud(uint32_t lspclk_hz, uint32_t baud, SciBaud* out) {
  if (baud == 0u || out == 0) return false;
  const uint32_t divisor = 8u * baud;
  const uint32_t ratio = (lspclk_hz + divisor / 2u) / divisor;  // rounded LSPCLK / (8 baud)
  if (ratio < 2u || ratio > 65536u) return false;
  out->brr = static_cast<uint16_t>(ratio - 1u);
  out->actual_baud = lspclk_hz / (8u * ratio);
  return true;
}

}  // namespace f28335
}  // namespace pasillo
