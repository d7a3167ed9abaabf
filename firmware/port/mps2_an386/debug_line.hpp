// Text lines for the debug UART without printf: "key=value" fields of
// unsigned and signed integers, flushed to a SciPort as one line.
#ifndef PASILLO_FIRMWARE_PORT_MPS2_AN386_DEBUG_LINE_HPP
#define PASILLO_FIRMWARE_PORT_MPS2_AN386_DEBUG_LINE_HPP

#include <stddef.h>
#include <stdint.h>

#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace mps2 {

class DebugLine {
 public:
  /// Starts a line with its tag ("pwm", "scan", ...).
  explicit DebugLine(const char* tag);
  DebugLine& text(const char* s);
  DebugLine& field(const char* key, uint64_t value);
  DebugLine& field_signed(const char* key, int32_t value);
  DebugLine& field(const char* key, const char* value);
  /// Writes the line and '\n' to `port` (bytes beyond its queue are lost).
  void send(firmware::hal::SciPort* port);

 private:
  void put(char c);
  void digits(uint64_t value);
  char buf_[160];
  size_t n_ = 0u;
};

}  // namespace mps2
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_MPS2_AN386_DEBUG_LINE_HPP
