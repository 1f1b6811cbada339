/* cmplx_compat.h - CMPLX for compilers whose <complex.h> lacks it (glibc
 * defines it for GCC only; clang has the builtin).  configure forces it
 * in with -include when needed (COMPAT_CFLAGS). */
#include <complex.h>
#ifndef CMPLX
#define CMPLX(x, y) __builtin_complex((double)(x), (double)(y))
#define CMPLXF(x, y) __builtin_complex((float)(x), (float)(y))
#endif
