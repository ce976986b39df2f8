#include "trax/sim/FloatOps.h"

#include <array>
#include <cmath>

namespace trax::sim {
namespace {

// x = mant * 2^exp exactly, mant an integer below 2^24 (denormals included); x
// finite > 0.
void split(uint32_t bits, uint64_t &mant, int &exp) {
  uint32_t e = (bits >> 23) & 0xff, m = bits & 0x7fffff;
  if (e == 0) {
    mant = m;
    exp = -149;
  } else {
    mant = m | 0x800000u;
    exp = static_cast<int>(e) - 150;
  }
}

// Is 1/sqrt(x) > mid, for x > 0 finite and mid > 0 finite (mid = M * 2^em)?
// Exactly: 1/sqrt(x) > mid  <=>  mid^2 * x < 1.
bool rsqrtAbove(uint32_t xBits, uint64_t M, int em) {
  uint64_t X;
  int ex;
  split(xBits, X, ex);
  unsigned __int128 prod =
      static_cast<unsigned __int128>(M) * M * X; // below 2^(26+26+24)
  int shift = -(2 * em + ex);                    // compare prod with 2^shift
  if (shift < 0)
    return false; // prod >= 1 > 2^shift... prod * 2^-shift >= 2 > 1
  if (shift >= 127)
    return true;
  return prod < (static_cast<unsigned __int128>(1) << shift);
}

// The midpoint between the positive normal float y and its successor, as M *
// 2^em.
void midAbove(uint32_t yBits, uint64_t &M, int &em) {
  uint64_t mant;
  int e;
  split(yBits, mant, e);
  M = 2 * mant + 1;
  em = e - 1;
}

struct Tables {
  std::array<float, 256> rcp; // 1 / (1 + (i + 0.5) / 256)
  std::array<float, 256>
      rsqrt; // [parity][128]: 1 / sqrt(m) at the interval midpoint
  Tables() {
    for (int i = 0; i < 256; ++i)
      rcp[i] = static_cast<float>(1.0 / (1.0 + (i + 0.5) / 256.0));
    for (int p = 0; p < 2; ++p)
      for (int i = 0; i < 128; ++i) {
        double m = (1.0 + (i + 0.5) / 128.0) * (p ? 2.0 : 1.0); // m in [1, 4)
        rsqrt[p * 128 + i] = static_cast<float>(1.0 / std::sqrt(m));
      }
  }
};
const Tables &tables() {
  static const Tables t;
  return t;
}

// Normalises positive finite non-zero x to m * 2^e with m in [1, 2) (bits of m
// returned).
uint32_t normalise(uint32_t bits, int &e) {
  uint32_t ex = (bits >> 23) & 0xff, m = bits & 0x7fffff;
  if (ex == 0) {
    int shift = __builtin_clz(m) - 8; // bring the leading one to bit 23
    m <<= shift;
    e = -126 - shift;
    return (m & 0x7fffff) | 0x3f800000u;
  }
  e = static_cast<int>(ex) - 127;
  return m | 0x3f800000u;
}

} // namespace

uint32_t fdivCorrect(uint32_t a, uint32_t b) {
  return canonical(asFloat(a) / asFloat(b));
}
uint32_t frcpCorrect(uint32_t a) { return canonical(1.0f / asFloat(a)); }
uint32_t fsqrtCorrect(uint32_t a) { return canonical(std::sqrt(asFloat(a))); }

uint32_t frsqrtCorrect(uint32_t a) {
  float x = asFloat(a);
  if (x != x || (x < 0.0f))
    return CanonicalNaN;
  if (x == 0.0f)
    return (a & 0x80000000u) | 0x7f800000u; // rsqrt(+-0) = +-inf
  if (std::isinf(x))
    return 0;
  // The double result is within a few double ulps; the float rounding of it can
  // be wrong only when 1/sqrt(x) lies very close to a midpoint between floats,
  // so check the two neighbouring midpoints exactly (no midpoint is ever hit
  // exactly: m^2 x = 1 needs an odd 25-bit m to square into a power of two).
  uint32_t y = std::bit_cast<uint32_t>(
      static_cast<float>(1.0 / std::sqrt(static_cast<double>(x))));
  uint64_t M;
  int em;
  midAbove(y, M, em);
  if (rsqrtAbove(a, M, em))
    return y + 1;
  midAbove(y - 1, M, em);
  if (!rsqrtAbove(a, M, em))
    return y - 1;
  return y;
}

uint32_t fmaddOp(uint32_t a, uint32_t b, uint32_t c) {
  return canonical(std::fma(asFloat(a), asFloat(b), asFloat(c)));
}
uint32_t fmsubOp(uint32_t a, uint32_t b, uint32_t c) {
  return canonical(std::fma(asFloat(a), asFloat(b), -asFloat(c)));
}
uint32_t fnmaddOp(uint32_t a, uint32_t b, uint32_t c) {
  return canonical(std::fma(-asFloat(a), asFloat(b), -asFloat(c)));
}
uint32_t fnmsubOp(uint32_t a, uint32_t b, uint32_t c) {
  return canonical(std::fma(-asFloat(a), asFloat(b), asFloat(c)));
}

uint32_t frcpApprox(uint32_t a) {
  uint32_t sign = a & 0x80000000u, mag = a & 0x7fffffffu;
  if (mag > 0x7f800000u)
    return CanonicalNaN;
  if (mag == 0x7f800000u)
    return sign;
  if (mag == 0)
    return sign | 0x7f800000u;
  int e;
  uint32_t mBits = normalise(mag, e);
  float m = asFloat(mBits); // [1, 2)
  float y =
      tables().rcp[(mBits >> 15) & 0xff]; // seed from the top 8 fraction bits
  y = y * (2.0f - m * y);                 // one Newton-Raphson step, binary32
  return sign | std::bit_cast<uint32_t>(std::ldexp(y, -e));
}

uint32_t frsqrtApprox(uint32_t a) {
  float x = asFloat(a);
  if (x != x || x < 0.0f)
    return CanonicalNaN;
  if (x == 0.0f)
    return (a & 0x80000000u) | 0x7f800000u;
  if (std::isinf(x))
    return 0;
  int e;
  uint32_t mBits = normalise(a, e);
  int parity =
      e & 1; // x = m * 2^e = (m * 2^parity) * 2^(e - parity), e - parity even
  float m = asFloat(mBits) * (parity ? 2.0f : 1.0f); // [1, 4), exact
  float y = tables().rsqrt[parity * 128 + ((mBits >> 16) & 0x7f)];
  y = y * (1.5f - 0.5f * m * y * y); // one Newton-Raphson step, binary32
  return std::bit_cast<uint32_t>(std::ldexp(y, -(e - parity) / 2));
}

uint32_t fdivApprox(uint32_t a, uint32_t b) {
  return canonical(asFloat(a) * asFloat(frcpApprox(b)));
}

} // namespace trax::sim
