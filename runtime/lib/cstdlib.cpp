// The C library's <stdlib.h> integer functions for TRaX code (abs, div, atoi,
// strtol, bsearch, exit, abort). --host builds use the host C library's, which
// compute the same results. qsort and rand, whose results the host's would not
// reproduce, are in qsort.cpp and rand.cpp for both builds.
#include "trax/intrinsics.hpp"

#include "CFunction.h"

using size_t = __SIZE_TYPE__;
struct div_t {
  int quot, rem;
};
struct ldiv_t {
  long quot, rem;
};
struct lldiv_t {
  long long quot, rem;
};

TRAX_C_FUNCTION(int, abs, (int x)) { return x < 0 ? -x : x; }
TRAX_C_FUNCTION(long, labs, (long x)) { return x < 0 ? -x : x; }
TRAX_C_FUNCTION(long long, llabs, (long long x)) { return x < 0 ? -x : x; }
TRAX_C_FUNCTION(div_t, div, (int a, int b)) { return {a / b, a % b}; }
TRAX_C_FUNCTION(ldiv_t, ldiv, (long a, long b)) { return {a / b, a % b}; }
TRAX_C_FUNCTION(lldiv_t, lldiv, (long long a, long long b)) {
  return {a / b, a % b};
}

namespace {

bool isSpace(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

int digitValue(char c) {
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'z')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'Z')
    return c - 'A' + 10;
  return 99;
}

// strtoull's parse: sign, base prefix, digits; saturates at `limit` (the
// magnitude limit of the caller's type) and reports overflow.
unsigned long long parse(const char *s, char **end, int base, bool &negative,
                         bool &overflow, unsigned long long limit) {
  const char *p = s;
  while (isSpace(*p))
    ++p;
  negative = false;
  overflow = false;
  if (*p == '+' || *p == '-')
    negative = *p++ == '-';
  if ((base == 0 || base == 16) && p[0] == '0' && (p[1] == 'x' || p[1] == 'X') &&
      digitValue(p[2]) < 16) {
    p += 2;
    base = 16;
  } else if (base == 0) {
    base = p[0] == '0' ? 8 : 10;
  }
  unsigned long long value = 0;
  const char *digits = p;
  for (int d; (d = digitValue(*p)) < base; ++p) {
    if (value > (limit - d) / base)
      overflow = true;
    else
      value = value * base + d;
  }
  if (end)
    *end = const_cast<char *>(p == digits ? s : p);
  return overflow ? limit : value;
}

} // namespace

TRAX_C_FUNCTION(long, strtol, (const char *s, char **end, int base)) {
  bool negative, overflow;
  unsigned long long v = parse(s, end, base, negative, overflow, 0x80000000ull);
  unsigned long long limit = negative ? 0x80000000ull : 0x7fffffffull;
  if (v > limit)
    v = limit;
  return negative ? static_cast<long>(0 - v) : static_cast<long>(v);
}
TRAX_C_FUNCTION(unsigned long, strtoul, (const char *s, char **end, int base)) {
  bool negative, overflow;
  unsigned long long v = parse(s, end, base, negative, overflow, 0xffffffffull);
  return static_cast<unsigned long>(negative && !overflow ? 0 - v : v);
}
TRAX_C_FUNCTION(long long, strtoll, (const char *s, char **end, int base)) {
  bool negative, overflow;
  unsigned long long v =
      parse(s, end, base, negative, overflow, 0x8000000000000000ull);
  if (!negative && v > 0x7fffffffffffffffull)
    v = 0x7fffffffffffffffull;
  return negative ? static_cast<long long>(0 - v) : static_cast<long long>(v);
}
TRAX_C_FUNCTION(unsigned long long, strtoull,
                (const char *s, char **end, int base)) {
  bool negative, overflow;
  unsigned long long v = parse(s, end, base, negative, overflow, ~0ull);
  return negative && !overflow ? 0 - v : v;
}
TRAX_C_FUNCTION(int, atoi, (const char *s)) {
  return static_cast<int>(trax_c_strtol(s, nullptr, 10));
}
TRAX_C_FUNCTION(long, atol, (const char *s)) {
  return trax_c_strtol(s, nullptr, 10);
}
TRAX_C_FUNCTION(long long, atoll, (const char *s)) {
  return trax_c_strtoll(s, nullptr, 10);
}

TRAX_C_FUNCTION(void *, bsearch,
                (const void *key, const void *base, size_t count, size_t size,
                 int (*compare)(const void *, const void *))) {
  const char *first = static_cast<const char *>(base);
  while (count > 0) {
    const char *middle = first + (count / 2) * size;
    int c = compare(key, middle);
    if (c == 0)
      return const_cast<char *>(middle);
    if (c > 0) {
      first = middle + size;
      count -= count / 2 + 1;
    } else {
      count /= 2;
    }
  }
  return nullptr;
}

// A TRaX thread that exits stops (the others go on), after its atexit
// functions, as when trax_main returns.
extern "C" void __traxrt_run_atexit();
TRAX_C_FUNCTION([[noreturn]] void, exit, (int)) {
  __traxrt_run_atexit();
  __trax_halt();
}
TRAX_C_FUNCTION([[noreturn]] void, _Exit, (int)) { __trax_halt(); }
TRAX_C_FUNCTION([[noreturn]] void, abort, ()) {
  unsigned none[1] = {0};
  __trax_print("abort() called\n", none);
  __builtin_trap();
}
