// The C library's float math functions (sinf, powf, hypotf, ...) for TRaX code
// and --host builds: std::sin(float), ::sin(float) and sinf all end here (the
// driver turns clang's math intrinsics into these calls, compiler/driver/
// MathCalls.cpp), so they give the bits of the trax:: functions of math.cpp.
// Each is exported under its C name with an asm label, so this file needs no C
// header's declaration (whose exception specifications differ between C
// libraries). The double functions are not here: using one is a TRaX-rule
// error at the user's line.
#include "trax/math.hpp"
#include "FloatBits.h"

#include "CFunction.h"

namespace {

using namespace trax::floatbits;


// Rounds to an integer-valued float, ties to even (the current and only
// rounding mode, so rint and nearbyint too).
float roundHalfEven(float x) {
  if (!(trax::fabs(x) < 8388608.0f)) // 2^23: already integral (or NaN/inf)
    return x;
  constexpr float shifter = 8388608.0f;
  float r = x > 0.0f ? (x + shifter) - shifter : (x - shifter) + shifter;
  return trax::copysign(r, x); // -0.3 rounds to -0
}

// The exponent of a finite nonzero x, as ilogb (subnormals included).
int exponentOf(float x) {
  unsigned b = bitsOf(x) & 0x7fffffffu;
  int e = static_cast<int>(b >> 23);
  if (e != 0)
    return e - 127;
  return (31 - __builtin_clz(b)) - 149; // subnormal: b * 2^-149
}

// 2^k for k in [-126, 127].
float powerOfTwo(int k) { return floatOf(static_cast<unsigned>(k + 127) << 23); }

// x * 2^n for any n, rounded once: x is first brought exactly into [1, 2),
// and a subnormal result comes from a single multiplication.
float scaleBy(float x, int n) {
  if (x == 0.0f || isNaN(x) || trax::fabs(x) == floatInfinity)
    return x;
  if (n > 300)
    n = 300;
  if (n < -300)
    n = -300;
  int e = exponentOf(x);
  int half = -e / 2;
  float m = x * powerOfTwo(half) * powerOfTwo(-e - half); // exact
  int k = e + n;
  if (k > 127)
    return m * powerOfTwo(127) * 2.0f; // overflows to +-inf
  if (k >= -126)
    return m * powerOfTwo(k);
  if (k >= -150)
    return m * powerOfTwo(-126) * powerOfTwo(k + 126); // one rounding
  return m * powerOfTwo(-126) * powerOfTwo(-126); // rounds to +-0
}

} // namespace

TRAX_C_FUNCTION(float, sqrtf, (float x)) { return trax::sqrt(x); }
TRAX_C_FUNCTION(float, fabsf, (float x)) { return trax::fabs(x); }
#ifdef TRAX_HOST
// The host compiler turns __builtin_fminf into a call to fminf, which would be
// this function again: TRaX's minNum/maxNum (a NaN yields the other operand,
// -0 < +0) written out.
TRAX_C_FUNCTION(float, fminf, (float a, float b)) {
  if (isNaN(a))
    return b;
  if (isNaN(b))
    return a;
  if (a == b)
    return (bitsOf(a) >> 31) ? a : b;
  return a < b ? a : b;
}
TRAX_C_FUNCTION(float, fmaxf, (float a, float b)) {
  if (isNaN(a))
    return b;
  if (isNaN(b))
    return a;
  if (a == b)
    return (bitsOf(a) >> 31) ? b : a;
  return a > b ? a : b;
}
#else
TRAX_C_FUNCTION(float, fminf, (float a, float b)) { return trax::fmin(a, b); }
TRAX_C_FUNCTION(float, fmaxf, (float a, float b)) { return trax::fmax(a, b); }
#endif
TRAX_C_FUNCTION(float, copysignf, (float x, float s)) {
  return trax::copysign(x, s);
}
TRAX_C_FUNCTION(float, fdimf, (float a, float b)) {
  return isNaN(a) || isNaN(b) ? a + b : (a > b ? a - b : 0.0f);
}

TRAX_C_FUNCTION(float, floorf, (float x)) { return trax::floor(x); }
TRAX_C_FUNCTION(float, ceilf, (float x)) { return trax::ceil(x); }
TRAX_C_FUNCTION(float, truncf, (float x)) { return trax::trunc(x); }
TRAX_C_FUNCTION(float, roundf, (float x)) { return trax::round(x); }
TRAX_C_FUNCTION(float, roundevenf, (float x)) { return roundHalfEven(x); }
TRAX_C_FUNCTION(float, rintf, (float x)) { return roundHalfEven(x); }
TRAX_C_FUNCTION(float, nearbyintf, (float x)) { return roundHalfEven(x); }
// Out-of-range and NaN conversions give TRaX's saturated float-to-int result.
TRAX_C_FUNCTION(long, lroundf, (float x)) {
  return static_cast<long>(trax::round(x));
}
TRAX_C_FUNCTION(long long, llroundf, (float x)) {
  return static_cast<long long>(trax::round(x));
}
TRAX_C_FUNCTION(long, lrintf, (float x)) {
  return static_cast<long>(roundHalfEven(x));
}
TRAX_C_FUNCTION(long long, llrintf, (float x)) {
  return static_cast<long long>(roundHalfEven(x));
}
TRAX_C_FUNCTION(float, fmodf, (float x, float y)) { return trax::fmod(x, y); }
// x - n*y with n = x/y rounded to even: exact, from fmod's exact remainder.
TRAX_C_FUNCTION(float, remainderf, (float x, float y)) {
  if (isNaN(x) || isNaN(y) || trax::fabs(x) == floatInfinity || y == 0.0f)
    return __builtin_nanf("");
  float ay = trax::fabs(y);
  float r = trax::fmod(trax::fabs(x), ay); // 0 <= r < |y|, exact
  // Round the quotient to nearest, ties to even: compare 2r with |y|.
  float twiceR = r + r; // exact unless it overflows, and then it exceeds |y|
  bool above = twiceR > ay || twiceR == floatInfinity;
  if (twiceR == ay) {
    // A tie: the quotient's parity decides (fmod of 2|y| tells it).
    float q2 = trax::fmod(trax::fabs(x), ay + ay);
    above = q2 >= ay;
  }
  if (above)
    r -= ay;
  return x < 0.0f ? -r : r;
}

TRAX_C_FUNCTION(float, ldexpf, (float x, int n)) { return scaleBy(x, n); }
TRAX_C_FUNCTION(float, scalbnf, (float x, int n)) { return scaleBy(x, n); }
TRAX_C_FUNCTION(float, frexpf, (float x, int *e)) {
  if (x == 0.0f || isNaN(x) || trax::fabs(x) == floatInfinity) {
    *e = 0;
    return x;
  }
  int k = exponentOf(x) + 1;
  *e = k;
  return scaleBy(x, -k);
}
TRAX_C_FUNCTION(int, ilogbf, (float x)) {
  if (x == 0.0f)
    return -2147483647 - 1; // FP_ILOGB0
  if (isNaN(x))
    return -2147483647 - 1; // FP_ILOGBNAN
  if (trax::fabs(x) == floatInfinity)
    return 2147483647;
  return exponentOf(x);
}
TRAX_C_FUNCTION(float, logbf, (float x)) {
  if (isNaN(x))
    return x;
  if (x == 0.0f)
    return -floatInfinity;
  if (trax::fabs(x) == floatInfinity)
    return floatInfinity;
  return static_cast<float>(exponentOf(x));
}
TRAX_C_FUNCTION(float, modff, (float x, float *integral)) {
  float i = trax::trunc(x);
  *integral = i;
  if (trax::fabs(x) == floatInfinity)
    return trax::copysign(0.0f, x);
  return trax::copysign(x - i, x);
}
TRAX_C_FUNCTION(float, nextafterf, (float x, float y)) {
  if (isNaN(x) || isNaN(y))
    return x + y;
  if (x == y)
    return y;
  if (x == 0.0f)
    return trax::copysign(floatOf(1), y);
  unsigned b = bitsOf(x);
  bool up = (y > x) == (x > 0.0f);
  return floatOf(up ? b + 1 : b - 1);
}

TRAX_C_FUNCTION(float, sinf, (float x)) { return trax::sin(x); }
TRAX_C_FUNCTION(float, cosf, (float x)) { return trax::cos(x); }
TRAX_C_FUNCTION(float, tanf, (float x)) { return trax::tan(x); }
TRAX_C_FUNCTION(float, asinf, (float x)) { return trax::asin(x); }
TRAX_C_FUNCTION(float, acosf, (float x)) { return trax::acos(x); }
TRAX_C_FUNCTION(float, atanf, (float x)) { return trax::atan(x); }
TRAX_C_FUNCTION(float, atan2f, (float y, float x)) {
  return trax::atan2(y, x);
}
TRAX_C_FUNCTION(float, expf, (float x)) { return trax::exp(x); }
TRAX_C_FUNCTION(float, exp2f, (float x)) { return trax::exp2(x); }
TRAX_C_FUNCTION(float, exp10f, (float x)) {
  return trax::exp2(x * 3.32192809f);
}
TRAX_C_FUNCTION(float, logf, (float x)) { return trax::log(x); }
TRAX_C_FUNCTION(float, log2f, (float x)) { return trax::log2(x); }
TRAX_C_FUNCTION(float, log10f, (float x)) { return trax::log10(x); }
TRAX_C_FUNCTION(float, powf, (float x, float y)) { return trax::pow(x, y); }
// x^n by repeated squaring (what LLVM's powi means: no error bound promised).
TRAX_C_FUNCTION(float, __powisf2, (float x, int n)) {
  unsigned m = n < 0 ? 0u - static_cast<unsigned>(n) : static_cast<unsigned>(n);
  float result = 1.0f;
  for (float p = x; m; m >>= 1, p *= p)
    if (m & 1)
      result *= p;
  return n < 0 ? 1.0f / result : result;
}

// expm1 and log1p: exact near 0 where exp(x) - 1 and log(1 + x) cancel.
TRAX_C_FUNCTION(float, expm1f, (float x)) {
  if (trax::fabs(x) < 0.5f) {
    // Taylor to x^9: truncation below 2^-30 for |x| < 1/2.
    float p = 1.0f / 362880.0f;
    p = p * x + 1.0f / 40320.0f;
    p = p * x + 1.0f / 5040.0f;
    p = p * x + 1.0f / 720.0f;
    p = p * x + 1.0f / 120.0f;
    p = p * x + 1.0f / 24.0f;
    p = p * x + 1.0f / 6.0f;
    p = p * x + 0.5f;
    return x + x * x * p;
  }
  return trax::exp(x) - 1.0f;
}
TRAX_C_FUNCTION(float, log1pf, (float x)) {
  float u = 1.0f + x;
  if (u == 1.0f)
    return x;
  // log(u) * x / (u - 1) corrects the rounding of 1 + x (Goldberg).
  return trax::log(u) * (x / (u - 1.0f));
}
TRAX_C_FUNCTION(float, sinhf, (float x)) {
  float a = trax::fabs(x);
  float e = trax_c_expm1f(a);
  float r = a < 1.0f ? 0.5f * (e + e / (e + 1.0f)) : 0.5f * (e + 1.0f) - 0.5f / (e + 1.0f);
  return trax::copysign(r, x);
}
TRAX_C_FUNCTION(float, coshf, (float x)) {
  float e = trax::exp(trax::fabs(x));
  return 0.5f * e + 0.5f / e;
}
TRAX_C_FUNCTION(float, tanhf, (float x)) {
  float a = trax::fabs(x);
  if (a > 9.0f)
    return trax::copysign(1.0f, x);
  float e = trax_c_expm1f(a + a);
  return trax::copysign(e / (e + 2.0f), x);
}
TRAX_C_FUNCTION(float, asinhf, (float x)) {
  float a = trax::fabs(x);
  float r = a > 1e18f ? trax::log(a) + 0.693147181f
                      : trax_c_log1pf(a + a * a / (1.0f + trax::sqrt(1.0f + a * a)));
  return trax::copysign(r, x);
}
TRAX_C_FUNCTION(float, acoshf, (float x)) {
  if (x < 1.0f || isNaN(x))
    return __builtin_nanf("");
  if (x > 1e18f)
    return trax::log(x) + 0.693147181f;
  float t = x - 1.0f;
  return trax_c_log1pf(t + trax::sqrt(t + t + t * t));
}
TRAX_C_FUNCTION(float, atanhf, (float x)) {
  float a = trax::fabs(x);
  return trax::copysign(0.5f * trax_c_log1pf((a + a) / (1.0f - a)), x);
}
TRAX_C_FUNCTION(float, cbrtf, (float x)) {
  if (x == 0.0f || isNaN(x) || trax::fabs(x) == floatInfinity)
    return x;
  float a = trax::fabs(x);
  float y = trax::exp2(trax::log2(a) * (1.0f / 3.0f));
  y = y - (y * y * y - a) / (3.0f * y * y); // one Newton step
  return trax::copysign(y, x);
}
TRAX_C_FUNCTION(float, hypotf, (float x, float y)) {
  float a = trax::fabs(x), b = trax::fabs(y);
  if (a == floatInfinity || b == floatInfinity)
    return floatInfinity;
  if (isNaN(a) || isNaN(b))
    return a + b;
  float big = trax::fmax(a, b), small = trax::fmin(a, b);
  if (big == 0.0f)
    return 0.0f;
  float r = small / big; // no overflow or underflow in the square
  return big * trax::sqrt(1.0f + r * r);
}

// --- the rest of C99's float <math.h>, picolibc's extensions, and the
// classification helpers picolibc's C macros call (fpclassify, isnan, ...) ---

// The NaN (TRaX has one: 0x7fc00000); the payload text is ignored.
TRAX_C_FUNCTION(float, nanf, (const char *)) { return __builtin_nanf(""); }
TRAX_C_FUNCTION(float, infinityf, ()) { return floatInfinity; }
TRAX_C_FUNCTION(float, scalblnf, (float x, long n)) {
  // long is 64-bit on the host: clamp before scaleBy narrows it.
  return scaleBy(x, n > 1000 ? 1000 : n < -1000 ? -1000 : static_cast<int>(n));
}
// x * 2^y for an integral y (picolibc's obsolete scalbf).
TRAX_C_FUNCTION(float, scalbf, (float x, float y)) {
  if (isNaN(x) || isNaN(y))
    return x + y;
  if (trax::fabs(y) == floatInfinity) {
    if ((y > 0.0f && x == 0.0f) || (y < 0.0f && trax::fabs(x) == floatInfinity))
      return __builtin_nanf("");
    return y > 0.0f ? x * y : x / -y;
  }
  if (trax::trunc(y) != y)
    return __builtin_nanf("");
  return scaleBy(x, y > 1000.0f ? 1000 : y < -1000.0f ? -1000 : static_cast<int>(y));
}
// The remainder of remainderf, and the quotient's low three bits with the
// sign of x / y.
TRAX_C_FUNCTION(float, remquof, (float x, float y, int *quotient)) {
  *quotient = 0;
  if (isNaN(x) || isNaN(y) || trax::fabs(x) == floatInfinity || y == 0.0f)
    return __builtin_nanf("");
  float ay = trax::fabs(y);
  // |x| reduced modulo 8|y| (exact) keeps the low three bits of the quotient
  // and its parity, which ties round by.
  float ax = trax::fabs(x);
  if (ay < 0x1p124f)
    ax = trax::fmod(ax, 8.0f * ay);
  float r = trax_c_remainderf(ax, ay); // ax - n ay exactly, n in [0, 8]
  // n from ax/ay - r/ay: each quotient is below 8 and errs by ~2^-21.
  int n = static_cast<int>(trax::round(ax / ay - r / ay));
  n &= 7;
  *quotient = (bitsOf(x) ^ bitsOf(y)) >> 31 ? -n : n;
  return x < 0.0f ? -r : r;
}
TRAX_C_FUNCTION(float, dremf, (float x, float y)) {
  return trax_c_remainderf(x, y);
}
TRAX_C_FUNCTION(float, pow10f, (float x)) { return trax_c_exp10f(x); }
TRAX_C_FUNCTION(void, sincosf, (float x, float *s, float *c)) {
  *s = trax::sin(x);
  *c = trax::cos(x);
}
// The mantissa in [1, 2): x * 2^-ilogb(x).
TRAX_C_FUNCTION(float, significandf, (float x)) {
  if (x == 0.0f || isNaN(x) || trax::fabs(x) == floatInfinity)
    return x;
  return scaleBy(x, -exponentOf(x));
}
TRAX_C_FUNCTION(float, getpayloadf, (const float *x)) {
  if (!isNaN(*x))
    return -1.0f;
  return static_cast<float>(bitsOf(*x) & 0x3fffffu);
}

namespace {
int classify(float x) {
  unsigned b = bitsOf(x) & 0x7fffffffu;
  if (b > 0x7f800000u)
    return 0; // FP_NAN (picolibc's and glibc's values)
  if (b == 0x7f800000u)
    return 1; // FP_INFINITE
  if (b == 0)
    return 2; // FP_ZERO
  return b < 0x00800000u ? 3 : 4; // FP_SUBNORMAL, FP_NORMAL
}
} // namespace

TRAX_C_FUNCTION(int, __fpclassifyf, (float x)) { return classify(x); }
TRAX_C_FUNCTION(int, __finitef, (float x)) { return classify(x) >= 2; }
TRAX_C_FUNCTION(int, finitef, (float x)) { return classify(x) >= 2; }
TRAX_C_FUNCTION(int, __isinff, (float x)) {
  return classify(x) == 1 ? ((bitsOf(x) >> 31) ? -1 : 1) : 0;
}
TRAX_C_FUNCTION(int, isinff, (float x)) { return classify(x) == 1; }
TRAX_C_FUNCTION(int, __isnanf, (float x)) { return classify(x) == 0; }
TRAX_C_FUNCTION(int, isnanf, (float x)) { return classify(x) == 0; }
TRAX_C_FUNCTION(int, __signbitf, (float x)) { return bitsOf(x) >> 31; }
TRAX_C_FUNCTION(int, __iseqsigf, (float x, float y)) { return x == y; }
// A NaN whose quiet bit is clear.
TRAX_C_FUNCTION(int, __issignalingf, (float x)) {
  return classify(x) == 0 && !(bitsOf(x) & 0x400000u);
}
