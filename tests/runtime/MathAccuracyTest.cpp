// The runtime's single-precision math (runtime/lib/math.cpp, the same source
// TRaX programs get as bitcode) against host double, in ulp of the correctly
// rounded result. The bounds are the ones documented in docs/runtime.md; each
// test also prints the measured maximum.
#include "trax/math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>

namespace {

uint32_t bitsOf(float x) {
  uint32_t b;
  std::memcpy(&b, &x, 4);
  return b;
}
float floatOf(uint32_t b) {
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}

// The distance from `result` to the exact value `exact`, in units of the float
// spacing at `exact` (the spacing of the binade of the correctly rounded
// result).
double ulpError(float result, double exact) {
  if (std::isnan(exact))
    return std::isnan(result) ? 0.0 : 1e9;
  if (std::isinf(exact))
    return result == static_cast<float>(exact) ? 0.0 : 1e9;
  float rounded = static_cast<float>(exact);
  if (std::isinf(rounded)) // exact is beyond FLT_MAX but rounds to inf
    return result == rounded ? 0.0 : 1e9;
  int exponent;
  std::frexp(static_cast<double>(
                 rounded == 0 ? std::numeric_limits<float>::min() : rounded),
             &exponent);
  double spacing = std::ldexp(1.0, std::max(exponent - 24, -149));
  return std::fabs(static_cast<double>(result) - exact) / spacing;
}

struct Measured {
  double maxUlp = 0;
  float worstInput = 0;
};

// About `samples` floats spread evenly over the bit patterns of [lo, hi] (and
// of [-hi, -lo] when lo < 0, the range then being [lo, hi] = [-a, a]).
template <class F, class R>
Measured measure(float lo, float hi, uint32_t samples, F f, R reference) {
  Measured m;
  auto visit = [&](float x) {
    double e = ulpError(f(x), reference(static_cast<double>(x)));
    if (e > m.maxUlp) {
      m.maxUlp = e;
      m.worstInput = x;
    }
  };
  auto sweep = [&](float a, float b, float sign) { // 0 <= a <= b
    uint64_t first = bitsOf(a), last = bitsOf(b);
    uint64_t step = std::max<uint64_t>(1, (last - first) / samples);
    for (uint64_t bits = first; bits <= last; bits += step)
      visit(sign * floatOf(static_cast<uint32_t>(bits)));
    visit(sign * b);
  };
  if (lo < 0) {
    sweep(0.0f, hi, 1.0f);
    sweep(0.0f, -lo, -1.0f);
  } else {
    sweep(lo, hi, 1.0f);
  }
  return m;
}

#define EXPECT_ULP(measured, bound)                                            \
  do {                                                                         \
    Measured m_ = (measured);                                                  \
    std::printf("  max error %.3f ulp at %.9g\n", m_.maxUlp, m_.worstInput);   \
    EXPECT_LE(m_.maxUlp, bound) << "worst input " << m_.worstInput;            \
  } while (0)

constexpr double SIN_COS_ULP = 2.0, SIN_COS_FAR_ULP = 2.0, TAN_ULP = 3.5;
constexpr uint32_t fine = 300000; // samples per sign

// Near the multiples of pi/2 the result is tiny and the reduction's error (pi/2
// to 60 bits) shows in ulp; the bounds hold on |x| <= 100 and, looser, up to
// 6000.
TEST(MathAccuracy, Sin) {
  EXPECT_ULP(measure(-100.0f, 100.0f, fine, trax::sin,
                     [](double x) { return std::sin(x); }),
             SIN_COS_ULP);
  EXPECT_ULP(measure(-6000.0f, 6000.0f, fine, trax::sin,
                     [](double x) { return std::sin(x); }),
             SIN_COS_FAR_ULP);
}
TEST(MathAccuracy, Cos) {
  EXPECT_ULP(measure(-100.0f, 100.0f, fine, trax::cos,
                     [](double x) { return std::cos(x); }),
             SIN_COS_ULP);
  EXPECT_ULP(measure(-6000.0f, 6000.0f, fine, trax::cos,
                     [](double x) { return std::cos(x); }),
             SIN_COS_FAR_ULP);
}
TEST(MathAccuracy, Tan) {
  EXPECT_ULP(measure(-100.0f, 100.0f, fine, trax::tan,
                     [](double x) { return std::tan(x); }),
             TAN_ULP);
}
TEST(MathAccuracy, Atan) {
  EXPECT_ULP(measure(-1e30f, 1e30f, fine, trax::atan,
                     [](double x) { return std::atan(x); }),
             3.0);
}
TEST(MathAccuracy, Atan2) {
  Measured m;
  for (float y = -10.0f; y <= 10.0f; y += 0.0371f)
    for (float x = -10.0f; x <= 10.0f; x += 0.0413f) {
      double e =
          ulpError(trax::atan2(y, x), std::atan2(static_cast<double>(y), x));
      if (e > m.maxUlp)
        m = {e, y};
    }
  EXPECT_ULP(m, 3.5);
  EXPECT_EQ(trax::atan2(0.0f, -1.0f), trax::pi);
  EXPECT_EQ(trax::atan2(-0.0f, 1.0f), -0.0f);
  EXPECT_TRUE(std::isnan(trax::atan2(NAN, 1.0f)));
}
TEST(MathAccuracy, AsinAcos) {
  EXPECT_ULP(measure(-1.0f, 1.0f, fine, trax::asin,
                     [](double x) { return std::asin(x); }),
             4.0);
  EXPECT_ULP(measure(-1.0f, 1.0f, fine, trax::acos,
                     [](double x) { return std::acos(x); }),
             4.0);
}
TEST(MathAccuracy, Exp) {
  EXPECT_ULP(measure(-103.0f, 88.7f, fine, trax::exp,
                     [](double x) { return std::exp(x); }),
             1.5);
  EXPECT_EQ(trax::exp(0.0f), 1.0f);
  EXPECT_EQ(trax::exp(100.0f), INFINITY);
  EXPECT_EQ(trax::exp(-200.0f), 0.0f);
}
TEST(MathAccuracy, Exp2) {
  EXPECT_ULP(measure(-149.0f, 127.9f, fine, trax::exp2,
                     [](double x) { return std::exp2(x); }),
             2.0);
}
TEST(MathAccuracy, Log) {
  EXPECT_ULP(measure(1e-45f, 3e38f, fine, trax::log,
                     [](double x) { return std::log(x); }),
             1.5);
  EXPECT_EQ(trax::log(1.0f), 0.0f);
  EXPECT_EQ(trax::log(0.0f), -INFINITY);
  EXPECT_TRUE(std::isnan(trax::log(-1.0f)));
}
TEST(MathAccuracy, Log2Log10) {
  EXPECT_ULP(measure(1e-45f, 3e38f, fine, trax::log2,
                     [](double x) { return std::log2(x); }),
             2.0);
  EXPECT_ULP(measure(1e-45f, 3e38f, fine, trax::log10,
                     [](double x) { return std::log10(x); }),
             2.5);
}
TEST(MathAccuracy, Pow) {
  // pow = exp2(y * log2 x) in float: the product's rounding grows with |y log2
  // x|, so the bound is 2 + 1.5 |y log2 x| ulp (docs/runtime.md). Shading uses
  // small bases and exponents up to a few hundred (Phong).
  double worstExcess = -1e9;
  float worstX = 0, worstY = 0;
  for (float x = 0.001f; x <= 4.0f; x *= 1.0137f)
    for (float y = -30.0f; y <= 200.0f; y += 0.737f) {
      double exact = std::pow(static_cast<double>(x), static_cast<double>(y));
      if (exact < 1e-30 || exact > 1e30)
        continue;
      double e = ulpError(trax::pow(x, y), exact);
      double bound =
          2.0 + 1.5 * std::fabs(y * std::log2(static_cast<double>(x)));
      if (e - bound > worstExcess) {
        worstExcess = e - bound;
        worstX = x;
        worstY = y;
      }
    }
  std::printf("  error - bound at most %.3f ulp (x %.9g, y %.9g)\n",
              worstExcess, worstX, worstY);
  EXPECT_LE(worstExcess, 0.0);
  EXPECT_EQ(trax::pow(-2.0f, 3.0f), -8.0f);
  EXPECT_EQ(trax::pow(2.0f, 10.0f), 1024.0f);
  EXPECT_TRUE(std::isnan(trax::pow(-2.0f, 0.5f)));
  EXPECT_EQ(trax::pow(0.0f, -1.0f), INFINITY);
}
TEST(MathAccuracy, RoundingIsExact) {
  Measured m = measure(-1e9f, 1e9f, fine, trax::floor,
                       [](double x) { return std::floor(x); });
  EXPECT_EQ(m.maxUlp, 0.0);
  m = measure(-1e9f, 1e9f, fine, trax::ceil,
              [](double x) { return std::ceil(x); });
  EXPECT_EQ(m.maxUlp, 0.0);
  m = measure(-1e9f, 1e9f, fine, trax::trunc,
              [](double x) { return std::trunc(x); });
  EXPECT_EQ(m.maxUlp, 0.0);
  m = measure(-1e9f, 1e9f, fine, trax::round,
              [](double x) { return std::round(x); });
  EXPECT_EQ(m.maxUlp, 0.0);
  EXPECT_EQ(trax::floor(-0.5f), -1.0f);
  EXPECT_EQ(trax::round(2.5f), 3.0f);
  EXPECT_EQ(trax::round(-2.5f), -3.0f);
}
TEST(MathAccuracy, FmodIsExact) {
  for (float x = -50.0f; x <= 50.0f; x += 0.173f)
    for (float y : {0.3f, 1.0f, 2.5f, -7.0f, 1e-3f})
      EXPECT_EQ(trax::fmod(x, y), std::fmod(x, y)) << x << " mod " << y;
  EXPECT_TRUE(std::isnan(trax::fmod(1.0f, 0.0f)));
}
TEST(MathAccuracy, SingleInstructionFunctions) {
  for (float x : {0.0f, 1e-40f, 0.5f, 2.0f, 1e30f})
    EXPECT_EQ(trax::sqrt(x), std::sqrt(x));
  EXPECT_EQ(trax::fabs(-3.0f), 3.0f);
  EXPECT_EQ(trax::fmin(1.0f, NAN), 1.0f);
  EXPECT_EQ(trax::fmax(NAN, 2.0f), 2.0f);
  EXPECT_EQ(trax::clamp(5.0f, 0.0f, 1.0f), 1.0f);
}

} // namespace
