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

// simtrax code calls these unqualified. (A host file that includes <cmath> too
// defines TRAX_NO_GLOBAL_MATH and uses the trax:: names.)
#ifndef TRAX_NO_GLOBAL_MATH
using trax::abs;
using trax::acos;
using trax::asin;
using trax::atan;
using trax::atan2;
using trax::ceil;
using trax::clamp;
using trax::copysign;
using trax::cos;
using trax::exp;
using trax::exp2;
using trax::fabs;
using trax::floor;
using trax::fmax;
using trax::fmin;
using trax::fmod;
using trax::log;
using trax::log10;
using trax::log2;
using trax::pow;
using trax::round;
using trax::rsqrt;
using trax::sin;
using trax::sqrt;
using trax::tan;
using trax::trunc;

TRAX_ALWAYS_INLINE float sqrtf(float x) { return trax::sqrt(x); }
TRAX_ALWAYS_INLINE float fabsf(float x) { return trax::fabs(x); }
TRAX_ALWAYS_INLINE float fminf(float a, float b) { return trax::fmin(a, b); }
TRAX_ALWAYS_INLINE float fmaxf(float a, float b) { return trax::fmax(a, b); }
TRAX_ALWAYS_INLINE float floorf(float x) { return trax::floor(x); }
TRAX_ALWAYS_INLINE float ceilf(float x) { return trax::ceil(x); }
TRAX_ALWAYS_INLINE float sinf(float x) { return trax::sin(x); }
TRAX_ALWAYS_INLINE float cosf(float x) { return trax::cos(x); }
TRAX_ALWAYS_INLINE float tanf(float x) { return trax::tan(x); }
TRAX_ALWAYS_INLINE float atan2f(float y, float x) { return trax::atan2(y, x); }
TRAX_ALWAYS_INLINE float expf(float x) { return trax::exp(x); }
TRAX_ALWAYS_INLINE float logf(float x) { return trax::log(x); }
TRAX_ALWAYS_INLINE float powf(float x, float y) { return trax::pow(x, y); }

// simtrax's min/max (floats).
TRAX_ALWAYS_INLINE float min(float a, float b) { return trax::fmin(a, b); }
TRAX_ALWAYS_INLINE float max(float a, float b) { return trax::fmax(a, b); }

#endif // TRAX_NO_GLOBAL_MATH
