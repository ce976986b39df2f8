// Binary32 semantics of the TRaX FP instructions that the host's IEEE
// arithmetic does not give directly: the canonical NaN, minNum/maxNum,
// saturating conversions, and the special functions (correctly rounded and
// approximate). docs/isa.md "Floating point".
#pragma once

#include <bit>
#include <cstdint>

namespace trax::sim {

inline constexpr uint32_t CanonicalNaN = 0x7fc00000u;

inline float asFloat(uint32_t bits) { return std::bit_cast<float>(bits); }
// Every arithmetic NaN result becomes the canonical quiet NaN (x86 would give
// 0xffc00000 or propagate a payload).
inline uint32_t canonical(float f) {
  if (__builtin_expect(
          f != f, 0)) // rare: a predicted branch is cheaper than a cmov chain
    return CanonicalNaN;
  return std::bit_cast<uint32_t>(f);
}

inline uint32_t fminNum(uint32_t a, uint32_t b) {
  float x = asFloat(a), y = asFloat(b);
  if (x != x)
    return y != y ? CanonicalNaN : b;
  if (y != y)
    return a;
  if (x < y)
    return a;
  if (y < x)
    return b;
  return a | b; // equal: only +0/-0 differ, and -0 is the smaller
}

inline uint32_t fmaxNum(uint32_t a, uint32_t b) {
  float x = asFloat(a), y = asFloat(b);
  if (x != x)
    return y != y ? CanonicalNaN : b;
  if (y != y)
    return a;
  if (x > y)
    return a;
  if (y > x)
    return b;
  return a & b;
}

inline uint32_t fcvtWS(uint32_t a) {
  float f = asFloat(a);
  if (f != f)
    return 0;
  if (f >= 2147483648.0f)
    return 0x7fffffffu;
  if (f < -2147483648.0f)
    return 0x80000000u;
  return static_cast<uint32_t>(static_cast<int32_t>(f));
}

inline uint32_t fcvtWUS(uint32_t a) {
  float f = asFloat(a);
  if (f != f || f <= -1.0f || f < 0.0f)
    return 0;
  if (f >= 4294967296.0f)
    return 0xffffffffu;
  return static_cast<uint32_t>(f);
}

// Correctly rounded (ties to even) for every input.
uint32_t fdivCorrect(uint32_t a, uint32_t b);
uint32_t frcpCorrect(uint32_t a);
uint32_t fsqrtCorrect(uint32_t a);
uint32_t frsqrtCorrect(uint32_t a);
// Fused multiply-add family: one rounding.
uint32_t fmaddOp(uint32_t a, uint32_t b, uint32_t c);
uint32_t fmsubOp(uint32_t a, uint32_t b, uint32_t c);
uint32_t fnmaddOp(uint32_t a, uint32_t b, uint32_t c);
uint32_t fnmsubOp(uint32_t a, uint32_t b, uint32_t c);
// The approximate mode (docs/isa.md "Approximate mode"): table seed + one
// Newton step.
uint32_t frcpApprox(uint32_t a);
uint32_t frsqrtApprox(uint32_t a);
uint32_t fdivApprox(uint32_t a, uint32_t b);

} // namespace trax::sim
