/* Stand-ins for what the TI C2000 compiler (cl2000) provides, so the port
 * also compiles with arm-none-eabi-g++ / host g++ for the test suite's
 * compile check (PASILLO_F28335_COMPILE_CHECK): the EALLOW/EDIS protected-
 * register brackets, the interrupt keyword, and uint8_t, which the C28x
 * (16-bit char) lacks: preinclude this header with cl2000 (--preinclude). */
#ifndef PASILLO_FIRMWARE_PORT_F28335_C28X_COMPAT_HPP
#define PASILLO_FIRMWARE_PORT_F28335_C28X_COMPAT_HPP

#include <stdint.h>

#if defined(__TMS320C28XX__) && !defined(PASILLO_F28335_COMPILE_CHECK)
/* cl2000: 16-bit char; the smallest type holds 16 bits, core masks to 8. */
typedef uint_least8_t uint8_t;
typedef int_least8_t int8_t;
#define PASILLO_EALLOW __asm(" EALLOW")
#define PASILLO_EDIS __asm(" EDIS")
#define PASILLO_INTERRUPT __interrupt
#else
#define PASILLO_EALLOW ((void)0)
#define PASILLO_EDIS ((void)0)
#define PASILLO_INTERRUPT
#endif

#endif /* PASILLO_FIRMWARE_PORT_F28335_C28X_COMPAT_HPP */
