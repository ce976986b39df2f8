// The runtime's fmaf (runtime/lib/fma.cpp), error and gamma functions
// (special.cpp), strtof (strtof.cpp) and the rest of C99's float <math.h>
// (cmath.cpp), built for the host under trax_c_* names, against references
// the host computes independently: fmaf exactly (bit for bit), strtof exactly,
// erf/erfc/tgamma/lgamma in ulp of the correctly rounded result against the
// host's double functions. The ulp sweeps visit every 521st bit pattern of the
// whole float range (8.2 million inputs per function); TRAX_MATH_EXHAUSTIVE=1
// visits all 2^32 (the figures in docs/runtime.md "Math").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

extern "C" {
float trax_c_fmaf(float, float, float);
float trax_c_erff(float);
float trax_c_erfcf(float);
float trax_c_tgammaf(float);
float trax_c_lgammaf(float);
float trax_c_lgammaf_r(float, int *);
float trax_c_strtof(const char *, char **);
float trax_c_remquof(float, float, int *);
float trax_c_scalblnf(float, long);
float trax_c_nanf(const char *);
float trax_c_significandf(float);
void trax_c_sincosf(float, float *, float *);
float trax_c_sinf(float);
float trax_c_cosf(float);
int trax_c___fpclassifyf(float);
int trax_c___isinff(float);
int trax_c___signbitf(float);
int trax_c___issignalingf(float);
}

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
bool sameFloat(float a, float b) {
  return bitsOf(a) == bitsOf(b) || (std::isnan(a) && std::isnan(b));
}

// --- fmaf ---

// a * b + c correctly rounded, computed in double without the host's fma: the
// product is exact in double, TwoSum gives the sum's exact error, and rounding
// the double sum to odd before rounding to float avoids double rounding.
float exactFma(float a, float b, float c) {
  double p = static_cast<double>(a) * b;
  double s = p + c;
  if (!std::isfinite(s) || !std::isfinite(p))
    return static_cast<float>(s);
  double t = s - p;
  double error = (p - (s - t)) + (c - t);
  if (s == 0.0 && error == 0.0) // exact zero: IEEE's sign rules, in float
    return static_cast<float>(p) == 0.0f ? static_cast<float>(p) + c
                                         : static_cast<float>(s);
  if (error != 0.0) {
    uint64_t u;
    std::memcpy(&u, &s, 8);
    if (!(u & 1))
      s = std::nextafter(s, error > 0 ? INFINITY : -INFINITY);
  }
  return static_cast<float>(s);
}

void expectFma(float a, float b, float c, long &failures) {
  float got = trax_c_fmaf(a, b, c);
  float want = std::fmaf(a, b, c); // the host C library's exact fmaf
  EXPECT_TRUE(sameFloat(want, exactFma(a, b, c)))
      << "reference disagreement " << a << " " << b << " " << c;
  if (!sameFloat(got, want) && failures++ < 10)
    ADD_FAILURE() << std::hexfloat << "fmaf(" << a << ", " << b << ", " << c
                  << ") = " << got << ", want " << want;
}

TEST(Fmaf, EdgeCasesExactly) {
  const float edges[] = {0.0f,
                         -0.0f,
                         floatOf(1),         // smallest subnormal
                         floatOf(0x7fffffu), // largest subnormal
                         floatOf(0x800000u), // smallest normal
                         floatOf(0x800001u),
                         0x1p-75f,
                         0x1p-63f,
                         0.5f,
                         1.0f,
                         floatOf(0x3f800001u),
                         floatOf(0x3f7fffffu),
                         1.5f,
                         3.0f,
                         0x1p63f,
                         0x1p64f,
                         floatOf(0x7f7fffffu), // FLT_MAX
                         floatOf(0x7f7ffffeu),
                         INFINITY,
                         NAN};
  long failures = 0;
  for (float a : edges)
    for (float b : edges)
      for (float c : edges)
        for (int signs = 0; signs < 8; ++signs)
          expectFma((signs & 1) ? -a : a, (signs & 2) ? -b : b,
                    (signs & 4) ? -c : c, failures);
  EXPECT_EQ(failures, 0);
  // Double rounding: 1 + 2^-11 + 2^-24 is a float halfway point; the tiny c
  // decides. (double)a * b + c rounds to the halfway point, then to even.
  float a = 1.0f + 0x1p-12f, c = 0x1p-80f;
  EXPECT_EQ(trax_c_fmaf(a, a, c), 1.0f + 0x1p-11f + 0x1p-23f);
  EXPECT_NE(static_cast<float>(static_cast<double>(a) * a + c),
            trax_c_fmaf(a, a, c));
  // Zero signs, cancellation, overflow, underflow.
  EXPECT_EQ(bitsOf(trax_c_fmaf(1.0f, -0.0f, -0.0f)), bitsOf(-0.0f));
  EXPECT_EQ(bitsOf(trax_c_fmaf(1.0f, 1.0f, -1.0f)), bitsOf(0.0f));
  EXPECT_EQ(trax_c_fmaf(0x1p100f, 0x1p100f, -INFINITY), -INFINITY);
  EXPECT_EQ(trax_c_fmaf(0x1p100f, 0x1p100f, 1.0f), INFINITY);
  EXPECT_TRUE(std::isnan(trax_c_fmaf(INFINITY, 0.0f, 1.0f)));
  EXPECT_EQ(bitsOf(trax_c_fmaf(0x1p-100f, -0x1p-100f, 0.0f)), bitsOf(-0.0f));
}

TEST(Fmaf, MillionsOfRandomCasesExactly) {
  std::mt19937_64 random(15);
  long failures = 0;
  auto withExponent = [&](uint64_t bits, int lo, int count) {
    return floatOf((static_cast<uint32_t>(bits) & 0x807fffffu) |
                   static_cast<uint32_t>(lo + random() % count) << 23);
  };
  for (int i = 0; i < 8000000; ++i) {
    float a = floatOf(random()), b = floatOf(random()), c = floatOf(random());
    switch (i % 4) {
    case 1: // c cancels most of the product
      c = -static_cast<float>(static_cast<double>(a) * b);
      c = floatOf(bitsOf(c) ^ (random() & 0xff));
      break;
    case 2: // operands of nearby exponents
      a = withExponent(random(), 96, 64);
      b = withExponent(random(), 96, 64);
      c = withExponent(random(), 64, 128);
      break;
    case 3: // subnormal products and sums
      a = withExponent(random(), 20, 50);
      b = withExponent(random(), 20, 50);
      c = floatOf(random() & 0x80ffffffu);
      break;
    }
    expectFma(a, b, c, failures);
  }
  EXPECT_EQ(failures, 0);
}

// --- erf, erfc, tgamma, lgamma ---

double ulpError(float result, double exact) {
  if (std::isnan(exact))
    return std::isnan(result) ? 0.0 : 1e9;
  if (std::isinf(exact))
    return result == static_cast<float>(exact) ? 0.0 : 1e9;
  float rounded = static_cast<float>(exact);
  if (std::isinf(rounded))
    return result == rounded ? 0.0 : 1e9;
  int exponent;
  std::frexp(static_cast<double>(
                 rounded == 0 ? std::numeric_limits<float>::min() : rounded),
             &exponent);
  double spacing = std::ldexp(1.0, std::max(exponent - 24, -149));
  return std::fabs(static_cast<double>(result) - exact) / spacing;
}

uint64_t sweepStride() {
  const char *all = std::getenv("TRAX_MATH_EXHAUSTIVE");
  return all && *all == '1' ? 1 : 521;
}

struct Worst {
  double error = 0;
  float input = 0;
  uint64_t inputs = 0;
  void see(double e, float x) {
    ++inputs;
    if (e > error) {
      error = e;
      input = x;
    }
  }
};

// Every stride-th float of either sign in [lo, hi]; `inUlp` says whether x's
// error is in ulp (the default) or, where the result is tiny beside the
// terms it is the difference of, absolute.
template <class F, class R, class Keep>
void sweep(const char *name, F f, R reference, Keep inUlp, double ulpBound,
           double absoluteBound = 0) {
  Worst ulp, absolute;
  uint64_t stride = sweepStride();
  for (uint64_t b = 0; b < (uint64_t{1} << 32); b += stride) {
    float x = floatOf(static_cast<uint32_t>(b));
    double exact = reference(static_cast<double>(x));
    float got = f(x);
    if (inUlp(x, exact))
      ulp.see(ulpError(got, exact), x);
    else
      absolute.see(std::fabs(got - exact), x);
  }
  std::printf("  %s: %llu inputs, max %.3f ulp at %.9g", name,
              static_cast<unsigned long long>(ulp.inputs), ulp.error,
              ulp.input);
  if (absolute.inputs)
    std::printf("; %llu more, max absolute error %.3g at %.9g",
                static_cast<unsigned long long>(absolute.inputs),
                absolute.error, absolute.input);
  std::printf("\n");
  EXPECT_LE(ulp.error, ulpBound) << name << " at " << ulp.input;
  EXPECT_LE(absolute.error, absoluteBound) << name << " at " << absolute.input;
}

auto everywhere = [](float, double) { return true; };

TEST(SpecialFunctions, ErfWholeRange) {
  sweep(
      "erff", trax_c_erff, [](double x) { return std::erf(x); }, everywhere,
      1.5);
  EXPECT_EQ(trax_c_erff(INFINITY), 1.0f);
  EXPECT_EQ(trax_c_erff(-INFINITY), -1.0f);
  EXPECT_EQ(bitsOf(trax_c_erff(-0.0f)), bitsOf(-0.0f));
  EXPECT_TRUE(std::isnan(trax_c_erff(NAN)));
}

TEST(SpecialFunctions, ErfcWholeRange) {
  sweep(
      "erfcf", trax_c_erfcf, [](double x) { return std::erfc(x); }, everywhere,
      4.5);
  EXPECT_EQ(trax_c_erfcf(INFINITY), 0.0f);
  EXPECT_EQ(trax_c_erfcf(-INFINITY), 2.0f);
  EXPECT_EQ(trax_c_erfcf(0.0f), 1.0f);
  EXPECT_GT(trax_c_erfcf(10.0f), 0.0f); // subnormal, not flushed
}

TEST(SpecialFunctions, TgammaWholeRange) {
  sweep(
      "tgammaf", trax_c_tgammaf, [](double x) { return std::tgamma(x); },
      everywhere, 3.0);
  EXPECT_EQ(trax_c_tgammaf(5.0f), 24.0f);
  EXPECT_EQ(trax_c_tgammaf(0.0f), INFINITY);
  EXPECT_EQ(trax_c_tgammaf(-0.0f), -INFINITY);
  EXPECT_TRUE(std::isnan(trax_c_tgammaf(-3.0f)));
  EXPECT_TRUE(std::isnan(trax_c_tgammaf(-INFINITY)));
  EXPECT_EQ(trax_c_tgammaf(36.0f), INFINITY);
}

// For x < 0 near the zeros of lgamma (between -2 and -10, where |lgamma| < 1
// comes from the difference of terms near log(n!)), the error is absolute.
TEST(SpecialFunctions, LgammaWholeRange) {
  auto ulpWhereNotNearNegativeZeros = [](float x, double exact) {
    return x > 0.0f || std::fabs(exact) >= 1.0 || !std::isfinite(exact);
  };
  sweep(
      "lgammaf", trax_c_lgammaf, [](double x) { return std::lgamma(x); },
      ulpWhereNotNearNegativeZeros, 3.0, 1.5e-6);
  int sign = 0;
  EXPECT_EQ(trax_c_lgammaf_r(1.0f, &sign), 0.0f);
  EXPECT_EQ(trax_c_lgammaf_r(2.0f, &sign), 0.0f);
  EXPECT_NEAR(trax_c_lgammaf_r(-2.5f, &sign), std::lgamma(-2.5), 2e-7);
  EXPECT_EQ(sign, -1);
  trax_c_lgammaf_r(-1.5f, &sign);
  EXPECT_EQ(sign, 1);
  EXPECT_EQ(trax_c_lgammaf_r(-4.0f, &sign), INFINITY);
  EXPECT_EQ(trax_c_lgammaf_r(0.0f, &sign), INFINITY);
  EXPECT_EQ(trax_c_lgammaf_r(-INFINITY, &sign), INFINITY);
  EXPECT_EQ(trax_c_lgammaf_r(1e37f, &sign), INFINITY);
}

// --- strtof ---

void expectParse(const char *text, float want, long consumed) {
  char *end = nullptr;
  float got = trax_c_strtof(text, &end);
  EXPECT_TRUE(sameFloat(got, want) && std::signbit(got) == std::signbit(want))
      << std::hexfloat << "strtof(\"" << text << "\") = " << got << ", want "
      << want;
  EXPECT_EQ(end - text, consumed) << "strtof(\"" << text << "\")";
}

// Against glibc's strtof (correctly rounded for decimal text) and its endptr.
void expectLikeHost(const char *text, long &failures) {
  char *end = nullptr, *hostEnd = nullptr;
  float got = trax_c_strtof(text, &end);
  float want = std::strtof(text, &hostEnd);
  if ((!sameFloat(got, want) || end != hostEnd) && failures++ < 10)
    ADD_FAILURE() << std::hexfloat << "strtof(\"" << text << "\") = " << got
                  << " (+" << (end - text) << "), want " << want << " (+"
                  << (hostEnd - text) << ")";
}

TEST(Strtof, SpecialTextAndEndPointer) {
  expectParse("inf", INFINITY, 3);
  expectParse("-INFINITY", -INFINITY, 9);
  expectParse("infinit", INFINITY, 3);
  expectParse("nan", NAN, 3);
  expectParse("NaN(12ab_c)", NAN, 11);
  expectParse("nan(", NAN, 3);
  expectParse("-0", -0.0f, 2);
  expectParse("  \t+1.5e3x", 1500.0f, 9);
  expectParse("1e", 1.0f, 1);
  expectParse("1e+", 1.0f, 1);
  expectParse(".5", 0.5f, 2);
  expectParse("5.", 5.0f, 2);
  expectParse(".", 0.0f, 0);
  expectParse("-", 0.0f, 0);
  expectParse("x1", 0.0f, 0);
  expectParse("0x", 0.0f, 1);
  expectParse("0xg", 0.0f, 1);
  expectParse("0x1p", 1.0f, 3);
  expectParse("0x1.8p1", 3.0f, 7);
  expectParse("0X1P-149", floatOf(1), 8);
  expectParse("0x1p-150", 0.0f, 8); // a tie: to even, 0
  // Just above the tie: the smallest subnormal. (glibc 2.36 gives 0 here.)
  expectParse("0x1.000001p-150", floatOf(1), 15);
  expectParse("0x1.ffffffp127", INFINITY, 14);
  expectParse("0x1.fffffe8p127", floatOf(0x7f7fffffu), 15);
  expectParse("3.40282356779733661637539395458142568447e38",
              floatOf(0x7f7fffffu), 43);
  expectParse("3.40282356779733661637539395458142568448e38", INFINITY, 43);
  expectParse("1e-99999999999", 0.0f, 14);
  expectParse("0e999999999999", 0.0f, 14);
  expectParse("1e39", INFINITY, 4);
  char *end = nullptr;
  EXPECT_EQ(trax_c_strtof("7", nullptr), 7.0f); // endptr may be null
  EXPECT_EQ(trax_c_strtof("", &end), 0.0f);
}

TEST(Strtof, HalfwayPointsAndRandomTextLikeTheHost) {
  std::mt19937_64 random(3);
  long failures = 0;
  char text[700];
  for (int i = 0; i < 1500000; ++i) {
    switch (i % 5) {
    case 0: { // a float printed with 1 to 12 digits
      float f = floatOf(random());
      std::snprintf(text, sizeof text, "%.*g",
                    static_cast<int>(random() % 12) + 1, f);
      break;
    }
    case 1: { // an exact halfway point, or just below or above it
      float f = std::fabs(floatOf(random()));
      if (!std::isfinite(f))
        continue;
      double middle =
          (static_cast<double>(f) + std::nextafter(f, INFINITY)) / 2;
      std::snprintf(text, sizeof text, "%.140e", middle); // exact
      std::string s(text);
      size_t e = s.find('e');
      std::string digits = s.substr(0, e);
      while (digits.back() == '0')
        digits.pop_back();
      if (random() % 3 == 1)
        digits += "00000000000000000000000000000000000001";
      else if (random() % 2 && digits.back() > '0' && digits.back() <= '9')
        --digits.back();
      std::snprintf(text, sizeof text, "%s%s", digits.c_str(),
                    s.substr(e).c_str());
      break;
    }
    case 2: { // many digits with an exponent
      int n = 0, count = static_cast<int>(random() % 40) + 1;
      for (int j = 0; j < count; ++j)
        text[n++] = static_cast<char>('0' + random() % 10);
      if (random() % 2) {
        text[n++] = '.';
        for (int j = static_cast<int>(random() % 20); j > 0; --j)
          text[n++] = static_cast<char>('0' + random() % 10);
      }
      std::snprintf(text + n, 20, "e%d", static_cast<int>(random() % 110) - 70);
      break;
    }
    case 3: { // a double in 17 digits (rounded from more bits than a float)
      uint64_t u = random();
      double d;
      std::memcpy(&d, &u, 8);
      if (!std::isfinite(d))
        continue;
      std::snprintf(text, sizeof text, "%.17g", d);
      break;
    }
    case 4: { // hexadecimal: the exact double, once rounded to float
      uint64_t u = random();
      double d;
      std::memcpy(&d, &u, 8);
      if (!std::isfinite(d))
        continue;
      std::snprintf(text, sizeof text, "%a", d);
      char *end = nullptr;
      float got = trax_c_strtof(text, &end);
      if (!sameFloat(got, static_cast<float>(d)) && failures++ < 10)
        ADD_FAILURE() << text << " gave " << got;
      continue;
    }
    }
    expectLikeHost(text, failures);
  }
  EXPECT_EQ(failures, 0);
}

// --- the rest ---

TEST(OtherFloatFunctions, AgreeWithTheHost) {
  std::mt19937_64 random(5);
  for (int i = 0; i < 200000; ++i) {
    float x = floatOf(random()), y = floatOf(random());
    if (i % 2)
      y = floatOf((bitsOf(x) & 0xff800000u) - (random() % 20 << 23) +
                  (random() & 0x7fffff));
    int q = 0, hostQ = 0;
    float r = trax_c_remquof(x, y, &q), hostR = std::remquo(x, y, &hostQ);
    ASSERT_TRUE(sameFloat(r, hostR)) << x << " " << y;
    if (!std::isnan(hostR))
      ASSERT_EQ(q % 8, hostQ % 8) << x << " " << y;
    int n = static_cast<int>(random() % 400) - 200;
    ASSERT_TRUE(sameFloat(trax_c_scalblnf(x, n), std::scalbln(x, n)));
    ASSERT_EQ(trax_c___fpclassifyf(x), std::fpclassify(x));
    if (std::isfinite(x) && x != 0.0f)
      ASSERT_EQ(trax_c_significandf(x), std::scalbn(x, -std::ilogb(x)));
  }
  float s = 0, c = 0;
  trax_c_sincosf(0.7f, &s, &c);
  EXPECT_EQ(s, trax_c_sinf(0.7f));
  EXPECT_EQ(c, trax_c_cosf(0.7f));
  EXPECT_EQ(trax_c_scalblnf(1.0f, 1L << 30), INFINITY);
  EXPECT_TRUE(std::isnan(trax_c_nanf("")));
  EXPECT_EQ(trax_c___isinff(-INFINITY), -1);
  EXPECT_EQ(trax_c___signbitf(-0.0f), 1);
  EXPECT_EQ(trax_c___issignalingf(floatOf(0x7f800001u)), 1);
  EXPECT_EQ(trax_c___issignalingf(NAN), 0);
}

} // namespace
