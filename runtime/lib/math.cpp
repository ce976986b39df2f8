// Single-precision math library for TRaX: only binary32 arithmetic, one
// rounding mode, no tables (every byte of .rodata is copied into each thread's
// local store). Approach per function: reduce the argument exactly (Cody-Waite
// with split constants), evaluate a short polynomial in float, rebuild the
// result. Errors: docs/runtime.md.
#include "trax/math.hpp"
#include "FloatBits.h"

namespace {

using namespace trax::floatbits;


// 2^k for k in [-126, 127], exactly.
TRAX_ALWAYS_INLINE float powerOfTwo(int k) {
  return floatOf(static_cast<unsigned>(k + 127) << 23);
}

// x * 2^k, also when the result is subnormal or overflows (two steps keep each
// factor normal).
float scale(float x, int k) {
  if (k > 127) {
    x *= powerOfTwo(127);
    k -= 127;
    if (k > 127)
      k = 127;
  } else if (k < -126) {
    x *= powerOfTwo(-126);
    k += 126;
    if (k < -126)
      k = -126;
  }
  return x * powerOfTwo(k);
}

// Rounds to the nearest integer-valued float, ties to even (adding 1.5 * 2^23
// does it exactly for |x| < 2^22).
TRAX_ALWAYS_INLINE float roundToInt(float x) {
  constexpr float shifter = 12582912.0f; // 1.5 * 2^23
  return (x + shifter) - shifter;
}

// Polynomials on |x| <= pi/4 (Taylor: truncation error below 2^-30 relative).
TRAX_ALWAYS_INLINE float sinKernel(float x) {
  float z = x * x;
  float p = 2.7557319e-6f;
  p = p * z - 1.9841270e-4f;
  p = p * z + 8.3333333e-3f;
  p = p * z - 1.6666667e-1f;
  return x + x * z * p;
}
TRAX_ALWAYS_INLINE float cosKernel(float x) {
  float z = x * x;
  float p = -2.7557319e-7f;
  p = p * z + 2.4801587e-5f;
  p = p * z - 1.3888889e-3f;
  p = p * z + 4.1666667e-2f;
  return (1.0f - 0.5f * z) + z * z * p;
}

// x = n * pi/2 + r with |r| <= pi/4 (Cody-Waite): pi/2 in four parts, the first
// three of 12 significant bits so that n * part is exact for |n| < 2^12 (|x| <
// 6433).
TRAX_ALWAYS_INLINE float reduceHalfPi(float x, int &quadrant) {
  constexpr float twoOverPi = 0.636619772f;
  constexpr float halfPi1 = 0x1.92p+0f;
  constexpr float halfPi2 = 0x1.fb4p-12f;
  constexpr float halfPi3 = 0x1.444p-24f;
  constexpr float halfPi4 = 0x1.68c234p-39f;
  float n = roundToInt(x * twoOverPi);
  quadrant = static_cast<int>(n);
  float r = x - n * halfPi1;
  r -= n * halfPi2;
  r -= n * halfPi3;
  r -= n * halfPi4;
  return r;
}

// atan on [0, 1].
float atanUnit(float t) {
  constexpr float tanPiOver8 = 0.41421356f;
  constexpr float piOver4 = 0.785398163f;
  float offset = 0.0f;
  if (t > tanPiOver8) {
    t = (t - 1.0f) / (t + 1.0f);
    offset = piOver4;
  }
  float z = t * t;
  float p = 1.0f / 21.0f;
  p = p * z - 1.0f / 19.0f;
  p = p * z + 1.0f / 17.0f;
  p = p * z - 1.0f / 15.0f;
  p = p * z + 1.0f / 13.0f;
  p = p * z - 1.0f / 11.0f;
  p = p * z + 1.0f / 9.0f;
  p = p * z - 1.0f / 7.0f;
  p = p * z + 1.0f / 5.0f;
  p = p * z - 1.0f / 3.0f;
  return offset + (t + t * z * p);
}

// log(1 + f) for f in [sqrt(1/2) - 1, sqrt(2) - 1], in the form f - f^2/2 + s *
// (f^2/2 + R) with s = f / (2 + f), which keeps the large terms exact.
TRAX_ALWAYS_INLINE float log1pKernel(float f) {
  float s = f / (2.0f + f);
  float z = s * s;
  float r = 2.0f / 11.0f;
  r = r * z + 2.0f / 9.0f;
  r = r * z + 2.0f / 7.0f;
  r = r * z + 2.0f / 5.0f;
  r = r * z + 2.0f / 3.0f;
  r *= z;
  float halfSquare = 0.5f * f * f;
  return f - (halfSquare - s * (halfSquare + r));
}

// Splits finite x > 0 into 2^k * m with m in [sqrt(1/2), sqrt(2)); returns m
// - 1.
TRAX_ALWAYS_INLINE float splitLog(float x, int &k) {
  k = 0;
  if (x < 1.17549435e-38f) { // subnormal: make it normal first
    x *= 16777216.0f;        // 2^24
    k = -24;
  }
  unsigned b = bitsOf(x);
  k += static_cast<int>(b >> 23) - 127;
  float m = floatOf((b & 0x007fffffu) | 0x3f800000u);
  if (m > 1.41421356f) {
    m *= 0.5f;
    ++k;
  }
  return m - 1.0f;
}

} // namespace

namespace trax {

float trunc(float x) {
  if (!(fabs(x) < 8388608.0f)) // |x| >= 2^23 (already integral), inf or NaN
    return x;
  return copysign(static_cast<float>(static_cast<int>(x)), x);
}

float floor(float x) {
  float t = trunc(x);
  return t > x ? t - 1.0f : t;
}

float ceil(float x) {
  float t = trunc(x);
  return t < x ? t + 1.0f : t;
}

float round(float x) {
  float t = trunc(x);
  float rest = fabs(x - t); // exact
  return rest >= 0.5f ? t + copysign(1.0f, x) : t;
}

float fmod(float x, float y) {
  if (isNaN(x) || isNaN(y) || fabs(x) == floatInfinity || y == 0.0f)
    return quietNaN;
  float ay = fabs(y);
  float r = fabs(x);
  // Long division by shifted copies of |y|; every subtraction is exact.
  while (r >= ay) {
    float d = ay;
    while (d <= r * 0.5f)
      d *= 2.0f;
    r -= d;
  }
  return copysign(r, x);
}

float sin(float x) {
  if (isNaN(x) || fabs(x) == floatInfinity)
    return quietNaN;
  int q;
  float r = reduceHalfPi(x, q);
  float v = (q & 1) ? cosKernel(r) : sinKernel(r);
  return (q & 2) ? -v : v;
}

float cos(float x) {
  if (isNaN(x) || fabs(x) == floatInfinity)
    return quietNaN;
  int q;
  float r = reduceHalfPi(x, q);
  float v = (q & 1) ? sinKernel(r) : cosKernel(r);
  return ((q + 1) & 2) ? -v : v;
}

float tan(float x) {
  if (isNaN(x) || fabs(x) == floatInfinity)
    return quietNaN;
  int q;
  float r = reduceHalfPi(x, q);
  float s = sinKernel(r), c = cosKernel(r);
  return (q & 1) ? -c / s : s / c;
}

float atan(float x) {
  if (isNaN(x))
    return x;
  float a = fabs(x);
  float v = a > 1.0f ? 0.5f * pi - atanUnit(1.0f / a) : atanUnit(a);
  return copysign(v, x);
}

float atan2(float y, float x) {
  if (isNaN(x) || isNaN(y))
    return quietNaN;
  float ax = fabs(x), ay = fabs(y);
  float v;
  if (ay == 0.0f) {
    v = __builtin_signbit(x) ? pi : 0.0f;
  } else if (ax == floatInfinity && ay == floatInfinity) {
    v = x > 0.0f ? 0.25f * pi : 0.75f * pi;
  } else if (ax == 0.0f || ay == floatInfinity) {
    v = 0.5f * pi;
  } else if (ay <= ax) {
    v = atanUnit(ay / ax);
    if (x < 0.0f)
      v = pi - v;
  } else {
    v = 0.5f * pi - atanUnit(ax / ay);
    if (x < 0.0f)
      v = pi - v;
  }
  return copysign(v, y);
}

float asin(float x) {
  if (isNaN(x) || fabs(x) > 1.0f)
    return quietNaN;
  // asin x = atan(x / sqrt(1 - x^2)), with 1 - x^2 as (1 - x)(1 + x) to keep it
  // accurate.
  float a = fabs(x);
  if (a == 1.0f)
    return copysign(0.5f * pi, x);
  return atan2(x, sqrt((1.0f - a) * (1.0f + a)));
}

float acos(float x) {
  if (isNaN(x) || fabs(x) > 1.0f)
    return quietNaN;
  return atan2(sqrt((1.0f - x) * (1.0f + x)), x);
}

float exp(float x) {
  if (isNaN(x))
    return x;
  if (x > 88.7228394f)
    return floatInfinity;
  if (x < -103.972084f)
    return 0.0f;
  constexpr float log2e = 1.44269504f;
  constexpr float ln2Hi = 0.693145752f; // 16 bits: k * ln2Hi is exact
  constexpr float ln2Lo = 1.42860677e-6f;
  float k = roundToInt(x * log2e);
  float r = (x - k * ln2Hi) - k * ln2Lo;
  float p = 1.0f / 5040.0f;
  p = p * r + 1.0f / 720.0f;
  p = p * r + 1.0f / 120.0f;
  p = p * r + 1.0f / 24.0f;
  p = p * r + 1.0f / 6.0f;
  p = p * r + 0.5f;
  float er = 1.0f + (r + r * r * p);
  return scale(er, static_cast<int>(k));
}

float exp2(float x) {
  if (isNaN(x))
    return x;
  if (x >= 128.0f)
    return floatInfinity;
  if (x < -150.0f)
    return 0.0f;
  float k = roundToInt(x);
  float f = x - k; // exact, |f| <= 1/2
  return scale(exp(f * 0.693147181f), static_cast<int>(k));
}

float log(float x) {
  if (isNaN(x) || x < 0.0f)
    return quietNaN;
  if (x == 0.0f)
    return -floatInfinity;
  if (x == floatInfinity)
    return x;
  int k;
  float f = splitLog(x, k);
  constexpr float ln2Hi = 0.693145752f;
  constexpr float ln2Lo = 1.42860677e-6f;
  float fk = static_cast<float>(k);
  return fk * ln2Hi + (log1pKernel(f) + fk * ln2Lo);
}

float log2(float x) {
  if (isNaN(x) || x < 0.0f)
    return quietNaN;
  if (x == 0.0f)
    return -floatInfinity;
  if (x == floatInfinity)
    return x;
  int k;
  float f = splitLog(x, k);
  constexpr float log2e = 1.44269504f;
  return static_cast<float>(k) + log1pKernel(f) * log2e;
}

float log10(float x) { return log(x) * 0.434294482f; }

float pow(float x, float y) {
  if (y == 0.0f || x == 1.0f)
    return 1.0f;
  if (isNaN(x) || isNaN(y))
    return quietNaN;
  // Integral y decides the sign for negative x.
  bool yIntegral = trunc(y) == y;
  bool yOdd = yIntegral && fabs(y) < 16777216.0f && (static_cast<int>(y) & 1);
  float ax = fabs(x);
  if (x < 0.0f && !yIntegral)
    return quietNaN;
  float result;
  if (ax == 0.0f)
    result = y < 0.0f ? floatInfinity : 0.0f;
  else if (ax == floatInfinity)
    result = y < 0.0f ? 0.0f : floatInfinity;
  else if (fabs(y) == floatInfinity)
    result = (ax > 1.0f) == (y > 0.0f) ? floatInfinity : 0.0f;
  else
    result = exp2(y * log2(ax));
  return (x < 0.0f && yOdd) ? -result : result;
}

} // namespace trax
