// The `print` formatter: C printf semantics over 32-bit argument words.
#include "trax/Format.h"

#include <bit>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <vector>

namespace {

std::string fmt(std::string_view f, std::vector<uint32_t> args,
                std::map<uint32_t, std::string> strings = {}) {
  return trax::formatPrint(
      f,
      [&](uint32_t i) {
        if (i >= args.size())
          throw trax::FormatError("argument " + std::to_string(i) + " missing");
        return args[i];
      },
      [&](uint32_t a) { return strings.at(a); });
}
uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

TEST(Format, Integers) {
  EXPECT_EQ(fmt("%d %i %u", {uint32_t(-5), 7, uint32_t(-1)}),
            "-5 7 4294967295");
  EXPECT_EQ(fmt("%x %X %o %#x %#o", {255, 255, 8, 255, 8}),
            "ff FF 10 0xff 010");
  EXPECT_EQ(fmt("[%5d|%-5d|%05d|%+d|% d]", {42, 42, 42, 42, 42}),
            "[   42|42   |00042|+42| 42]");
  EXPECT_EQ(fmt("%.3d %ld %hhd", {7, 8, 9}), "007 8 9");
  EXPECT_EQ(fmt("%d", {0x80000000u}), "-2147483648");
}

TEST(Format, FloatsAreBinary32Words) {
  EXPECT_EQ(fmt("%f", {bits(1.5f)}), "1.500000");
  EXPECT_EQ(fmt("%.2f %e %g", {bits(3.14159f), bits(1000.0f), bits(0.0001f)}),
            "3.14 1.000000e+03 0.0001");
  EXPECT_EQ(fmt("%8.3f|%-8.1f|", {bits(-2.5f), bits(2.25f)}),
            "  -2.500|2.2     |");
  EXPECT_EQ(fmt("%f %f", {bits(INFINITY), 0x7fc00000u}), "inf nan");
  EXPECT_EQ(fmt("%.9g", {bits(0.1f)}), "0.100000001");
}

TEST(Format, StarWidthAndPrecision) {
  EXPECT_EQ(fmt("[%*d]", {6, 12}), "[    12]");
  EXPECT_EQ(fmt("[%*d]", {uint32_t(-6), 12}), "[12    ]");
  EXPECT_EQ(fmt("[%.*f]", {1, bits(2.25f)}), "[2.2]");
  EXPECT_EQ(fmt("[%*.*f]", {7, 2, bits(1.0f)}), "[   1.00]");
}

TEST(Format, CharsStringsPointersPercent) {
  EXPECT_EQ(fmt("%c%c %%", {'o', 'k'}), "ok %");
  EXPECT_EQ(fmt("<%s|%6s|%-6s|%.2s>", {300, 300, 300, 300}, {{300, "abc"}}),
            "<abc|   abc|abc   |ab>");
  EXPECT_EQ(fmt("%p", {0x1234}), "0x00001234");
}

TEST(Format, Errors) {
  EXPECT_THROW(fmt("%q", {1}), trax::FormatError);
  EXPECT_THROW(fmt("abc %", {}), trax::FormatError);
  EXPECT_THROW(fmt("%d %d", {1}), trax::FormatError);
  EXPECT_THROW(fmt("%99999d", {1}), trax::FormatError);
}

TEST(Format, PrintiAndPrintf) {
  EXPECT_EQ(trax::formatPrintInt(-17), "-17\n");
  EXPECT_EQ(trax::formatPrintFloat(0.1f), "0.1\n");
  EXPECT_EQ(trax::formatPrintFloat(-0.0f), "-0\n");
  EXPECT_EQ(trax::formatPrintFloat(1e20f), "1e+20\n");
  EXPECT_EQ(trax::formatPrintFloat(-INFINITY), "-inf\n");
  EXPECT_EQ(trax::formatPrintFloat(NAN), "nan\n");
}

} // namespace
