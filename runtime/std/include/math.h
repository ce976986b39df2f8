// <math.h> for TRaX code: the C library's declarations (and, in C++, libc++'s overloads) with
// the RISC-V inline assembly of the C library's machine header turned off: the front end
// compiles as riscv32 and retargets the IR to TRaX, where `fsqrt.s` in an asm string would mean
// nothing. The float functions are the runtime's (runtime/lib/cmath.cpp); the double ones are
// declared, and any use is a TRaX-rule error at the user's line.
#pragma push_macro("__riscv_flen")
#undef __riscv_flen
// picolibc's BSD infinity() and infinityf() would clash with the variable
// programs name `infinity` (Ray Tracing in One Weekend's, say); glibc has no
// such function. Renamed while picolibc declares them: machine/math.h (ours,
// which picolibc's math.h includes after its declarations) ends the renaming
// before libc++ adds its overloads, which use numeric_limits<T>::infinity().
#if defined(__riscv) && !defined(_MATH_H_)
#define infinity __picolibc_infinity
#define infinityf __picolibc_infinityf
#endif
#include_next <math.h>
#pragma pop_macro("__riscv_flen")

// The BSD/XSI constants course code uses (M_PI ...), whatever the language
// mode (picolibc hides them under -std=c++20), and as float constants: TRaX has
// no double, so the C libraries' double M_PI could only be an error here.
#undef M_E
#undef M_LOG2E
#undef M_LOG10E
#undef M_LN2
#undef M_LN10
#undef M_PI
#undef M_PI_2
#undef M_PI_4
#undef M_1_PI
#undef M_2_PI
#undef M_2_SQRTPI
#undef M_SQRT2
#undef M_SQRT1_2
#define M_E 2.7182818284590452354f
#define M_LOG2E 1.4426950408889634074f
#define M_LOG10E 0.43429448190325182765f
#define M_LN2 0.69314718055994530942f
#define M_LN10 2.30258509299404568402f
#define M_PI 3.14159265358979323846f
#define M_PI_2 1.57079632679489661923f
#define M_PI_4 0.78539816339744830962f
#define M_1_PI 0.31830988618379067154f
#define M_2_PI 0.63661977236758134308f
#define M_2_SQRTPI 1.12837916709551257390f
#define M_SQRT2 1.41421356237309504880f
#define M_SQRT1_2 0.70710678118654752440f

// Declared by the C library but not in the runtime (XSI Bessel functions): a
// use is an error at the user's line rather than at link time.
#define TRAX_UNAVAILABLE_MATH                                                  \
  __attribute__((unavailable("not in the TRaX runtime (the XSI Bessel "        \
                             "functions are not implemented)")))
#ifdef __cplusplus
extern "C" {
#endif
TRAX_UNAVAILABLE_MATH float j0f(float);
TRAX_UNAVAILABLE_MATH float j1f(float);
TRAX_UNAVAILABLE_MATH float jnf(int, float);
TRAX_UNAVAILABLE_MATH float y0f(float);
TRAX_UNAVAILABLE_MATH float y1f(float);
TRAX_UNAVAILABLE_MATH float ynf(int, float);
#ifdef __cplusplus
}
#endif
#undef TRAX_UNAVAILABLE_MATH

// C's classification macros without the C library's casts to double and long
// double (each would be a TRaX-rule error in the user's code): clang's
// type-generic builtins. (C++ gets libc++'s overloads.)
#ifndef __cplusplus
#undef isnan
#undef isinf
#undef isfinite
#undef isnormal
#undef signbit
#undef fpclassify
#define isnan(x) __builtin_isnan(x)
#define isinf(x) __builtin_isinf(x)
#define isfinite(x) __builtin_isfinite(x)
#define isnormal(x) __builtin_isnormal(x)
#define signbit(x) __builtin_signbit(x)
#define fpclassify(x)                                                          \
  __builtin_fpclassify(FP_NAN, FP_INFINITE, FP_NORMAL, FP_SUBNORMAL, FP_ZERO, x)
#endif
