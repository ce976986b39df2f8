// Correct rounding of the special functions, exhaustively where it matters, and
// the measured error bound of the approximate mode (docs/isa.md "Approximate
// mode").
#include "trax/sim/FloatOps.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>

namespace trax::sim {
namespace {

// Is the float y (positive normal) the correctly rounded 1/sqrt(x)? Exact
// check, written independently of the implementation: with long double products
// of integers scaled by powers of two (all exact in 128-bit integers), lo^2 * x
// < 1 < hi^2 * x for the midpoints lo, hi around y.
bool isRoundedRsqrt(uint32_t xBits, uint32_t yBits) {
  auto parts = [](uint32_t b, unsigned __int128 &m, int &e) {
    uint32_t ex = (b >> 23) & 0xff;
    m = ex ? ((b & 0x7fffff) | 0x800000) : (b & 0x7fffff);
    e = ex ? int(ex) - 150 : -149;
  };
  unsigned __int128 X, Y;
  int ex, ey;
  parts(xBits, X, ex);
  parts(yBits, Y, ey);
  // midpoints (2Y -+ 1) * 2^(ey - 1); square times x compared with 1
  auto cmpOne = [&](unsigned __int128 M) { // sign of M^2 X 2^(2(ey-1)+ex) - 1
    unsigned __int128 p = M * M * X;
    int s = 2 * (ey - 1) + ex;
    if (s >= 0)
      return 1;
    int sh = -s;
    if (sh >= 127)
      return -1;
    unsigned __int128 one = static_cast<unsigned __int128>(1) << sh;
    return p < one ? -1 : p > one ? 1 : 0;
  };
  // The lower midpoint of a power of two is closer (the float below has a
  // smaller ulp).
  unsigned __int128 lo = (Y & 0x7fffff) == 0 ? 4 * Y - 1 : 2 * Y - 1;
  int loShift = (Y & 0x7fffff) == 0 ? 1 : 0;
  bool below;
  if (loShift) { // compare (4Y-1)^2 X 2^(2(ey-2)+ex) with 1
    unsigned __int128 p = lo * lo * X;
    int sh = -(2 * (ey - 2) + ex);
    below =
        sh >= 127 || (sh > 0 && p < (static_cast<unsigned __int128>(1) << sh));
  } else {
    below = cmpOne(lo) < 0;
  }
  return below && cmpOne(2 * Y + 1) > 0;
}

TEST(SpecialFunctions,
     RsqrtCorrectlyRoundedForAllMantissasBothExponentParities) {
  uint64_t wrong = 0;
  for (uint32_t exp :
       {127u, 128u}) // [1, 2) and [2, 4): every mantissa, both parities
    for (uint32_t m = 0; m < (1u << 23); ++m) {
      uint32_t x = exp << 23 | m;
      if (!isRoundedRsqrt(x, frsqrtCorrect(x)))
        ++wrong;
    }
  EXPECT_EQ(wrong, 0u);
}

TEST(SpecialFunctions, RsqrtCorrectlyRoundedAtExtremesAndDenormals) {
  uint64_t wrong = 0;
  for (uint32_t m = 1; m < (1u << 23); m += 7) // denormals
    wrong += !isRoundedRsqrt(m, frsqrtCorrect(m));
  for (uint32_t e : {1u, 2u, 253u, 254u})
    for (uint32_t m = 0; m < (1u << 23); m += 5)
      wrong += !isRoundedRsqrt(e << 23 | m, frsqrtCorrect(e << 23 | m));
  EXPECT_EQ(wrong, 0u);
}

TEST(SpecialFunctions, DivSqrtRcpMatchCorrectlyRoundedDouble) {
  // double has more than 2 x 24 + 2 bits, so rounding a double quotient/root to
  // float is correctly rounded: an independent reference.
  uint32_t state = 12345;
  for (int k = 0; k < 2000000; ++k) {
    state = state * 1664525u + 1013904223u;
    uint32_t a = state;
    state = state * 1664525u + 1013904223u;
    uint32_t b = state;
    float fa = std::bit_cast<float>(a), fb = std::bit_cast<float>(b);
    if (std::isnan(fa) || std::isnan(fb))
      continue;
    float q = static_cast<float>(double(fa) / double(fb));
    ASSERT_EQ(fdivCorrect(a, b),
              std::isnan(q) ? CanonicalNaN : std::bit_cast<uint32_t>(q));
    float r = static_cast<float>(1.0 / double(fa));
    ASSERT_EQ(frcpCorrect(a), std::bit_cast<uint32_t>(r));
    if (fa >= 0) {
      float s = static_cast<float>(std::sqrt(double(fa)));
      ASSERT_EQ(fsqrtCorrect(a), std::bit_cast<uint32_t>(s));
    }
  }
}

// ulp distance between two finite floats of the same sign.
int64_t ulps(uint32_t a, uint32_t b) {
  return std::llabs(int64_t(a) - int64_t(b));
}

// The bounds written in docs/isa.md "Approximate mode"; measured exhaustively
// here.
constexpr int64_t FrcpaMaxUlp = 64, FrsqrtaMaxUlp = 97, FdivaMaxUlp = 65;

TEST(SpecialFunctions, ApproximateReciprocalErrorBoundExhaustive) {
  int64_t worst = 0;
  for (uint32_t e :
       {1u, 127u,
        200u}) // the error depends on the mantissa only (normal results)
    for (uint32_t m = 0; m < (1u << 23); ++m) {
      uint32_t x = e << 23 | m;
      worst = std::max(worst, ulps(frcpApprox(x), frcpCorrect(x)));
    }
  std::printf("frcpa: max error %lld ulp\n", static_cast<long long>(worst));
  EXPECT_LE(worst, FrcpaMaxUlp);
}

TEST(SpecialFunctions, ApproximateRsqrtErrorBoundExhaustive) {
  int64_t worst = 0;
  for (uint32_t e : {1u, 2u, 127u, 128u, 253u, 254u})
    for (uint32_t m = 0; m < (1u << 23); ++m) {
      uint32_t x = e << 23 | m;
      worst = std::max(worst, ulps(frsqrtApprox(x), frsqrtCorrect(x)));
    }
  for (uint32_t m = 1; m < (1u << 23); ++m) // denormal inputs
    worst = std::max(worst, ulps(frsqrtApprox(m), frsqrtCorrect(m)));
  std::printf("frsqrta: max error %lld ulp\n", static_cast<long long>(worst));
  EXPECT_LE(worst, FrsqrtaMaxUlp);
}

TEST(SpecialFunctions, ApproximateDivideErrorBound) {
  int64_t worst = 0;
  // Every divisor mantissa against a spread of dividend mantissas.
  for (uint32_t nm :
       {0u, 0x2aaaaau, 0x555555u, 0x7fffffu, 0x123456u, 0x654321u})
    for (uint32_t m = 0; m < (1u << 23); ++m) {
      uint32_t a = 127u << 23 | nm, b = 127u << 23 | m;
      worst = std::max(worst, ulps(fdivApprox(a, b), fdivCorrect(a, b)));
    }
  std::printf("fdiva: max error %lld ulp (measured)\n",
              static_cast<long long>(worst));
  EXPECT_LE(worst, FdivaMaxUlp);
}

} // namespace
} // namespace trax::sim
