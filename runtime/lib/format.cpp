// formatWords, the formatter behind trax/format.hpp's snprintf: the simulator's
// printf formatter (simulator/format/Format.cpp, which hands each conversion to
// glibc with floats widened to double) redone in TRaX code, with 32-bit integer
// arithmetic only. Floats come out exactly as glibc prints the double: the
// float's exact decimal expansion (a float is m * 2^e, m < 2^24, so it has at
// most 113 significant digits) is generated digit by digit and rounded in
// decimal, half to even. No double, no heap, no tables.
#include "trax/format_words.hpp"
#include "trax/intrinsics.hpp"

namespace {

// The simulator refuses widths and precisions above this.
constexpr int MaxWidth = 4096;

// The caller's buffer: characters past size - 1 are counted, not written.
struct Output {
  char *buffer;
  unsigned size;
  unsigned length = 0;

  void put(char c) {
    if (length + 1 < size)
      buffer[length] = c;
    ++length;
  }
  void repeat(char c, int count) {
    for (; count > 0; --count)
      put(c);
  }
  void text(const char *s, int count) {
    for (int i = 0; i < count; ++i)
      put(s[i]);
  }
};

struct Spec {
  bool left = false, plus = false, space = false, alternate = false,
       zero = false;
  int width = -1;     // -1: none
  int precision = -1; // -1: none
  char conversion = 0;
};

// The padding around a field of `length` characters: spaces before (right
// aligned) or after (`-`), or zeros between the sign/prefix and the digits.
struct Padding {
  int before = 0, zeros = 0, after = 0;
};
Padding padFor(const Spec &spec, int length, bool zerosAllowed) {
  Padding p;
  int fill = spec.width > length ? spec.width - length : 0;
  if (spec.left)
    p.after = fill;
  else if (spec.zero && zerosAllowed)
    p.zeros = fill;
  else
    p.before = fill;
  return p;
}

// %c, %s, %p and inf/nan: the simulator pads these with spaces only.
void putPadded(Output &out, const Spec &spec, const char *s, int count) {
  Padding p = padFor(spec, count, false);
  out.repeat(' ', p.before);
  out.text(s, count);
  out.repeat(' ', p.after);
}

char signOf(const Spec &spec, bool negative) {
  return negative ? '-' : spec.plus ? '+' : spec.space ? ' ' : 0;
}

// --- Integers (%d %i %u %x %X %o), as glibc ---

void putInteger(Output &out, const Spec &spec, unsigned magnitude, char sign,
                unsigned base, bool upper) {
  char digits[12]; // least significant first; 2^32 has 11 octal digits
  int count = 0;
  const char *alphabet = upper ? "0123456789ABCDEF" : "0123456789abcdef";
  if (base == 10) { // a division by a constant: a multiply and shifts
    for (unsigned v = magnitude; v != 0; v /= 10)
      digits[count++] = static_cast<char>('0' + v % 10);
  } else {
    int shift = base == 16 ? 4 : 3;
    for (unsigned v = magnitude; v != 0; v >>= shift)
      digits[count++] = alphabet[v & (base - 1)];
  }
  if (magnitude == 0 && spec.precision != 0)
    digits[count++] = '0'; // "%.0d" of 0 has no digits
  int zeros = spec.precision > count ? spec.precision - count : 0;
  // '#': octal starts with a 0, hexadecimal other than 0 gets 0x.
  if (spec.alternate && base == 8 && zeros == 0 &&
      (count == 0 || digits[count - 1] != '0'))
    zeros = 1;
  const char *prefix = spec.alternate && base == 16 && magnitude != 0
                           ? (upper ? "0X" : "0x")
                           : "";
  int prefixLength = prefix[0] ? 2 : 0;
  int length = (sign ? 1 : 0) + prefixLength + zeros + count;
  // A precision turns the 0 flag off.
  Padding pad = padFor(spec, length, spec.precision < 0);
  out.repeat(' ', pad.before);
  if (sign)
    out.put(sign);
  out.text(prefix, prefixLength);
  out.repeat('0', pad.zeros + zeros);
  while (count > 0)
    out.put(digits[--count]);
  out.repeat(' ', pad.after);
}

// --- The exact decimal digits of a float ---

// Enough 28-bit limbs for a fraction of 149 bits (the smallest subnormal).
constexpr int FractionLimbs = 6;
constexpr unsigned LimbMask = (1u << 28) - 1;

// Produces the decimal digits of m * 2^e (0 < m < 2^24) from the most
// significant one on, exactly; after the last nonzero digit, zeros.
class DecimalDigits {
public:
  DecimalDigits(unsigned m, int e) {
    while ((m & 1) == 0) { // fewer fraction bits, less work per digit
      m >>= 1;
      ++e;
    }
    if (e >= 0) {
      setInteger(m, e);
    } else {
      int k = -e; // the value is m / 2^k
      setInteger(k < 24 ? m >> k : 0, 0);
      unsigned fraction = k < 24 ? m & ((1u << k) - 1) : m;
      // The binary point goes above limb (limbs - 1): shift the fraction up by
      // the spare bits. It spans at most two limbs (fraction < 2^24).
      limbs = (k + 27) / 28;
      int shift = 28 * limbs - k;
      for (int i = 0; i < limbs; ++i)
        limb[i] = 0;
      limb[0] = (fraction << shift) & LimbMask;
      if (limbs > 1)
        limb[1] = fraction >> (28 - shift);
      dropZeroLimbs();
    }
    if (integerCount > 0) {
      lead = integerCount - 1;
    } else { // 0.000ddd: find the first nonzero digit
      lead = -1;
      while ((pending = fractionDigit()) == 0)
        --lead;
    }
  }

  // The power of ten of the first digit.
  int leadPlace() const { return lead; }

  unsigned next() {
    if (pending != 0) {
      unsigned d = pending;
      pending = 0;
      return d;
    }
    if (integerNext < integerCount)
      return integer[integerNext++];
    return low < limbs ? fractionDigit() : 0;
  }

  // Whether every digit after those produced so far is 0.
  bool restIsZero() const {
    return pending == 0 && integerNext > integerLastNonzero && low == limbs;
  }

private:
  // The integer part, m * 2^e, in decimal (at most 39 digits: 2^128).
  void setInteger(unsigned m, int e) {
    unsigned char reversed[40];
    int count = 0;
    if (e <= 8) { // fits a word
      for (unsigned v = m << e; v != 0; v /= 10)
        reversed[count++] = static_cast<unsigned char>(v % 10);
    } else {
      // 16-bit limbs, so that remainder * 2^16 + limb fits 32 bits when
      // dividing by 10^4; four digits per pass.
      unsigned part[10] = {}; // m * 2^e < 2^128, e <= 127: limbs q..q+2 <= 9
      int q = e / 16, r = e % 16;
      part[q] = (m << r) & 0xffff;
      part[q + 1] = (m >> (16 - r)) & 0xffff;
      part[q + 2] = r == 0 ? 0 : m >> (32 - r);
      int top = q + 2;
      while (top >= 0) {
        unsigned remainder = 0;
        for (int i = top; i >= 0; --i) {
          unsigned v = (remainder << 16) | part[i];
          part[i] = v / 10000;
          remainder = v % 10000;
        }
        while (top >= 0 && part[top] == 0)
          --top;
        for (int j = 0; j < 4; ++j, remainder /= 10)
          reversed[count++] = static_cast<unsigned char>(remainder % 10);
      }
      while (count > 0 && reversed[count - 1] == 0)
        --count;
    }
    integerCount = count;
    for (int i = 0; i < count; ++i) {
      integer[i] = reversed[count - 1 - i];
      if (integer[i] != 0)
        integerLastNonzero = i;
    }
  }

  // The fraction times 10: the digit is what carries out of the top limb.
  unsigned fractionDigit() {
    unsigned carry = 0;
    for (int i = low; i < limbs; ++i) {
      unsigned v = limb[i] * 10 + carry;
      limb[i] = v & LimbMask;
      carry = v >> 28;
    }
    dropZeroLimbs();
    return carry;
  }
  void dropZeroLimbs() {
    while (low < limbs && limb[low] == 0)
      ++low;
  }

  unsigned char integer[40];
  int integerCount = 0, integerNext = 0, integerLastNonzero = -1;
  unsigned limb[FractionLimbs]; // least significant first
  int limbs = 0, low = 0;       // limbs below `low` are zero
  int lead = 0;
  unsigned pending = 0; // the first digit, when finding it consumed it
};

// A float's exact expansion has at most 113 significant digits (plus a carry).
constexpr int MaxDigits = 120;

// Decimal digits at places lead, lead - 1, ...; those past `count` are 0.
struct Rounded {
  unsigned char digit[MaxDigits];
  int count = 0;
  int lead = 0;

  unsigned at(int place) const {
    int i = lead - place;
    return i >= 0 && i < count ? digit[i] : 0;
  }
  // The last place holding a nonzero digit (none: above lead).
  int lastNonzeroPlace() const {
    for (int i = count - 1; i >= 0; --i)
      if (digit[i] != 0)
        return lead - i;
    return lead + 1;
  }
};

// Rounds to the digits of places >= `last`, to nearest, ties to even: glibc's
// rounding of the double (which holds the float exactly).
void roundAt(DecimalDigits &source, int last, Rounded &out) {
  out.lead = source.leadPlace();
  int kept = out.lead - last + 1;
  if (kept <= 0) { // the whole value is below the last place kept
    bool up = false;
    if (kept == 0) { // its first digit decides; the kept digit (0) is even
      unsigned d = source.next();
      up = d > 5 || (d == 5 && !source.restIsZero());
    }
    out.count = up ? 1 : 0;
    out.digit[0] = 1;
    out.lead = last;
    return;
  }
  int i = 0;
  while (i < kept && i < MaxDigits) {
    out.digit[i++] = static_cast<unsigned char>(source.next());
    if (source.restIsZero()) { // exact: nothing to round
      out.count = i;
      return;
    }
  }
  out.count = i;
  kept = i; // (equal: no float has more than MaxDigits significant digits)
  unsigned d = source.next();
  bool up = d > 5 || (d == 5 && (!source.restIsZero() ||
                                 (out.digit[kept - 1] & 1) != 0));
  if (!up)
    return;
  int j = kept - 1;
  while (j >= 0 && out.digit[j] == 9)
    out.digit[j--] = 0;
  if (j < 0) { // 99.9 -> 100: one more digit in front
    out.digit[0] = 1;
    out.count = 1;
    ++out.lead;
  } else {
    ++out.digit[j];
    out.count = j + 1;
  }
}

struct Float {
  bool negative;
  unsigned m; // value m * 2^e; m == 0 for zero
  int e;
};
Float decompose(unsigned bits) {
  unsigned exponent = (bits >> 23) & 0xff, fraction = bits & 0x7fffff;
  if (exponent == 0)
    return {(bits >> 31) != 0, fraction, -149};
  return {(bits >> 31) != 0, fraction | 0x800000,
          static_cast<int>(exponent) - 150};
}

int decimalLength(unsigned v) {
  int n = 1;
  for (; v >= 10; v /= 10)
    ++n;
  return n;
}

// The digits of a %f or %e field: places `top`..`-fractionDigits` relative to
// the field's point, with `exponent` after them unless `withExponent` is off.
struct FloatField {
  const Rounded *digits;
  int shift;  // place in `digits` of the field's units digit
  int top;    // highest place written (>= 0)
  int fractionDigits;
  bool point;
  bool withExponent;
  int exponent;
  bool upper;
};

void putFloatField(Output &out, const Spec &spec, char sign,
                   const FloatField &f) {
  int exponentDigits = 0;
  unsigned magnitude = f.exponent < 0 ? -static_cast<unsigned>(f.exponent)
                                      : static_cast<unsigned>(f.exponent);
  if (f.withExponent) {
    exponentDigits = decimalLength(magnitude);
    if (exponentDigits < 2)
      exponentDigits = 2;
  }
  int length = (sign ? 1 : 0) + f.top + 1 + (f.point ? 1 : 0) +
               f.fractionDigits + (f.withExponent ? 2 + exponentDigits : 0);
  Padding pad = padFor(spec, length, true);
  out.repeat(' ', pad.before);
  if (sign)
    out.put(sign);
  out.repeat('0', pad.zeros);
  for (int place = f.top; place >= -f.fractionDigits; --place) {
    if (place == -1 && f.point)
      out.put('.');
    out.put(static_cast<char>('0' + f.digits->at(place + f.shift)));
  }
  if (f.point && f.fractionDigits == 0)
    out.put('.');
  if (f.withExponent) {
    out.put(f.upper ? 'E' : 'e');
    out.put(f.exponent < 0 ? '-' : '+');
    char text[4];
    for (int i = exponentDigits - 1; i >= 0; --i, magnitude /= 10)
      text[i] = static_cast<char>('0' + magnitude % 10);
    out.text(text, exponentDigits);
  }
  out.repeat(' ', pad.after);
}

// %f %F %e %E %g %G of a finite float.
void putDecimalFloat(Output &out, const Spec &spec, const Float &x,
                     char conversion) {
  char sign = signOf(spec, x.negative);
  bool upper = conversion == 'F' || conversion == 'E' || conversion == 'G';
  char style = conversion | 0x20; // f, e or g
  int precision = spec.precision < 0 ? 6 : spec.precision;
  Rounded digits;
  if (style == 'f') {
    if (x.m != 0) {
      DecimalDigits source(x.m, x.e);
      roundAt(source, -precision, digits);
    }
    int top = digits.count > 0 && digits.lead > 0 ? digits.lead : 0;
    putFloatField(out, spec, sign,
                  {&digits, 0, top, precision,
                   precision > 0 || spec.alternate, false, 0, upper});
    return;
  }
  // %e keeps precision + 1 significant digits, %g precision (at least 1).
  int significant = style == 'e'    ? precision + 1
                    : precision == 0 ? 1
                                     : precision;
  if (x.m != 0) {
    DecimalDigits source(x.m, x.e);
    roundAt(source, source.leadPlace() - significant + 1, digits);
  }
  int exponent = digits.count > 0 ? digits.lead : 0;
  if (style == 'e') {
    putFloatField(out, spec, sign,
                  {&digits, exponent, 0, precision,
                   precision > 0 || spec.alternate, true, exponent, upper});
    return;
  }
  // %g: %f style when -4 <= exponent < precision, else %e style; without '#'
  // the trailing zeros (and a point with nothing after it) go.
  bool fixed = exponent >= -4 && exponent < significant;
  int fractionDigits = fixed ? significant - 1 - exponent : significant - 1;
  if (!spec.alternate) {
    int last = digits.count > 0 ? digits.lastNonzeroPlace() : exponent + 1;
    int needed = (fixed ? 0 : exponent) - last;
    if (needed < 0)
      needed = 0;
    if (needed < fractionDigits)
      fractionDigits = needed;
  }
  putFloatField(out, spec, sign,
                {&digits, fixed ? 0 : exponent,
                 fixed && exponent > 0 ? exponent : 0, fractionDigits,
                 fractionDigits > 0 || spec.alternate, !fixed, exponent,
                 upper});
}

// %a %A: the double's hexadecimal form, 0x1.hhhp+e (a float is always a
// normal double), rounded to the precision half to even as glibc does.
void putHexFloat(Output &out, const Spec &spec, const Float &x, bool upper) {
  char sign = signOf(spec, x.negative);
  unsigned leading = 0, fraction = 0; // fraction: 6 hex digits, 24 bits
  int exponent = 0;
  if (x.m != 0) {
    int top = 23;
    while ((x.m >> top) == 0)
      --top;
    leading = 1;
    fraction = (x.m << (24 - top)) & 0xffffff;
    exponent = x.e + top;
  }
  unsigned hex[6];
  int significant = 0;
  for (int i = 0; i < 6; ++i) {
    hex[i] = (fraction >> (20 - 4 * i)) & 15;
    if (hex[i] != 0)
      significant = i + 1;
  }
  int precision = spec.precision < 0 ? significant : spec.precision;
  if (precision < significant) {
    unsigned next = hex[precision];
    bool more = (next & 7) != 0;
    for (int i = precision + 1; i < 6; ++i)
      more = more || hex[i] != 0;
    unsigned last = precision > 0 ? hex[precision - 1] : leading;
    if (next >= 8 && (more || (last & 1) != 0)) {
      int j = precision - 1;
      while (j >= 0 && hex[j] == 15)
        hex[j--] = 0;
      if (j >= 0)
        ++hex[j];
      else
        ++leading; // 0x1.f -> 0x2 (glibc does not renormalise)
    }
  }
  const char *alphabet = upper ? "0123456789ABCDEF" : "0123456789abcdef";
  unsigned magnitude = exponent < 0 ? -static_cast<unsigned>(exponent)
                                    : static_cast<unsigned>(exponent);
  int exponentDigits = decimalLength(magnitude);
  bool point = precision > 0 || spec.alternate;
  int length = (sign ? 1 : 0) + 2 + 1 + (point ? 1 : 0) + precision + 2 +
               exponentDigits;
  Padding pad = padFor(spec, length, true);
  out.repeat(' ', pad.before);
  if (sign)
    out.put(sign);
  out.put('0');
  out.put(upper ? 'X' : 'x');
  out.repeat('0', pad.zeros);
  out.put(alphabet[leading]);
  if (point)
    out.put('.');
  for (int i = 0; i < precision; ++i)
    out.put(i < 6 ? alphabet[hex[i]] : '0');
  out.put(upper ? 'P' : 'p');
  out.put(exponent < 0 ? '-' : '+');
  char text[4];
  for (int i = exponentDigits - 1; i >= 0; --i, magnitude /= 10)
    text[i] = static_cast<char>('0' + magnitude % 10);
  out.text(text, exponentDigits);
  out.repeat(' ', pad.after);
}

// Not inlined, so that formatWords' prologue saves only what the integer and
// string conversions need.
[[gnu::noinline]] void putFloat(Output &out, const Spec &spec, unsigned bits) {
  Float x = decompose(bits);
  char c = spec.conversion;
  bool upper = c == 'F' || c == 'E' || c == 'G' || c == 'A';
  if (((bits >> 23) & 0xff) == 0xff) { // glibc: [-]inf, [-]nan, no zeros
    char text[4];
    int n = 0;
    char sign = signOf(spec, x.negative);
    if (sign)
      text[n++] = sign;
    const char *name = (bits & 0x7fffff) != 0 ? (upper ? "NAN" : "nan")
                                              : (upper ? "INF" : "inf");
    for (int i = 0; i < 3; ++i)
      text[n++] = name[i];
    putPadded(out, spec, text, n);
    return;
  }
  if (c == 'a' || c == 'A')
    putHexFloat(out, spec, x, upper);
  else
    putDecimalFloat(out, spec, x, c);
}

// The conversions the simulator knows (besides %%).
bool isConversion(char c) {
  for (const char *known = "diuxXocspfFeEgGaA"; *known != 0; ++known)
    if (c == *known)
      return true;
  return false;
}

int stringLength(const char *s) {
  int n = 0;
  while (s[n] != 0)
    ++n;
  return n;
}

// Why formatting stopped: printf would refuse the format, or the format has
// more conversions than there are argument words.
enum class Failure { None, BadFormat, MissingArgument };

// Stops the program the way printf does. On --host, the host printf's own
// check over the same format, words and strings reports it and exits; on TRaX,
// a print instruction with the same format faults with the simulator's message
// (a missing argument is no fault there, so a print that names it faults
// instead). Returns only if the report did not stop the program.
[[gnu::noinline]] int stop(Failure failure, const char *format,
                           const unsigned *words, const char *const *strings,
                           int count) {
#ifdef TRAX_HOST
  (void)failure;
  trax::host::print(format, words, count, strings);
#else
  (void)strings;
  if (failure == Failure::MissingArgument)
    trax::detail::printWords(
        "snprintf: the format string has more conversions than arguments %",
        words, count);
  else
    trax::detail::printWords(format, words, count);
#endif
  return -1;
}

struct Arguments {
  const unsigned *words;
  const char *const *strings;
  int count;
  int next = 0;
};

// One conversion: `f` points after its '%'. Returns where it ends (its last
// character), or sets `failure`. A function of its own, not part of
// formatWords' loop: the loop would keep its constants in callee-saved
// registers, which every call then saves and restores.
[[gnu::noinline]] const char *convert(Output &out, const char *f,
                                      Arguments &args, Failure &failure) {
  Spec spec;
  for (;; ++f) {
    if (*f == '-')
      spec.left = true;
    else if (*f == '+')
      spec.plus = true;
    else if (*f == ' ')
      spec.space = true;
    else if (*f == '#')
      spec.alternate = true;
    else if (*f == '0')
      spec.zero = true;
    else
      break;
  }
  // Digits or `*` (a signed word), if there.
  bool tooLarge = false;
  bool missing = false;
  auto number = [&](int &field) {
    if (*f == '*') {
      ++f;
      if (args.next >= args.count)
        missing = true;
      else
        field = static_cast<int>(args.words[args.next++]);
      return;
    }
    if (*f < '0' || *f > '9')
      return;
    int v = 0;
    while (*f >= '0' && *f <= '9') {
      v = v * 10 + (*f++ - '0');
      if (v > MaxWidth) {
        tooLarge = true;
        return;
      }
    }
    field = v;
  };
  auto refuse = [&](Failure why) {
    failure = why;
    return f;
  };
  number(spec.width);
  if (missing)
    return refuse(Failure::MissingArgument);
  if (tooLarge || spec.width < -MaxWidth || spec.width > MaxWidth)
    return refuse(Failure::BadFormat);
  if (spec.width < -1) { // a negative `*` width: left-justified (as the
    spec.left = true;    // simulator, -1 counts as no width)
    spec.width = -spec.width;
  }
  if (*f == '.') {
    ++f;
    spec.precision = 0;
    number(spec.precision);
    if (missing)
      return refuse(Failure::MissingArgument);
    if (tooLarge || spec.precision > MaxWidth)
      return refuse(Failure::BadFormat);
    if (spec.precision < 0) // a negative `*` precision: none
      spec.precision = -1;
  }
  while (*f == 'h' || *f == 'l' || *f == 'z' || *f == 't' || *f == 'j')
    ++f; // every argument is one word
  spec.conversion = *f;
  if (spec.conversion == '%') {
    out.put('%');
    return f;
  }
  if (spec.conversion == 0 || !isConversion(spec.conversion))
    return refuse(Failure::BadFormat);
  if (args.next >= args.count)
    return refuse(Failure::MissingArgument);
  unsigned word = args.words[args.next++];
  switch (spec.conversion) {
  case 'd':
  case 'i': {
    bool negative = static_cast<int>(word) < 0;
    putInteger(out, spec, negative ? 0u - word : word, signOf(spec, negative),
               10, false);
    break;
  }
  case 'u':
    putInteger(out, spec, word, 0, 10, false);
    break;
  case 'x':
  case 'X':
    putInteger(out, spec, word, 0, 16, spec.conversion == 'X');
    break;
  case 'o':
    putInteger(out, spec, word, 0, 8, false);
    break;
  case 'c': {
    char c = static_cast<char>(word & 0xff);
    putPadded(out, spec, &c, 1);
    break;
  }
  case 's': {
#ifdef TRAX_HOST
    // A host string word is an index into `strings`.
    if (word >= static_cast<unsigned>(args.count) || !args.strings[word])
      return refuse(Failure::BadFormat);
    const char *s = args.strings[word];
#else
    const char *s = reinterpret_cast<const char *>(word);
#endif
    // The whole string is read, as the simulator reads it.
    int n = stringLength(s);
    if (spec.precision >= 0 && n > spec.precision)
      n = spec.precision;
    putPadded(out, spec, s, n);
    break;
  }
  case 'p': {
    char text[10] = {'0', 'x'};
    for (int i = 0; i < 8; ++i)
      text[2 + i] = "0123456789abcdef"[(word >> (28 - 4 * i)) & 15];
    putPadded(out, spec, text, 10);
    break;
  }
  default:
    putFloat(out, spec, word);
    break;
  }
  return f;
}

} // namespace

namespace trax::detail {

// Never inlined: it is large (inlined into a program's one caller it only adds
// register pressure there), and its stores to the buffer then stay out of the
// caller's sight, where -O2 removes stores that only a print's %s reads (trax-cc
// declares print as reading its argument memory only).
[[gnu::noinline]] int formatWords(char *buffer, unsigned size,
                                  const char *format, const unsigned *words,
                                  const char *const *strings, int count) {
  Output out{buffer, size};
  Arguments args{words, strings, count};
  for (const char *f = format; *f != 0; ++f) {
    if (*f != '%') {
      out.put(*f);
      continue;
    }
    Failure failure = Failure::None;
    f = convert(out, f + 1, args, failure);
    if (failure != Failure::None)
      return stop(failure, format, words, strings, count);
  }
  if (size > 0)
    buffer[out.length < size ? out.length : size - 1] = 0;
  return static_cast<int>(out.length);
}

} // namespace trax::detail
