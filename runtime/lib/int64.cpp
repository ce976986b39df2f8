// The 64-bit integer helpers the backend calls (docs/backend.md: TRaX has
// 32-bit registers; variable 64-bit shifts and 64-bit division are library
// calls). Written with 32-bit halves and shifts by constants only, which the
// backend expands inline, so that none of them calls itself.
#include <stdint.h>

namespace {

struct Halves {
  uint32_t lo, hi;
};
inline Halves split(uint64_t v) {
  return {static_cast<uint32_t>(v), static_cast<uint32_t>(v >> 32)};
}
inline uint64_t join(uint32_t lo, uint32_t hi) {
  return (static_cast<uint64_t>(hi) << 32) | lo;
}

// Restoring division, one quotient bit per step (shifts by one only).
uint64_t divideUnsigned(uint64_t n, uint64_t d, uint64_t *remainder) {
  uint64_t q = 0, r = 0;
  for (int i = 0; i < 64; ++i) {
    r = (r << 1) | (n >> 63);
    n <<= 1;
    q <<= 1;
    if (r >= d) {
      r -= d;
      q |= 1;
    }
  }
  if (remainder)
    *remainder = r;
  return q;
}

// Division by zero stops the run like the 32-bit divide's fault: a jump to address 0, outside
// .text, which trax-sim reports with the thread and pc (the backend has no trap instruction
// for llvm.trap yet, and a volatile pointer keeps the optimiser from reasoning it away).
[[noreturn]] void divisionByZero() {
  void (*volatile nowhere)() = nullptr;
  nowhere();
  __builtin_unreachable();
}

} // namespace

extern "C" {

int64_t __ashldi3(int64_t value, int shift) {
  Halves h = split(static_cast<uint64_t>(value));
  shift &= 63;
  if (shift == 0)
    return value;
  if (shift >= 32)
    return static_cast<int64_t>(join(0, h.lo << (shift - 32)));
  return static_cast<int64_t>(
      join(h.lo << shift, (h.hi << shift) | (h.lo >> (32 - shift))));
}

uint64_t __lshrdi3(uint64_t value, int shift) {
  Halves h = split(value);
  shift &= 63;
  if (shift == 0)
    return value;
  if (shift >= 32)
    return join(h.hi >> (shift - 32), 0);
  return join((h.lo >> shift) | (h.hi << (32 - shift)), h.hi >> shift);
}

int64_t __ashrdi3(int64_t value, int shift) {
  Halves h = split(static_cast<uint64_t>(value));
  int32_t hi = static_cast<int32_t>(h.hi);
  shift &= 63;
  if (shift == 0)
    return value;
  if (shift >= 32)
    return static_cast<int64_t>(join(static_cast<uint32_t>(hi >> (shift - 32)),
                                     static_cast<uint32_t>(hi >> 31)));
  return static_cast<int64_t>(join((h.lo >> shift) | (h.hi << (32 - shift)),
                                   static_cast<uint32_t>(hi >> shift)));
}

uint64_t __udivdi3(uint64_t n, uint64_t d) {
  if (d == 0)
    divisionByZero(); // as 32-bit division: a fault, never a silent value
  return divideUnsigned(n, d, nullptr);
}

uint64_t __umoddi3(uint64_t n, uint64_t d) {
  if (d == 0)
    divisionByZero();
  uint64_t r;
  divideUnsigned(n, d, &r);
  return r;
}

int64_t __divdi3(int64_t n, int64_t d) {
  if (d == 0)
    divisionByZero();
  bool negative = (n < 0) != (d < 0);
  uint64_t un = n < 0 ? 0 - static_cast<uint64_t>(n) : static_cast<uint64_t>(n);
  uint64_t ud = d < 0 ? 0 - static_cast<uint64_t>(d) : static_cast<uint64_t>(d);
  uint64_t q = divideUnsigned(un, ud, nullptr);
  return static_cast<int64_t>(negative ? 0 - q : q);
}

int64_t __moddi3(int64_t n, int64_t d) {
  if (d == 0)
    divisionByZero();
  uint64_t un = n < 0 ? 0 - static_cast<uint64_t>(n) : static_cast<uint64_t>(n);
  uint64_t ud = d < 0 ? 0 - static_cast<uint64_t>(d) : static_cast<uint64_t>(d);
  uint64_t r;
  divideUnsigned(un, ud, &r);
  return static_cast<int64_t>(n < 0 ? 0 - r
                                    : r); // the sign of the dividend, as C
}

int64_t __muldi3(int64_t a, int64_t b) {
  Halves x = split(static_cast<uint64_t>(a)),
         y = split(static_cast<uint64_t>(b));
  uint64_t low =
      static_cast<uint64_t>(x.lo) * y.lo; // the backend uses mul/mulhu
  uint32_t hi = split(low).hi + x.lo * y.hi + x.hi * y.lo;
  return static_cast<int64_t>(join(split(low).lo, hi));
}

} // extern "C"

// Float <-> 64-bit integer conversions (the backend's libcalls for fptosi,
// fptoui, sitofp and uitofp on i64). Float to integer truncates and saturates
// like TRaX's 32-bit conversions (NaN gives 0); integer to float rounds to
// nearest, ties to even, as the hardware conversion does.
namespace {
uint64_t floatMagnitudeToUnsigned(uint32_t bits, uint64_t limit) {
  int exponent = static_cast<int>((bits >> 23) & 0xff) - 127;
  if (exponent < 0)
    return 0;
  if (exponent >= 64 || (limit >> exponent) == 0)
    return limit;
  uint64_t mantissa = (bits & 0x7fffffu) | 0x800000u;
  uint64_t value = exponent >= 23 ? mantissa << (exponent - 23)
                                  : mantissa >> (23 - exponent);
  return value > limit ? limit : value;
}

float unsignedToFloat(uint64_t v) {
  if (v == 0)
    return 0.0f;
  int top = 63 - __builtin_clzll(v);
  if (top < 24)
    return static_cast<float>(static_cast<uint32_t>(v));
  int drop = top - 23;
  uint64_t kept = v >> drop;
  uint64_t rest = v & ((uint64_t(1) << drop) - 1);
  uint64_t half = uint64_t(1) << (drop - 1);
  if (rest > half || (rest == half && (kept & 1)))
    ++kept; // may carry to 2^24: still exact below
  uint32_t exponent = static_cast<uint32_t>(drop + 23 + 127);
  if (kept == (uint64_t(1) << 24)) {
    kept >>= 1;
    ++exponent;
  }
  return __builtin_bit_cast(float, (exponent << 23) |
                                       (static_cast<uint32_t>(kept) & 0x7fffffu));
}
} // namespace

extern "C" {
int64_t __fixsfdi(float a) {
  uint32_t bits = __builtin_bit_cast(uint32_t, a);
  if ((bits & 0x7fffffffu) > 0x7f800000u)
    return 0; // NaN
  if (bits >> 31)
    return -static_cast<int64_t>(
        floatMagnitudeToUnsigned(bits, uint64_t(1) << 63) - 1) - 1;
  return static_cast<int64_t>(
      floatMagnitudeToUnsigned(bits, (uint64_t(1) << 63) - 1));
}
uint64_t __fixunssfdi(float a) {
  uint32_t bits = __builtin_bit_cast(uint32_t, a);
  if ((bits & 0x7fffffffu) > 0x7f800000u || (bits >> 31))
    return 0; // NaN, negative
  return floatMagnitudeToUnsigned(bits, ~uint64_t(0));
}
float __floatdisf(int64_t a) {
  float f = unsignedToFloat(a < 0 ? 0 - static_cast<uint64_t>(a)
                                  : static_cast<uint64_t>(a));
  return a < 0 ? -f : f;
}
float __floatundisf(uint64_t a) { return unsignedToFloat(a); }
} // extern "C"
