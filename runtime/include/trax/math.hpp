// Single-precision math for TRaX (no double anywhere). The same source
// (runtime/lib/math.cpp) is compiled to TRaX bitcode for trax-cc and natively
// for --host, so both give the same bits. Maximum errors in ulp, measured
// against host double over the tested ranges, are listed in docs/runtime.md and
// checked by tests/runtime/MathAccuracyTest.cpp.
#pragma once

#include "trax/intrinsics.hpp"

namespace trax {

// One instruction each (fsqrt, fabs, fmin/fmax: IEEE minNum/maxNum).
TRAX_ALWAYS_INLINE float sqrt(float x) { return __builtin_sqrtf(x); }
TRAX_ALWAYS_INLINE float fabs(float x) { return __builtin_fabsf(x); }
TRAX_ALWAYS_INLINE float fmin(float a, float b) {
  return __builtin_fminf(a, b);
}
TRAX_ALWAYS_INLINE float fmax(float a, float b) {
  return __builtin_fmaxf(a, b);
}
TRAX_ALWAYS_INLINE float copysign(float x, float s) {
  return __builtin_copysignf(x, s);
}
TRAX_ALWAYS_INLINE float rsqrt(float x) { return invsqrt(x); }
TRAX_ALWAYS_INLINE int abs(int x) { return x < 0 ? -x : x; }
TRAX_ALWAYS_INLINE float clamp(float x, float lo, float hi) {
  return fmin(fmax(x, lo), hi);
}

// Rounding, exact (no error).
float floor(float x);
float ceil(float x);
float trunc(float x);
float round(float x); // halfway cases away from zero
float fmod(float x, float y);

// Transcendental functions.
float sin(float x);
float cos(float x);
float tan(float x);
float asin(float x);
float acos(float x);
float atan(float x);
float atan2(float y, float x);
float exp(float x);
float exp2(float x);
float log(float x);
float log2(float x);
float log10(float x);
float pow(float x, float y);

constexpr float pi = 3.14159265358979323846f;

} // namespace trax

// simtrax code calls the C library's names unqualified (sqrt(x), fabs(x),
// sinf(x) ...): they come from <math.h> (the C functions are the runtime's, so
// they give the bits of the trax:: functions above; libc++ adds the float
// overloads). trax.hpp adds simtrax's min, max and clamp, as templates so that
// integers stay exact (min(16777217, 16777219) is 16777217, not a float), and
// so that a program's own min/max/clamp functions take precedence.
#ifndef TRAX_NO_GLOBAL_MATH
#include <math.h>
#include <stdlib.h>

namespace trax::detail {
template <bool> struct EnableIfArithmetic {};
template <> struct EnableIfArithmetic<true> {
  using type = int;
};
// (A trait of our own: the host runtime is compiled by GCC, which lacks
// clang's __is_arithmetic, and no standard header may be assumed here.)
template <class T> inline constexpr bool isArithmetic = false;
#define TRAX_ARITHMETIC(T) template <> inline constexpr bool isArithmetic<T> = true;
TRAX_ARITHMETIC(bool)
TRAX_ARITHMETIC(char)
TRAX_ARITHMETIC(signed char)
TRAX_ARITHMETIC(unsigned char)
TRAX_ARITHMETIC(short)
TRAX_ARITHMETIC(unsigned short)
TRAX_ARITHMETIC(int)
TRAX_ARITHMETIC(unsigned)
TRAX_ARITHMETIC(long)
TRAX_ARITHMETIC(unsigned long)
TRAX_ARITHMETIC(long long)
TRAX_ARITHMETIC(unsigned long long)
TRAX_ARITHMETIC(float)
TRAX_ARITHMETIC(double)
TRAX_ARITHMETIC(long double)
#undef TRAX_ARITHMETIC
template <class... T>
using Arithmetic = typename EnableIfArithmetic<(isArithmetic<T> && ...)>::type;
} // namespace trax::detail

using trax::rsqrt;

// The usual arithmetic conversions pick the type: two ints compare as ints, an
// int and a float as floats (fmin/fmax: one instruction, IEEE minNum/maxNum).
template <class A, class B, class R = decltype(A() + B()),
          trax::detail::Arithmetic<A, B> = 0>
TRAX_ALWAYS_INLINE constexpr R min(A a, B b) {
  if constexpr (__is_same(R, float))
    return __builtin_fminf(a, b);
  else
    return static_cast<R>(b) < static_cast<R>(a) ? static_cast<R>(b)
                                                 : static_cast<R>(a);
}
template <class A, class B, class R = decltype(A() + B()),
          trax::detail::Arithmetic<A, B> = 0>
TRAX_ALWAYS_INLINE constexpr R max(A a, B b) {
  if constexpr (__is_same(R, float))
    return __builtin_fmaxf(a, b);
  else
    return static_cast<R>(a) < static_cast<R>(b) ? static_cast<R>(b)
                                                 : static_cast<R>(a);
}
template <class X, class L, class H, class R = decltype(X() + L() + H()),
          trax::detail::Arithmetic<X, L, H> = 0>
TRAX_ALWAYS_INLINE constexpr R clamp(X x, L lo, H hi) {
  return min(max(static_cast<R>(x), static_cast<R>(lo)), static_cast<R>(hi));
}

#endif // TRAX_NO_GLOBAL_MATH
