// Test timeouts under an emulator: $PASILLO_TEST_TIME_SCALE (>= 1; the cross
// build's tests set it, docs/ARM64.md) stretches every wait of the kit, so a
// slower machine gets longer to reach the same checks.
#ifndef PASILLO_TESTS_KIT_TIME_SCALE_HPP
#define PASILLO_TESTS_KIT_TIME_SCALE_HPP

#include <cstdlib>

namespace pasillo {
namespace kit {

/// The factor of $PASILLO_TEST_TIME_SCALE, 1 when unset or below 1.
inline double time_scale() {
  static const double scale = [] {
    const char* text = std::getenv("PASILLO_TEST_TIME_SCALE");
    const double value = text != nullptr ? std::atof(text) : 1.0;
    return value >= 1.0 ? value : 1.0;
  }();
  return scale;
}

/// A timeout stretched by time_scale() [s].
inline double scaled(double timeout_s) {
  return timeout_s * time_scale();
}

}  // namespace kit
}  // namespace pasillo

#endif  // PASILLO_TESTS_KIT_TIME_SCALE_HPP
