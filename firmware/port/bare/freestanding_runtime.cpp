// The runtime pieces a bare-metal image of app + core needs when the
// toolchain ships no C library (the RAM report links with -nostdlib then):
// memcpy and memset, and traps for the single-precision libm functions, so
// the image links and its data/bss are exact (its text lacks libm's code).
// With newlib installed the script links newlib instead of this file.
#include <stddef.h>
#include <stdint.h>

extern "C" {

void* memcpy(void* dst, const void* src, size_t n) {
  unsigned char* d = static_cast<unsigned char*>(dst);
  const unsigned char* s = static_cast<const unsigned char*>(src);
  for (size_t i = 0; i < n; ++i) d[i] = s[i];
  return dst;
}

void* memset(void* dst, int value, size_t n) {
  unsigned char* d = static_cast<unsigned char*>(dst);
  for (size_t i = 0; i < n; ++i) d[i] = static_cast<unsigned char>(value);
  return dst;
}

// Traps standing in for libm (never called by the RAM report; the image is not run).
static void trap() {
  for (;;) {
  }
}
float sinf(float) {
  trap();
  return 0.0f;
}
float cosf(float) {
  trap();
  return 0.0f;
}
float expf(float) {
  trap();
  return 0.0f;
}
float atan2f(float, float) {
  trap();
  return 0.0f;
}
float floorf(float) {
  trap();
  return 0.0f;
}
void _start() {
  extern int main();
  main();
  trap();
}

}  // extern "C"
