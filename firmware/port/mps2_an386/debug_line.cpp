// The debug line formatter (see debug_line.hpp).
#include "firmware/port/mps2_an386/debug_line.hpp"

namespace pasillo {
namespace mps2 {

DebugLine::DebugLine(const char* tag) {
  text(tag);
}

void DebugLine::put(char c) {
  if (n_ < sizeof(buf_) - 1u) buf_[n_++] = c;
}

DebugLine& DebugLine::text(const char* s) {
  while (*s != '\0') put(*s++);
  return *this;
}

void DebugLine::digits(uint64_t value) {
  char d[20];
  size_t n = 0;
  do {
    d[n++] = static_cast<char>('0' + value % 10u);
    value /= 10u;
  } while (value != 0u);
  while (n > 0u) put(d[--n]);
}

DebugLine& DebugLine::field(const char* key, uint64_t value) {
  put(' ');
  text(key);
  put('=');
  digits(value);
  return *this;
}

DebugLine& DebugLine::field_signed(const char* key, int32_t value) {
  put(' ');
  text(key);
  put('=');
  if (value < 0) put('-');
  digits(value < 0 ? static_cast<uint64_t>(-static_cast<int64_t>(value))
                   : static_cast<uint64_t>(value));
  return *this;
}

DebugLine& DebugLine::field(const char* key, const char* value) {
  put(' ');
  text(key);
  put('=');
  return text(value);
}

void DebugLine::send(firmware::hal::SciPort* port) {
  buf_[n_++] = '\n';
  port->write(reinterpret_cast<const uint8_t*>(buf_), n_);
  n_ = 0u;
}

}  // namespace mps2
}  // namespace pasillo
