// strtof for TRaX code: decimal and hexadecimal text to the correctly rounded
// float (round to nearest, ties to even), with inf, infinity, nan and
// nan(...), in integer arithmetic only (TRaX has no double). A decimal number
// is compared exactly with big integers. There is no errno on TRaX: overflow
// gives +-inf and underflow +-0 or a subnormal, as the rounding says, with
// nothing else reported. --host builds use the host C library's strtof, which
// rounds correctly too. atof returns double, so calling it is a TRaX-rule
// error at the user's line.
#include "CFunction.h"

namespace {

using u32 = unsigned;
using u64 = unsigned long long;

inline float floatOf(u32 b) { return __builtin_bit_cast(float, b); }

// Significant decimal digits kept; the rest only tell whether the number is
// above what the kept ones say. A halfway point between two floats has at most
// 113 significant digits, so the rest can never move the number across one.
constexpr int keptDigits = 120;

// A nonnegative integer of up to 512 bits, least significant word first. The
// numbers compared below stay under 2^440 (keptDigits digits times 5^166 and
// a 32-bit quotient).
struct Big {
  static constexpr int words = 16;
  u32 w[words] = {};

  void multiplyAdd(u32 m, u32 add) {
    u64 carry = add;
    for (u32 &x : w) {
      u64 t = static_cast<u64>(x) * m + carry;
      x = static_cast<u32>(t);
      carry = t >> 32;
    }
  }
  void multiplyByPowerOfFive(int n) {
    for (; n >= 13; n -= 13)
      multiplyAdd(1220703125u, 0); // 5^13
    u32 m = 1;
    while (n-- > 0)
      m *= 5;
    multiplyAdd(m, 0);
  }
  void shiftLeft(int n) {
    int wordsBy = n / 32, bits = n % 32;
    for (int i = words - 1; i >= 0; --i) {
      u32 high = i - wordsBy >= 0 ? w[i - wordsBy] : 0;
      u32 low = i - wordsBy - 1 >= 0 ? w[i - wordsBy - 1] : 0;
      w[i] = bits ? (high << bits) | (low >> (32 - bits)) : high;
    }
  }
  void shiftRightOne() {
    for (int i = 0; i < words; ++i)
      w[i] = (w[i] >> 1) | (i + 1 < words ? w[i + 1] << 31 : 0);
  }
  bool atLeast(const Big &o) const {
    for (int i = words - 1; i >= 0; --i)
      if (w[i] != o.w[i])
        return w[i] > o.w[i];
    return true;
  }
  void subtract(const Big &o) { // *this >= o
    u64 borrow = 0;
    for (int i = 0; i < words; ++i) {
      u64 t = static_cast<u64>(w[i]) - o.w[i] - borrow;
      w[i] = static_cast<u32>(t);
      borrow = (t >> 32) & 1;
    }
  }
  bool isZero() const {
    for (u32 x : w)
      if (x)
        return false;
    return true;
  }
  int bitLength() const {
    for (int i = words - 1; i >= 0; --i)
      if (w[i])
        return 32 * i + 32 - __builtin_clz(w[i]);
    return 0;
  }
};

// The float of mantissa * 2^lsbExponent, mantissa < 2^24 or = 2^24 after
// rounding up (the carry moves into the exponent); lsbExponent >= -149.
float encode(u32 mantissa, int lsbExponent) {
  u64 encoded = (static_cast<u64>(lsbExponent + 149) << 23) + mantissa;
  return floatOf(encoded >= 0x7f800000u ? 0x7f800000u
                                        : static_cast<u32>(encoded));
}

// Rounds q / 2 (q carries one bit below the result) to nearest, ties to even.
u32 roundHalf(u64 q, bool sticky) {
  bool half = q & 1;
  q >>= 1;
  if (half && (sticky || (q & 1)))
    ++q;
  return static_cast<u32>(q);
}

// digits (as a Big) * 10^exponent to the nearest float.
float decimalToFloat(const Big &digits, int digitCount, int exponent,
                     bool sticky) {
  if (digits.isZero())
    return 0.0f;
  if (digitCount - 1 + exponent >= 39)
    return floatOf(0x7f800000u); // at least 1e39
  if (digitCount + exponent <= -46)
    return 0.0f; // below 1e-46, under half the smallest subnormal
  // 2^e <= value < 2^(e+1): a first guess within 2, then corrected.
  int e = digits.bitLength() - 1 +
          (exponent >= 0 ? (exponent * 1741647) >> 19 // log2(10) * 2^19
                         : -((-exponent * 1741647 + 524287) >> 19));
  for (;;) {
    int lsbExponent = e - 23 > -149 ? e - 23 : -149;
    int s = 1 - lsbExponent; // q = floor(value * 2^s): the result and a bit
    Big numerator = digits, denominator;
    denominator.w[0] = 1;
    if (exponent >= 0)
      numerator.multiplyByPowerOfFive(exponent);
    else
      denominator.multiplyByPowerOfFive(-exponent);
    if (exponent + s >= 0)
      numerator.shiftLeft(exponent + s);
    else
      denominator.shiftLeft(-(exponent + s));
    // Long division for a quotient below 2^32 (the guess keeps it there).
    denominator.shiftLeft(31);
    u64 q = 0;
    for (int bit = 31; bit >= 0; --bit) {
      if (numerator.atLeast(denominator)) {
        numerator.subtract(denominator);
        q |= u64{1} << bit;
      }
      denominator.shiftRightOne();
    }
    if (q >= (u64{1} << 25)) {
      ++e;
      continue;
    }
    if (q < (u64{1} << 24) && lsbExponent > -149) {
      --e;
      continue;
    }
    return encode(roundHalf(q, sticky || !numerator.isZero()), lsbExponent);
  }
}

// mantissa * 2^exponent (mantissa < 2^61) to the nearest float.
float binaryToFloat(u64 mantissa, int exponent, bool sticky) {
  if (mantissa == 0)
    return 0.0f;
  int top =
      63 - (mantissa >> 32 ? __builtin_clz(static_cast<u32>(mantissa >> 32))
                           : 32 + __builtin_clz(static_cast<u32>(mantissa)));
  if (exponent > 200)
    return floatOf(0x7f800000u);
  if (exponent < -400)
    return 0.0f;
  int e = top + exponent;
  if (e > 127)
    return floatOf(0x7f800000u);
  int lsbExponent = e - 23 > -149 ? e - 23 : -149;
  int drop = lsbExponent - 1 - exponent; // keep one bit below the result
  u64 q;
  if (drop <= 0) {
    q = mantissa << -drop;
  } else if (drop >= 64) {
    q = 0;
    sticky = true;
  } else {
    q = mantissa >> drop;
    sticky = sticky || (mantissa & ((u64{1} << drop) - 1));
  }
  return encode(roundHalf(q, sticky), lsbExponent);
}

bool isSpace(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
char lower(char c) { return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c; }
int hexValue(char c) {
  if (c >= '0' && c <= '9')
    return c - '0';
  c = lower(c);
  return c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
}
// Whether s starts with `word` (lower case), ignoring case.
bool startsWith(const char *s, const char *word) {
  for (; *word; ++s, ++word)
    if (lower(*s) != *word)
      return false;
  return true;
}

// [+-]digits of an exponent, saturated; p is just past the 'e' or 'p'. Returns
// null (nothing consumed) without a digit.
const char *parseExponent(const char *p, int &exponent) {
  bool negative = false;
  if (*p == '+' || *p == '-')
    negative = *p++ == '-';
  if (*p < '0' || *p > '9')
    return nullptr;
  int value = 0;
  for (; *p >= '0' && *p <= '9'; ++p)
    if (value < 100000)
      value = value * 10 + (*p - '0');
  exponent = negative ? -value : value;
  return p;
}

float parseHex(const char *p, const char **end) {
  u64 mantissa = 0;
  int exponent = 0;
  bool sticky = false, any = false;
  auto digit = [&](int d, bool fraction) {
    any = true;
    if (mantissa < (u64{1} << 56)) {
      mantissa = mantissa * 16 + d;
      if (fraction)
        exponent -= 4;
    } else {
      sticky = sticky || d != 0;
      if (!fraction)
        exponent += 4;
    }
  };
  for (; hexValue(*p) >= 0; ++p)
    digit(hexValue(*p), false);
  if (*p == '.')
    for (++p; hexValue(*p) >= 0; ++p)
      digit(hexValue(*p), true);
  if (!any)
    return -1.0f; // not a hex number: the caller takes the "0"
  if (lower(*p) == 'p') {
    int e = 0;
    if (const char *after = parseExponent(p + 1, e)) {
      p = after;
      exponent += e;
    }
  }
  *end = p;
  return binaryToFloat(mantissa, exponent, sticky);
}

float parseDecimal(const char *p, const char **end) {
  Big digits;
  int kept = 0, exponent = 0;
  bool sticky = false, any = false;
  auto digit = [&](int d, bool fraction) {
    any = true;
    if (kept == 0 && d == 0) { // a leading zero
      if (fraction)
        --exponent;
      return;
    }
    if (kept < keptDigits) {
      digits.multiplyAdd(10, static_cast<u32>(d));
      ++kept;
      if (fraction)
        --exponent;
    } else {
      sticky = sticky || d != 0;
      if (!fraction)
        ++exponent;
    }
  };
  for (; *p >= '0' && *p <= '9'; ++p)
    digit(*p - '0', false);
  if (*p == '.')
    for (++p; *p >= '0' && *p <= '9'; ++p)
      digit(*p - '0', true);
  if (!any)
    return -1.0f;
  if (lower(*p) == 'e') {
    int e = 0;
    if (const char *after = parseExponent(p + 1, e)) {
      p = after;
      exponent += e;
    }
  }
  *end = p;
  return decimalToFloat(digits, kept, exponent, sticky);
}

} // namespace

TRAX_C_FUNCTION(float, strtof, (const char *s, char **end)) {
  const char *p = s;
  while (isSpace(*p))
    ++p;
  bool negative = false;
  if (*p == '+' || *p == '-')
    negative = *p++ == '-';
  const char *stop = s; // nothing parsed: *end = s and the result is 0
  float value = 0.0f;
  if (startsWith(p, "inf")) {
    stop = p + (startsWith(p, "infinity") ? 8 : 3);
    value = floatOf(0x7f800000u);
  } else if (startsWith(p, "nan")) {
    stop = p + 3;
    if (*stop == '(') { // nan(n-char-sequence): the text is ignored
      const char *q = stop + 1;
      while ((*q >= '0' && *q <= '9') ||
             (lower(*q) >= 'a' && lower(*q) <= 'z') || *q == '_')
        ++q;
      if (*q == ')')
        stop = q + 1;
    }
    value = floatOf(0x7fc00000u);
  } else if (p[0] == '0' && lower(p[1]) == 'x' &&
             (value = parseHex(p + 2, &stop)) >= 0.0f) {
    // parsed
  } else if ((value = parseDecimal(p, &stop)) < 0.0f) {
    value = 0.0f;
    stop = s;
  }
  if (end)
    *end = const_cast<char *>(stop);
  return negative && stop != s ? -value : value;
}
