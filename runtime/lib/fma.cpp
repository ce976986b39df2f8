// fmaf: a * b + c rounded once (to nearest, ties to even), in 32- and 64-bit
// integer arithmetic, for TRaX code built without -mfma (std::fma and fmaf
// reach it through compiler/driver/MathCalls.cpp; with -mfma they are the
// fmadd instruction) and for --host builds. TRaX has no double, so the exact
// sum is built in a 64-bit integer window.
#include "CFunction.h"

#include "FloatBits.h"

namespace {

using namespace trax::floatbits;

using u32 = unsigned;
using u64 = unsigned long long;


int leadingZeros64(u64 x) { // x != 0
  u32 high = static_cast<u32>(x >> 32);
  return high ? __builtin_clz(high) : 32 + __builtin_clz(static_cast<u32>(x));
}

// x * 2^shift; bits shifted out to the right are ORed into bit 0 ("sticky"):
// enough to round correctly, since the rounding position is always at least
// two bits above a jammed bit.
u64 placeAt(u64 x, int shift) {
  if (shift >= 0)
    return x << shift;
  if (shift <= -64)
    return x != 0;
  return (x >> -shift) | ((x << (64 + shift)) != 0);
}

// A finite nonzero float as mantissa * 2^exponent, the mantissa's top bit at
// bit 23 (subnormals normalised).
struct Unpacked {
  u32 mantissa;
  int exponent;
};
Unpacked unpack(u32 bits) {
  u32 field = (bits >> 23) & 0xffu, fraction = bits & 0x7fffffu;
  if (field != 0)
    return {fraction | 0x800000u, static_cast<int>(field) - 150};
  int shift = __builtin_clz(fraction) - 8;
  return {fraction << shift, -149 - shift};
}

} // namespace

TRAX_C_FUNCTION(float, fmaf, (float a, float b, float c)) {
  u32 ua = bitsOf(a), ub = bitsOf(b), uc = bitsOf(c);
  u32 fieldA = (ua >> 23) & 0xffu, fieldB = (ub >> 23) & 0xffu,
      fieldC = (uc >> 23) & 0xffu;
  // An infinite or NaN product is exact in float, and so is its sum with c.
  if (fieldA == 0xffu || fieldB == 0xffu)
    return a * b + c;
  // A finite product (even one beyond FLT_MAX) plus an infinite or NaN c.
  if (fieldC == 0xffu)
    return c + c;
  u32 productSign = (ua ^ ub) >> 31, cSign = uc >> 31;
  if ((ua & 0x7fffffffu) == 0 || (ub & 0x7fffffffu) == 0)
    return floatOf(productSign << 31) + c; // an exact zero: IEEE's zero signs
  if ((uc & 0x7fffffffu) == 0)
    return a * b; // rounded once; keeps its sign when it underflows to 0

  Unpacked ma = unpack(ua), mb = unpack(ub), mc = unpack(uc);
  u64 product = static_cast<u64>(ma.mantissa) * mb.mantissa; // [2^46, 2^48)
  int productExponent = ma.exponent + mb.exponent;
  int productTop = productExponent + ((product >> 47) ? 47 : 46);
  int cTop = mc.exponent + 23;
  // The larger operand's top bit goes to bit 61 of the window: the sum cannot
  // overflow, the whole product fits when it is the larger (or when the two
  // are close enough to cancel), and otherwise the smaller is only sticky.
  int windowExponent = (productTop > cTop ? productTop : cTop) - 61;
  u64 p = placeAt(product, productExponent - windowExponent);
  u64 q = placeAt(mc.mantissa, mc.exponent - windowExponent);
  u64 sum;
  u32 sign;
  if (productSign == cSign) {
    sum = p + q;
    sign = cSign;
  } else if (p >= q) {
    sum = p - q;
    sign = productSign;
  } else {
    sum = q - p;
    sign = cSign;
  }
  if (sum == 0)
    return 0.0f; // exact cancellation is +0 when rounding to nearest

  int top = windowExponent + (63 - leadingZeros64(sum));
  int lsbExponent = top - 23 > -149 ? top - 23 : -149; // subnormal: 2^-149
  int drop = lsbExponent - windowExponent;
  u64 mantissa;
  if (drop <= 0) {
    mantissa = sum << -drop; // exact
  } else {
    mantissa = sum >> drop;
    u64 rest = sum & ((u64{1} << drop) - 1), half = u64{1} << (drop - 1);
    if (rest > half || (rest == half && (mantissa & 1)))
      ++mantissa; // may carry into the exponent, as the encoding allows
  }
  // mantissa < 2^23 (subnormal) or in [2^23, 2^24]: adding it to the
  // exponent field minus one encodes the float.
  u64 encoded = (static_cast<u64>(lsbExponent + 149) << 23) + mantissa;
  if (encoded >= 0x7f800000u)
    encoded = 0x7f800000u; // overflow: infinity
  return floatOf((sign << 31) | static_cast<u32>(encoded));
}
