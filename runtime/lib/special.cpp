// The error and gamma functions of <math.h> (erff, erfcf, tgammaf, lgammaf,
// lgammaf_r and their old names gammaf, gammaf_r, and signgam) for TRaX code
// and --host builds, in binary32 arithmetic only (TRaX has no double). Where a
// single float would lose too much (gamma's long products, erfc's exp(-x^2)),
// the code carries exact error terms ("float-float"). Error bounds, measured
// over the whole float range: docs/runtime.md "Math"; the test is
// tests/runtime/SpecialMathTest.cpp.
#include "trax/math.hpp"

#include "CFunction.h"

// lgammaf's sign of gamma (POSIX). Each TRaX thread has its own copy of the
// globals; --host programs read the host C library's.
#if defined(TRAX_HOST) || defined(TRAX_RUNTIME_TEST_NAMES)
extern "C" int signgam;
#else
extern "C" {
int signgam = 0;
}
#endif

#include "FloatBits.h"

namespace {

using namespace trax::floatbits;

using u32 = unsigned;


template <int N> float horner(const float (&c)[N], float t) {
  float r = c[N - 1];
  for (int i = N - 2; i >= 0; --i)
    r = r * t + c[i];
  return r;
}

// Coefficients: float32 minimax fits (relative error) made with mpmath.
// erf(x) = x + x P(x^2), |x| < 1: relative error of P 9.6e-09.
constexpr float erfSmall[] = {
    0.12837916612625122f,     -0.3761262893676758f,   0.11283612996339798f,
    -0.02685309574007988f,    0.005174669902771711f,  -0.0007506920373998582f,
    -3.6458914109971374e-06f, 6.319938984233886e-05f, -1.8650704078027047e-05f};
// exp(x^2) erfc(x) on [0.75, 1.5] in x - 1.125: relative error 2.3e-08.
constexpr float erfcScaled1[] = {
    0.39569807052612305f,  -0.23805847764015198f,   0.12788420915603638f,
    -0.06279521435499191f, 0.02855478972196579f,    -0.012210140004754066f,
    0.005646114703267813f, -0.0020925956778228283f, -0.0016271561617031693f};
// exp(x^2) erfc(x) on [1.5, 2.5] in x - 2: relative error 1.7e-08.
constexpr float erfcScaled2[] = {
    0.25539568066596985f,   -0.10679646581411362f,    0.041802242398262024f,
    -0.015460419468581676f, 0.0054501695558428764f,   -0.0018335666973143816f,
    0.0005362785886973143f, -0.00018399368855170906f, 0.00016207950829993933f};
// exp(x^2) erfc(x) on [2.5, 10.1] in 1/x: relative error 6.6e-10.
constexpr float erfcScaled3[] = {
    -8.655932219880924e-07f, 0.5642315745353699f,   -0.0008821956580504775f,
    -0.271563857793808f,     -0.07853803038597107f, 0.7994073033332825f,
    -1.1237678527832031f,    0.719477653503418f,    -0.17602257430553436f};
// tgamma(1 + f), f in [0, 1]: relative error 4.7e-10.
constexpr float gammaOnePlus[] = {1.0f,
                                  -0.5772156119346619f,
                                  0.9890522956848145f,
                                  -0.9073883891105652f,
                                  0.9806015491485596f,
                                  -0.9736666679382324f,
                                  0.9530420303344727f,
                                  -0.8626460433006287f,
                                  0.6785168647766113f,
                                  -0.425199419260025f,
                                  0.1921837329864502f,
                                  -0.05444438382983208f,
                                  0.007164041977375746f};
// tgamma(1 + f), f in [-0.5, 0]: relative error 9.4e-09.
constexpr float gammaOneMinus[] = {1.0f,
                                   -0.5772130489349365f,
                                   0.9893043637275696f,
                                   -0.899364709854126f,
                                   1.1118431091308594f,
                                   0.2023962438106537f,
                                   7.547317028045654f,
                                   21.59129524230957f,
                                   48.735015869140625f,
                                   56.476348876953125f,
                                   32.383689880371094f};
// lgamma(x) / ((x - 1)(x - 2)) on [0.5, 1.25] in x - 0.875: 2.3e-08.
constexpr float lgammaNearOne[] = {
    0.6105508208274841f,   -0.2903364598751068f,  0.20905686914920807f,
    -0.17655712366104126f, 0.16148461401462555f,  -0.15475472807884216f,
    0.15015113353729248f,  -0.14272478222846985f, 0.15969811379909515f,
    -0.23945830762386322f, 0.2178809642791748f};
// lgamma(x) / ((x - 1)(x - 2)) on [1.25, 2.25] in x - 1.75: 4.1e-09.
constexpr float lgammaNearTwo[] = {
    0.4501393139362335f,     -0.11948158591985703f,   0.04452017694711685f,
    -0.019053936004638672f,  0.0087827667593956f,     -0.0042275371961295605f,
    0.002043721731752157f,   -0.0010451219277456403f, 0.0007070422288961709f,
    -0.00034629946458153427f};
// lgamma(x) / ((x - 1)(x - 2)) on [2.25, 3.5] in x - 2.875: 3.2e-08.
constexpr float lgammaAboveTwo[] = {
    0.3540942966938019f,     -0.06191904842853546f,    0.014489365741610527f,
    -0.0038261660374701023f, 0.00106796994805336f,     -0.0003155441372655332f,
    0.00014388661656994373f, -3.8107711588963866e-05f, -5.130664794705808e-05f,
    7.638381248398218e-06f};

// --- float-float helpers (Dekker; no fused multiply-add needed) ---

// The rounding error of p = a * b: a * b - p exactly (|a|, |b| < 2^100).
float productError(float a, float b, float p) {
  float ca = 4097.0f * a, cb = 4097.0f * b;
  float aHigh = ca - (ca - a), aLow = a - aHigh;
  float bHigh = cb - (cb - b), bLow = b - bHigh;
  return ((aHigh * bHigh - p) + aHigh * bLow + aLow * bHigh) + aLow * bLow;
}

// (high + low) * 2^exponent, |low| <= ulp(high) / 2.
struct Wide {
  float high = 1.0f, low = 0.0f;
  int exponent = 0;
  void multiplyBy(float f) { // f is exact
    float p = high * f;
    float l = low * f + productError(high, f, p);
    high = p + l;
    low = l - (high - p);
    if (trax::fabs(high) > 0x1p64f) { // keep the splits far from overflow
      high *= 0x1p-64f;
      low *= 0x1p-64f;
      exponent += 64;
    }
  }
};

// x * 2^n for n a positive multiple of 64 or n in [-149, 0] (the scales of a
// Wide): a subnormal result is rounded once.
float scaleByPowerOfTwo(float x, int n) {
  for (; n > 0; n -= 64)
    x *= 0x1p64f;
  if (n == 0)
    return x;
  return x *
         floatOf(n >= -126 ? static_cast<u32>(n + 127) << 23 : 1u << (n + 149));
}

// p * w, rounded once (up to the scaling by 2^exponent).
float timesWide(float p, const Wide &w) {
  float h = p * w.high;
  float r = h + (productError(p, w.high, h) + p * w.low);
  return scaleByPowerOfTwo(r, w.exponent);
}

// p / w, nearly correctly rounded (up to the scaling by 2^-exponent).
float dividedByWide(float p, const Wide &w) {
  float q = p / w.high;
  float qh = q * w.high;
  float remainder = ((p - qh) - productError(q, w.high, qh)) - q * w.low;
  return scaleByPowerOfTwo(q + remainder / w.high, -w.exponent);
}

// log|w| for a Wide w.
float logOfWide(const Wide &w) {
  constexpr float ln2High = 0.693145751953125f; // 16 bits: exact times n
  constexpr float ln2Low = 1.42860677e-06f;
  float a = trax::fabs(w.high);
  float n = static_cast<float>(w.exponent);
  return (n * ln2High + trax::log(a)) + (w.low / w.high + n * ln2Low);
}

// --- erf and erfc ---

// erf(x) for |x| < 1 (sign kept).
float erfSmallArgument(float x) {
  if (trax::fabs(x) < 0x1p-100f) {
    // Scaled up, so that a subnormal result is rounded once.
    float big = x * 0x1p24f;
    return (big + big * erfSmall[0]) * 0x1p-24f;
  }
  return x + x * horner(erfSmall, x * x);
}

// erfc(x) for 0.75 <= x < 10.1: exp(-x^2) times the fitted exp(x^2) erfc(x).
// x^2 is split as high^2 (exact: high keeps 12 bits of x) plus a small rest.
float erfcLarge(float x) {
  float q;
  if (x < 1.5f)
    q = horner(erfcScaled1, x - 1.125f);
  else if (x < 2.5f)
    q = horner(erfcScaled2, x - 2.0f);
  else
    q = horner(erfcScaled3, 1.0f / x);
  float high = floatOf(bitsOf(x) & 0xfffff000u);
  float rest = (x - high) * (x + high); // x^2 - high^2
  // exp(-rest) - 1 to sixth order: rest < 2^-8 * 2x < 0.08, so the
  // truncation is below 2^-32.
  float em1 =
      -rest *
      (1.0f -
       rest * (0.5f - rest * (1.0f / 6.0f -
                              rest * (1.0f / 24.0f -
                                      rest * (1.0f / 120.0f -
                                              rest * (1.0f / 720.0f))))));
  return trax::exp(-(high * high)) * (q + q * em1);
}

float erfcOf(float x) {
  if (isNaN(x))
    return x + x;
  if (x < -4.0f)
    return 2.0f; // erfc(-4) = 2 - 1.5e-8 rounds to 2
  if (x <= -0.75f)
    return 2.0f - erfcLarge(-x);
  if (x < 0.25f)
    return 1.0f - erfSmallArgument(x);
  if (x < 0.75f) {
    // 1 - x - x P(x^2) with 0.5 - x exact (Sterbenz).
    return 0.5f + ((0.5f - x) - x * horner(erfSmall, x * x));
  }
  if (x < 10.1f)
    return erfcLarge(x);
  return 0.0f; // below 2^-150
}

// --- gamma ---

// tgamma(1 + f) for f in [-0.5, 1].
float gammaOfOnePlus(float f) {
  return f < 0.0f ? horner(gammaOneMinus, f) : horner(gammaOnePlus, f);
}

// lgamma(1 + t) for t in [-0.5, 2.5]: t (t - 1) Q(1 + t); the factors that
// vanish at the zeros of lgamma (x = 1 and 2) are exact there.
float lgammaOfOnePlus(float t) {
  float q;
  if (t < 0.25f)
    q = horner(lgammaNearOne, t + 0.125f);
  else if (t < 1.25f)
    q = horner(lgammaNearTwo, t - 0.75f);
  else
    q = horner(lgammaAboveTwo, t - 1.875f);
  return t * (t - 1.0f) * q;
}

// For x < -0.5, not an integer, x >= -2^23: gamma(x) = gamma(1 + y) /
// (x (x + 1) ... (x + n)) with y = x + n in (0, 1). Every factor is exact, the
// ones near zero (x near a pole) included.
struct NegativeGamma {
  float numerator;
  Wide denominator;
};
NegativeGamma gammaBelowMinusHalf(float x) {
  float n = -trax::floor(x);
  float y = x + n;
  NegativeGamma g{gammaOfOnePlus(y), {}};
  g.denominator.high = x;
  for (float k = 1.0f; k <= n; k += 1.0f)
    g.denominator.multiplyBy(x + k);
  return g;
}

// Stirling's series for x >= 8: (x - 1/2)(log x - 1) + log(2 pi)/2 - 1/2 +
// 1/(12x) - 1/(360x^3) + 1/(1260x^5) - 1/(1680x^7).
float lgammaLarge(float x) {
  float u = 1.0f / x, u2 = u * u;
  float series =
      u * (1.0f / 12.0f - u2 * (1.0f / 360.0f -
                                u2 * (1.0f / 1260.0f - u2 * (1.0f / 1680.0f))));
  return (x - 0.5f) * (trax::log(x) - 1.0f) + (0.418938547f + series);
}

// sin(pi x) for |x| < 2^23 (x reduced exactly to [-1/2, 1/2]).
float sinPi(float x) {
  float r = x - trax::round(x);
  float s = trax::sin(3.14159274f * r);
  float whole = trax::round(x);
  bool odd = trax::fmod(whole, 2.0f) != 0.0f;
  return odd ? -s : s;
}

float lgammaAndSign(float x, int *sign) {
  *sign = 1;
  if (isNaN(x))
    return x + x;
  float a = trax::fabs(x);
  if (a == floatInfinity)
    return floatInfinity;
  if (x == 0.0f) {
    *sign = (bitsOf(x) >> 31) ? -1 : 1;
    return floatInfinity;
  }
  if (x > 0.0f) {
    if (x < 0.5f)
      return lgammaOfOnePlus(x) - trax::log(x);
    if (x <= 3.5f)
      return lgammaOfOnePlus(x - 1.0f);
    if (x < 8.0f) {
      // lgamma(x) = log((x - 1) ... (x - n)) + lgamma(x - n), x - n <= 3.5.
      Wide product;
      float y = x;
      while (y > 3.5f) {
        y -= 1.0f;
        product.multiplyBy(y);
      }
      return logOfWide(product) + lgammaOfOnePlus(y - 1.0f);
    }
    return lgammaLarge(x);
  }
  // x < 0.
  if (a >= 0x1p23f || x == trax::floor(x))
    return floatInfinity; // a pole
  *sign = trax::fmod(trax::floor(x), 2.0f) != 0.0f ? -1 : 1;
  if (x > -0.5f)
    return lgammaOfOnePlus(x) - trax::log(a);
  if (x > -43.0f) {
    NegativeGamma g = gammaBelowMinusHalf(x);
    return trax::log(trax::fabs(g.numerator)) - logOfWide(g.denominator);
  }
  // Reflection: log(pi / |x sin(pi x)|) - lgamma(-x).
  float s = trax::fabs(sinPi(x));
  return (1.14472985f - trax::log(a * s)) - lgammaLarge(a);
}

} // namespace

TRAX_C_FUNCTION(float, erff, (float x)) {
  if (isNaN(x))
    return x + x;
  float a = trax::fabs(x);
  if (a < 1.0f)
    return erfSmallArgument(x);
  float r = a < 4.0f ? 1.0f - erfcLarge(a) : 1.0f; // erfc(4) < 2^-25
  return x < 0.0f ? -r : r;
}

TRAX_C_FUNCTION(float, erfcf, (float x)) { return erfcOf(x); }

TRAX_C_FUNCTION(float, tgammaf, (float x)) {
  if (isNaN(x))
    return x + x;
  if (x == 0.0f)
    return 1.0f / x; // +-inf, the sign of the zero
  if (x > 35.5f)
    return floatInfinity; // gamma(35.04) is FLT_MAX
  if (x >= 1.0f) {
    float y = x - trax::floor(x);
    Wide product;
    for (float k = x - 1.0f; k >= 1.0f; k -= 1.0f)
      product.multiplyBy(k); // (x - 1)(x - 2) ... (1 + y): exact factors
    return timesWide(gammaOfOnePlus(y), product);
  }
  if (x > 0.0f)
    return gammaOfOnePlus(x) / x;
  if (x == -floatInfinity || x == trax::floor(x))
    return __builtin_nanf(""); // a pole of either sign: invalid
  if (x > -0.5f)
    return gammaOfOnePlus(x) / x;
  if (x < -43.0f) {
    // |gamma(x)| < 2^-151: zero with the sign of gamma.
    return trax::fmod(trax::floor(x), 2.0f) != 0.0f ? -0.0f : 0.0f;
  }
  NegativeGamma g = gammaBelowMinusHalf(x);
  return dividedByWide(g.numerator, g.denominator);
}

TRAX_C_FUNCTION(float, lgammaf_r, (float x, int *sign)) {
  return lgammaAndSign(x, sign);
}
TRAX_C_FUNCTION(float, gammaf_r, (float x, int *sign)) {
  return lgammaAndSign(x, sign);
}
TRAX_C_FUNCTION(float, lgammaf, (float x)) {
  return lgammaAndSign(x, &signgam);
}
TRAX_C_FUNCTION(float, gammaf, (float x)) { return lgammaAndSign(x, &signgam); }
