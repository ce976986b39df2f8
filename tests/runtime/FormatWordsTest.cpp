// snprintf's formatter (trax::detail::formatWords, runtime/lib/format.cpp, built
// natively as for --host) against the simulator's printf formatter (trax_format,
// which formats with glibc): the same text for every conversion, flag, width,
// precision and a sweep of float bit patterns; the same refusals; and C's
// truncation and return value, against the host's snprintf. (The snprintf
// templates need clang: tests/lit/Driver/snprintf.cpp runs them.)
#include "trax/Format.h"
#include "trax/format_words.hpp"

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <gtest/gtest.h>
#include <string>
#include <vector>

// The host runtime's print, which formatWords calls to report a format it
// refuses: here it records what the host printf would have said.
namespace {
int reports = 0;
std::string reported;
} // namespace

namespace trax::host {
void print(const char *format, const uint32_t *words, int count,
           const char *const *strings) {
  ++reports;
  try {
    reported = "(no error) " + trax::formatPrint(
                                   format,
                                   [&](uint32_t i) -> uint32_t {
                                     if (i >= static_cast<uint32_t>(count))
                                       throw trax::FormatError("missing");
                                     return words[i];
                                   },
                                   [&](uint32_t i) -> std::string {
                                     if (i >= static_cast<uint32_t>(count) ||
                                         !strings[i])
                                       throw trax::FormatError("not a string");
                                     return strings[i];
                                   });
  } catch (const trax::FormatError &e) {
    reported = e.what();
  }
}
} // namespace trax::host

namespace {

uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

struct Call {
  std::string format;
  std::vector<uint32_t> words;
  std::vector<const char *> strings; // by word index, as the host packs them
};

// The simulator formatter's text, or its error (with `failed` set), reading
// the words and strings as the host runtime does.
std::string simulator(const Call &c, bool &failed) {
  failed = false;
  try {
    return trax::formatPrint(
        c.format,
        [&](uint32_t i) -> uint32_t {
          if (i >= c.words.size())
            throw trax::FormatError("missing");
          return c.words[i];
        },
        [&](uint32_t i) -> std::string {
          if (i >= c.words.size() || i >= c.strings.size() || !c.strings[i])
            throw trax::FormatError("not a string");
          return c.strings[i];
        });
  } catch (const trax::FormatError &e) {
    failed = true;
    return e.what();
  }
}

std::string quoted(const std::string &s) {
  std::string q;
  for (unsigned char c : s)
    if (c >= 32 && c < 127) {
      q += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      q += hex;
    }
  return "\"" + q + "\"";
}

std::string describe(const Call &c) {
  std::string d = "format " + quoted(c.format) + " words";
  for (uint32_t w : c.words) {
    char t[16];
    std::snprintf(t, sizeof t, " %08x", w);
    d += t;
  }
  return d;
}

// formatWords gives the simulator's text (or refuses with its report); returns
// false and records a failure (the first few only) when not.
int mismatches = 0;
bool same(const Call &c) {
  bool failed;
  std::string expected = simulator(c, failed);
  std::vector<const char *> strings = c.strings;
  strings.resize(c.words.size() + 1, nullptr);
  int count = static_cast<int>(c.words.size());
  reports = 0;
  int length = trax::detail::formatWords(nullptr, 0, c.format.c_str(),
                                         c.words.data(), strings.data(), count);
  std::string got;
  bool ok;
  if (failed) {
    ok = length == -1 && reports == 1 && reported == expected;
    got = "returned " + std::to_string(length) + ", reported " + reported;
    expected = "refusal: " + expected;
  } else {
    std::vector<char> buffer(static_cast<size_t>(length > 0 ? length : 0) + 1,
                             '#');
    int again = trax::detail::formatWords(buffer.data(), buffer.size(),
                                          c.format.c_str(), c.words.data(),
                                          strings.data(), count);
    got = std::string(buffer.data(), buffer.size() - 1);
    ok = reports == 0 && length == static_cast<int>(expected.size()) &&
         again == length && got == expected && buffer.back() == 0;
  }
  if (!ok && ++mismatches <= 25)
    ADD_FAILURE() << describe(c) << "\n  expected " << quoted(expected)
                  << "\n  got      " << quoted(got);
  return ok;
}

// Every combination of the flags "-+ #0", each as a string.
std::vector<std::string> flagSets() {
  std::vector<std::string> sets;
  for (int mask = 0; mask < 32; ++mask) {
    std::string s;
    for (int i = 0; i < 5; ++i)
      if (mask & (1 << i))
        s += "-+ #0"[i];
    sets.push_back(s);
  }
  return sets;
}

std::string spec(const std::string &flags, int width, int precision,
                 char conversion) {
  std::string f = "%" + flags;
  if (width >= 0)
    f += std::to_string(width);
  if (precision >= 0)
    f += "." + std::to_string(precision);
  return f + conversion;
}

// Floats that stress the conversion: signed zeros, inf and nan (quiet,
// signalling, negative), subnormals, FLT_MIN/MAX, every power of two and its
// neighbours, the floats nearest the powers of ten and theirs, exact halfway
// cases (odd / 2^j end in the digit 5), integers, and bit patterns spread over
// the whole range.
std::vector<uint32_t> floatSweep(int spread, int random) {
  std::vector<uint32_t> v = {0x00000000, 0x80000000, 0x7f800000, 0xff800000,
                             0x7fc00000, 0xffc00000, 0x7f800001, 0xff800001,
                             0x7fffffff, 0x7f7fffff, 0xff7fffff, 0x00800000,
                             0x00000001, 0x80000001, 0x007fffff, 0x00000003,
                             0x00400000, 0x3f800000, 0xbf800000, 0x3dcccccd};
  for (int e = -149; e <= 127; ++e) {
    uint32_t b = bits(std::ldexp(1.0f, e));
    v.insert(v.end(), {b, b + 1, b - 1, b | 0x80000000});
  }
  for (int k = -46; k <= 39; ++k) {
    char text[16];
    std::snprintf(text, sizeof text, "1e%d", k);
    uint32_t b = bits(std::strtof(text, nullptr));
    v.insert(v.end(), {b, b + 1, b - 1});
  }
  for (int j = 1; j <= 40; ++j)
    for (uint32_t odd : {1u, 3u, 5u, 7u, 11u, 99u, 12345u, 1048575u, 16777215u})
      v.push_back(bits(std::ldexp(static_cast<float>(odd), -j)));
  for (int n = 0; n <= 300; ++n) {
    v.push_back(bits(static_cast<float>(n)));
    v.push_back(bits(n + 0.5f));
    v.push_back(bits(n * 5.0f + 125000.0f));
  }
  for (float f : {0.1f, 0.2f, 0.3f, 0.7f, 1e-5f, 9.5f, 99.5f, 999.5f, 0.95f,
                  0.995f, 9.9999995e5f, 1.25f, 2.675f, 16777216.0f,
                  16777215.0f, 3.14159265f, 2.71828183f, 123456.789f})
    v.insert(v.end(), {bits(f), bits(-f)});
  for (int i = 0; i < spread; ++i) // evenly over all 2^32 patterns
    v.push_back(static_cast<uint32_t>((0x100000000ull * i) / spread) + i % 7);
  uint32_t state = 12345;
  for (int i = 0; i < random; ++i) { // xorshift: deterministic
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    v.push_back(state);
  }
  return v;
}

TEST(FormatWords, FloatsOverTheSweepAtEveryPrecision) {
  mismatches = 0;
  std::vector<uint32_t> values = floatSweep(6000, 6000);
  std::vector<int> precisions = {-1};
  for (int p = 0; p <= 20; ++p)
    precisions.push_back(p);
  for (int p : {25, 30, 40, 48, 60, 112, 113, 150})
    precisions.push_back(p);
  int cases = 0, passed = 0;
  for (char conversion : {'f', 'e', 'g', 'a'})
    for (int p : precisions) {
      std::string format = spec("", -1, p, conversion);
      for (uint32_t w : values) {
        ++cases;
        passed += same({format, {w}, {}});
      }
    }
  EXPECT_EQ(passed, cases);
  EXPECT_GT(cases, 1000000); // the sweep really ran
}

TEST(FormatWords, UppercaseFloatConversions) {
  mismatches = 0;
  std::vector<uint32_t> values = floatSweep(500, 500);
  for (char conversion : {'F', 'E', 'G', 'A'})
    for (int p : {-1, 0, 1, 3, 6, 9, 17})
      for (uint32_t w : values)
        same({spec("", -1, p, conversion), {w}, {}});
  EXPECT_EQ(mismatches, 0);
}

TEST(FormatWords, FloatFlagsWidthsPrecisions) {
  mismatches = 0;
  std::vector<uint32_t> values = {
      0x00000000, 0x80000000, 0x7f800000, 0xff800000, 0x7fc00000,
      0xffc00000, 0x00000001, 0x7f7fffff, bits(1.5f),  bits(-2.25f),
      bits(0.1f), bits(123456.789f), bits(9.9999e-5f), bits(99999.5f),
      bits(1e-5f), bits(-0.0001f), bits(1e20f)};
  for (const std::string &flags : flagSets())
    for (char conversion : {'f', 'F', 'e', 'E', 'g', 'G', 'a', 'A'})
      for (int width : {-1, 0, 1, 8, 16, 40})
        for (int p : {-1, 0, 1, 3, 6, 12})
          for (uint32_t w : values)
            same({spec(flags, width, p, conversion), {w}, {}});
  EXPECT_EQ(mismatches, 0);
}

TEST(FormatWords, IntegersEveryConversionFlagWidthPrecision) {
  mismatches = 0;
  std::vector<uint32_t> values = {0,          1,          uint32_t(-1),
                                  7,          8,          9,
                                  10,         255,        4096,
                                  123456789,  0x7fffffff, 0x80000000,
                                  0x80000001, 0xdeadbeef, uint32_t(-42),
                                  0xffff};
  for (const std::string &flags : flagSets())
    for (char conversion : {'d', 'i', 'u', 'x', 'X', 'o'})
      for (int width : {-1, 0, 1, 2, 6, 15})
        for (int p : {-1, 0, 1, 2, 4, 12})
          for (uint32_t w : values)
            same({spec(flags, width, p, conversion), {w}, {}});
  for (const char *length : {"hh", "h", "l", "ll", "z", "t", "j", "lh"})
    for (char conversion : {'d', 'u', 'x', 'o', 'f', 'c'})
      same({std::string("%") + length + conversion,
            {0x80000000u | bits(2.5f)},
            {}});
  EXPECT_EQ(mismatches, 0);
}

TEST(FormatWords, CharsStringsPointersPercent) {
  mismatches = 0;
  static const char *texts[] = {"", "a", "hello", "a longer line of text"};
  for (const std::string &flags : flagSets())
    for (int width : {-1, 0, 1, 3, 10, 30})
      for (int p : {-1, 0, 1, 4, 40}) {
        for (uint32_t c : {0u, 'a' + 0u, ' ' + 0u, 255u, 0x141u})
          same({spec(flags, width, p, 'c'), {c}, {}});
        for (const char *t : texts)
          same({spec(flags, width, p, 's'), {0}, {t}});
        for (uint32_t w : {0u, 1u, 0xdeadbeefu, 0x80000000u})
          same({spec(flags, width, p, 'p'), {w}, {}});
        same({spec(flags, width, p, '%'), {}, {}});
      }
  // Strings by index, in any order, mixed with other words.
  same({"<%s|%d|%s|%5.2s>", {0, 7, 2, 3}, {"x", nullptr, "yy", "zzz"}});
  same({"%%%c%%%s%%", {'!', 1}, {nullptr, "mid"}});
  same({"plain text, no conversions", {}, {}});
  same({"", {}, {}});
  EXPECT_EQ(mismatches, 0);
}

TEST(FormatWords, StarWidthsAndPrecisions) {
  mismatches = 0;
  std::vector<uint32_t> widths = {uint32_t(INT32_MIN), uint32_t(-4097),
                                  uint32_t(-4096),     uint32_t(-20),
                                  uint32_t(-2),        uint32_t(-1),
                                  0,                   1,
                                  5,                   4096,
                                  4097,                0x7fffffff};
  for (uint32_t w : widths) {
    same({"[%*d]", {w, 42}, {}});
    same({"[%-*c]", {w, 'q'}, {}});
    same({"[%0*s]", {w, 2}, {nullptr, nullptr, ""}});
    same({"[%*.*f]", {w, 2, bits(3.25f)}, {}});
    same({"[%.*e]", {w, bits(3.25f)}, {}});
    same({"[%.*d]", {w, 42}, {}});
    same({"[%.*s]", {w, 1}, {nullptr, "precision"}});
    same({"[%*%]", {w}, {}});
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(FormatWords, RefusesWhatTheSimulatorRefuses) {
  mismatches = 0;
  for (const char *format :
       {"%q", "%", "abc%", "%5", "%-", "%l", "%n", "%hhq", "%#", "%.",
        "%4097d", "%.4097f", "%10000000000d", "%.99999999999f", "%*", "%.*",
        "%d %d", "%*d", "%.*d", "%*.*d", "%s", "ok %d then %k", "%L", "%qd",
        "%1$d", "%'d", "%C", "%S", "%b"})
    same({format, {5}, {}});
  same({"%s", {5}, {"valid but at index 0"}});  // word 5 is no index
  same({"%s", {0}, {nullptr}});                 // index of no string
  same({"%d%s", {1, 0}, {"wrong index kind"}}); // word 0 is the %d's
  same({"%d", {}, {}});
  EXPECT_EQ(mismatches, 0);
}

TEST(FormatWords, LongFields) {
  mismatches = 0;
  for (const char *format :
       {"%4096d", "%-4096d", "%.4096d", "%4096.4096x", "%.4096f", "%4096.4096f",
        "%.4096e", "%#.4096g", "%.4096g", "%.4096a", "%-4096s", "%04096f"})
    for (uint32_t w : {0x7f7fffffu, 0x00000001u, 0x80000000u, 0x3dcccccdu})
      same({format, {w}, {"s"}});
  EXPECT_EQ(mismatches, 0);
}

// Words and strings as trax/print.hpp packs them on --host, and the arguments
// as C varargs pass them (floats as double).
struct Packed {
  std::vector<uint32_t> words;
  std::vector<const char *> strings;
};
void pack(Packed &p, int v) { p.words.push_back(static_cast<uint32_t>(v)); }
void pack(Packed &p, unsigned v) { p.words.push_back(v); }
void pack(Packed &p, float v) { p.words.push_back(bits(v)); }
void pack(Packed &p, const char *v) {
  p.strings.resize(p.words.size() + 1, nullptr);
  p.strings[p.words.size()] = v;
  p.words.push_back(static_cast<uint32_t>(p.words.size()));
}
template <class T> T promoted(T value) { return value; }
double promoted(float value) { return value; }

// The return value and truncation are C's: compared with the host's snprintf
// for every buffer size, bytes past the size untouched.
template <class... Args>
void truncatesLikeC(const char *format, Args... args) {
  Packed p;
  (pack(p, args), ...);
  p.strings.resize(p.words.size() + 1, nullptr);
  char expected[512], got[512];
  int full = std::snprintf(nullptr, 0, format, promoted(args)...);
  ASSERT_GT(full, 0);
  ASSERT_LT(full + 8, 512);
  for (int size = 0; size <= full + 3; ++size) {
    std::memset(expected, '#', sizeof expected);
    std::memset(got, '#', sizeof got);
    int a = std::snprintf(expected, static_cast<size_t>(size), format,
                          promoted(args)...);
    int b = trax::detail::formatWords(got, static_cast<unsigned>(size), format,
                                      p.words.data(), p.strings.data(),
                                      static_cast<int>(p.words.size()));
    EXPECT_EQ(b, a) << format << " size " << size;
    EXPECT_EQ(std::memcmp(got, expected, sizeof got), 0)
        << format << " size " << size << ": " << quoted(std::string(got, 40));
  }
}

TEST(FormatWords, TruncationAndReturnValueAsC) {
  truncatesLikeC("%d|%5s|%-6.2f|%x", -123, "ab", 3.14159f, 0xbeefu);
  truncatesLikeC("%+.3e and %g", 6.02214e23f, 1e-5f);
  truncatesLikeC("%08.3f%%", -1.0f / 3.0f);
  truncatesLikeC("%c%c%c", int('a'), int('b'), int('c'));
  truncatesLikeC("%s", "a string of some length, longer than the others");
  truncatesLikeC("%.40f", 0.1f);
  truncatesLikeC("%u %o %#X %a", 4000000000u, 511u, 48879u, 0.75f);
  truncatesLikeC("%s%c%s", "nul inside:", 0, "after");
  truncatesLikeC("%-*d|%.*s|", 6, 42, 3, "abcdef");
}

} // namespace
