// A loop of known instruction count timed on timer1, reported at boot: under
// `qemu -icount shift=0` it shows that one timer tick (40 ns) is 40
// instructions, the scale of the per-scan cost lines.
#ifndef PASILLO_FIRMWARE_PORT_MPS2_AN386_ICOUNT_CALIBRATION_HPP
#define PASILLO_FIRMWARE_PORT_MPS2_AN386_ICOUNT_CALIBRATION_HPP

#include <stdint.h>

namespace pasillo {
namespace mps2 {

/// Instructions the calibration loop executes (two per iteration).
constexpr uint32_t kCalibrationInstructions = 200000u;
/// Runs the loop with interrupts off; returns its duration [timer ticks].
uint32_t time_calibration_loop();

}  // namespace mps2
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_MPS2_AN386_ICOUNT_CALIBRATION_HPP
